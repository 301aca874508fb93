#!/usr/bin/env python3
"""scripts/synth/synth_variant.py --elaborate-only on two word lengths: each variant's generator
writes a package with its own slip_frac_bits (and the widths that follow from it, tva_cfg_pkg.sv
SlipW), the chosen design's package in the build is left as it is, and Yosys elaborates the board
top with the variant's package."""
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
    check((gen / "tva_cfg_pkg.sv").read_text() == pkg_before, "the build's own package is unchanged")
    p = subprocess.run([sys.executable, str(tool), "--slip-frac-bits", "0", "--coef-width", "18",
                        "--build", a.build, "--work", "/nonexistent", "--json", "/dev/null"],
                       capture_output=True, text=True)
    check(p.returncode == 2 and "--slip-frac-bits" in p.stderr, "a bad word length is a clear error")
    return 0


if __name__ == "__main__":
    sys.exit(main())
