#!/usr/bin/env python3
"""The suite's check of README.md's results block (tests/docs/CMakeLists.txt).

1. A fresh partial report: tva_report --no-exact --no-rtl --no-link --no-quality (every
   scenario's closed loops) and, with --gen, the Yosys synthesis of the board top
   (scripts/synth/yosys_synth.py) merged into it (scripts/synth/merge_synth.py).
2. scripts/readme_results.py --check: every row that report fills equals the committed block's.
3. The same check on a copy of the README with one J value altered must fail (exit 1).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

PY = sys.executable


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, **kw)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repo", required=True)
    ap.add_argument("--report-program", required=True, help="build/tb/tva_report")
    ap.add_argument("--work", required=True, help="a scratch folder (emptied)")
    ap.add_argument("--gen", help="build/rtl/generated: also synthesise the board with Yosys")
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    rep = os.path.join(a.work, "report")
    os.makedirs(rep)
    r = run([a.report_program, "--out", rep, "--no-exact", "--no-rtl", "--no-link", "--no-quality"],
            stdout=subprocess.DEVNULL)
    if r.returncode != 0:
        print("tva_report failed", file=sys.stderr)
        return 1
    check = [PY, os.path.join(a.repo, "scripts", "readme_results.py"), "--report", rep, "--check"]
    if a.gen:
        target = os.path.join(a.gen, "tva_target.json")
        synth = os.path.join(a.work, "synth.json")
        if run([PY, os.path.join(a.repo, "scripts", "synth", "yosys_synth.py"),
                "--sources", os.path.join(a.gen, "tva_board_sources.txt"), "--gen", a.gen,
                "--out", synth, "--work", os.path.join(a.work, "synth"), "--quiet"]).returncode != 0:
            print("the Yosys synthesis failed", file=sys.stderr)
            return 1
        if run([PY, os.path.join(a.repo, "scripts", "synth", "merge_synth.py"), "--report", rep,
                "--target", target, "--synth", synth], stdout=subprocess.DEVNULL).returncode != 0:
            print("merge_synth.py failed", file=sys.stderr)
            return 1
        check += ["--target", target]
    readme = os.path.join(a.repo, "README.md")
    if run(check + ["--readme", readme]).returncode != 0:
        print("README.md's results block differs from a fresh report: scripts/run.sh rewrites it",
              file=sys.stderr)
        return 1
    # The check must be able to fail: alter mpc_golden's J1e on the first scenario of the copy.
    with open(readme) as f:
        text = f.read()
    m = re.search(r"^(\|[^\n]*\| mpc_golden \| [^|]+\| [^|]+\| )([0-9.e-]+)( \|)", text, re.M)
    if not m:
        print("README.md's block has no mpc_golden row", file=sys.stderr)
        return 1
    bad = os.path.join(a.work, "README_altered.md")
    with open(bad, "w") as f:
        f.write(text[:m.start(2)] + "9.999" + text[m.end(2):])
    r = run(check + ["--readme", bad], stderr=subprocess.PIPE, text=True)
    if r.returncode != 1 or "mpc_golden" not in r.stderr:
        print(f"the check did not catch an altered J1e (exit {r.returncode})", file=sys.stderr)
        return 1
    print("an altered figure is caught:", r.stderr.splitlines()[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
