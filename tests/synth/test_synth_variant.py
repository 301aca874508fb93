#!/usr/bin/env python3
"""scripts/synth/synth_variant.py --elaborate-only on two word lengths and a smaller swarm: each
variant's generator writes a package with its own slip_frac_bits (and the widths that follow from
it, tva_cfg_pkg.sv SlipW) or particle count (and the cycle count of the same schedule), the chosen
design's package in the build is left as it is, and Yosys elaborates the board top with the
variant's package."""
import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path


def check(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)
    print("ok:", what)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repo", required=True)
    ap.add_argument("--build", required=True)
    a = ap.parse_args()
    tool = Path(a.repo) / "scripts" / "synth" / "synth_variant.py"
    gen = Path(a.build) / "rtl" / "generated"
    chosen = json.loads((gen / "tva_target.json").read_text())
    pkg_before = (gen / "tva_cfg_pkg.sv").read_text()
    with tempfile.TemporaryDirectory(dir=a.build, prefix="synth_variant_test_") as d:
        for bits in (chosen["slip_frac_bits"] - 2, chosen["slip_frac_bits"] + 2):
            work, out = Path(d) / f"s{bits}", Path(d) / f"s{bits}.json"
            p = subprocess.run([sys.executable, str(tool), "--slip-frac-bits", str(bits),
                                "--coef-width", str(chosen["coef_width"]), "--build", a.build,
                                "--work", str(work), "--json", str(out), "--elaborate-only",
                                "--quiet"], capture_output=True, text=True)
            check(p.returncode == 0, f"slip_frac_bits {bits}: generated and elaborated "
                                     f"({p.stderr.strip()[-300:]})")
            res = json.loads(out.read_text())
            check(res["package"]["slip_frac_bits"] == bits and res["elaborated"],
                  f"slip_frac_bits {bits}: the variant's target says {bits}")
            pkg = (work / "generated" / "tva_cfg_pkg.sv").read_text()
            m = re.search(r"localparam int SlipW = (\d+), SlipI = (\d+), SlipF = (\d+)", pkg)
            check(m and int(m.group(3)) == bits and int(m.group(1)) == int(m.group(2)) + bits,
                  f"slip_frac_bits {bits}: the package's slip state is {m.group(1) if m else '?'} bits")
            srcs = (work / "sources.txt").read_text().split()
            check(all(not s.startswith(str(gen)) for s in srcs) and len(srcs) > 10,
                  f"slip_frac_bits {bits}: every generated source comes from the variant's folder")
        # A swarm variant: half the particles, its cycle count from the same schedule.
        work, out = Path(d) / "p", Path(d) / "p.json"
        half = chosen["particles"] // 2
        p = subprocess.run([sys.executable, str(tool), "--particles", str(half), "--build", a.build,
                            "--work", str(work), "--json", str(out), "--elaborate-only", "--quiet"],
                           capture_output=True, text=True)
        check(p.returncode == 0, f"particles {half}: generated and elaborated ({p.stderr.strip()[-300:]})")
        pk = json.loads(out.read_text())["package"]
        per_iter = lambda n: chosen["eval_interval"] * n + chosen["eval_latency"]  # noqa: E731
        rounds = chosen["iterations"] + 1
        final = chosen["solve_cycles"] - chosen["setup_cycles"] - rounds * per_iter(chosen["particles"])
        check(pk["particles"] == half and pk["slip_frac_bits"] == chosen["slip_frac_bits"]
              and pk["solve_cycles"] == chosen["setup_cycles"] + rounds * per_iter(half) + final,
              f"particles {half}: {pk['solve_cycles']} cycles, the chosen schedule with {half} particles")
        pkg = (work / "generated" / "tva_cfg_pkg.sv").read_text()
        check(re.search(r"localparam int Particles = %d;" % half, pkg) is not None,
              f"particles {half}: the package says Particles = {half}")
    check((gen / "tva_cfg_pkg.sv").read_text() == pkg_before, "the build's own package is unchanged")
    p = subprocess.run([sys.executable, str(tool), "--particles", "12", "--build", a.build,
                        "--work", "/nonexistent", "--json", "/dev/null"], capture_output=True, text=True)
    check(p.returncode == 2 and "power of two" in p.stderr, "particles not a power of two: a clear error")
    p = subprocess.run([sys.executable, str(tool), "--slip-frac-bits", "0", "--coef-width", "18",
                        "--build", a.build, "--work", "/nonexistent", "--json", "/dev/null"],
                       capture_output=True, text=True)
    check(p.returncode == 2 and "--slip-frac-bits" in p.stderr, "a bad word length is a clear error")
    return 0


if __name__ == "__main__":
    sys.exit(main())
