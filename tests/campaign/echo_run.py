#!/usr/bin/env python3
"""A stand-in program for the campaign tests: writes its flags as JSON (--json FILE) and, when it
gets --work DIR, checks that the runner made DIR and leaves a file in it.

  echo_run.py [--NAME VALUE ...] [--work DIR] --quiet --json FILE
"""
import json
import os
import sys


def main(argv):
    if "--help" in argv or "-h" in argv:
        print(__doc__.strip())
        return 0
    flags, k = {}, 0
    while k < len(argv):
        name = argv[k][2:]
        if k + 1 < len(argv) and not argv[k + 1].startswith("--"):
            flags[name], k = argv[k + 1], k + 2
        else:
            flags[name], k = True, k + 1
    if "json" not in flags:
        sys.stderr.write("echo_run.py: no --json FILE\n")
        return 2
    if "work" in flags:
        if not os.path.isdir(flags["work"]):
            sys.stderr.write(f"echo_run.py: no folder {flags['work']}\n")
            return 1
        with open(os.path.join(flags["work"], "left_here.txt"), "w") as f:
            f.write("ok\n")
    out = flags.pop("json")
    with open(out, "w") as f:
        json.dump({"flags": flags, "wall_s": 0.0}, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
