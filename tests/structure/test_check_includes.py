#!/usr/bin/python3
"""Self-test of check_includes.py: a small fixture tree that keeps every rule, then one change per
rule that breaks it; the check must pass the first and fail each of the others with that rule's
message (and with no other). Exit status 0 when every case behaves, 1 with the first difference.

usage: test_check_includes.py [--check PATH]   (default: check_includes.py beside this script)
"""
import argparse
import os
import subprocess
import sys
import tempfile

# A tree that keeps the rules: golden/ on its own, hls/types at the bottom of hls/, hls/uart on
# hls/types, hls/alloc on golden/ and hls/types, hls/link on hls/alloc and hls/uart, tb/ on hls/.
GOOD = {
    "golden/model/params.hpp": '#pragma once\n#include <array>\n',
    "golden/alloc/allocator.hpp": '#pragma once\n#include "model/params.hpp"\n',
    "golden/alloc/allocator.cpp": '#include "alloc/allocator.hpp"\n#include "local.hpp"\n',
    "golden/alloc/local.hpp": '#pragma once\n',
    "hls/types/fixed.hpp": '#pragma once\n#include <ac_int.h>\n',
    "hls/uart/uart_format.hpp": '#pragma once\n',
    "hls/uart/uart_rx.hpp": '#pragma once\n#include "types/fixed.hpp"\n#include "uart/uart_format.hpp"\n',
    "hls/alloc/config.hpp": '#pragma once\n#include "alloc/allocator.hpp"\n#include "types/fixed.hpp"\n',
    "hls/link/protocol.hpp": '#pragma once\n#include "alloc/config.hpp"\n#include "uart/uart_format.hpp"\n',
    "tb/apps/cli.hpp": '#pragma once\n#include "link/protocol.hpp"\n',
    "tests/alloc/test_util.hpp": '#pragma once\n#include "alloc/config.hpp"\n',
    "build/hls/alloc/generated.hpp": '#include "apps/cli.hpp"\n',  # build trees are not read
}

# (name, files changed or added, the rule that must be reported)
CASES = [
    ("hls includes tb", {"hls/alloc/sweep.cpp": '#include "apps/cli.hpp"\n'}, "hls-outside"),
    ("hls includes tests", {"hls/alloc/config.hpp": GOOD["hls/alloc/config.hpp"] +
                            '#include "alloc/test_util.hpp"\n'}, "hls-outside"),
    ("hls package cycle", {"hls/alloc/target.hpp": '#pragma once\n#include "link/protocol.hpp"\n'},
     "hls-cycle"),
    ("uart includes the allocator", {"hls/uart/uart_rx.hpp": GOOD["hls/uart/uart_rx.hpp"] +
                                     '#include "alloc/config.hpp"\n'}, "uart-outside"),
    ("uart includes golden", {"hls/uart/uart_format.hpp": '#include "model/params.hpp"\n'},
     "uart-outside"),
    ("golden includes hls", {"golden/alloc/allocator.hpp": '#include "types/fixed.hpp"\n'},
     "golden-up"),
    ("golden includes tb", {"golden/alloc/local.hpp": '#include "apps/cli.hpp"\n'}, "golden-up"),
    ("unknown include", {"hls/types/fixed.hpp": '#include "nowhere.hpp"\n'}, "unresolved"),
]


def write(root, files):
    for rel, text in files.items():
        p = os.path.join(root, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "w", encoding="utf-8") as f:
            f.write(text)


def run(check, root):
    r = subprocess.run([sys.executable, check, "--root", root], capture_output=True, text=True)
    return r.returncode, r.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                    "check_includes.py"))
    a = ap.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        good = os.path.join(tmp, "good")
        write(good, GOOD)
        rc, out = run(a.check, good)
        if rc != 0:
            failures.append(f"fixture that keeps the rules: exit {rc}, expected 0:\n{out}")
        for k, (name, change, rule) in enumerate(CASES):
            root = os.path.join(tmp, f"case{k}")
            write(root, {**GOOD, **change})
            rc, out = run(a.check, root)
            rules = sorted({line.split(":", 1)[0] for line in out.splitlines() if line})
            if rc != 1 or rules != [rule]:
                failures.append(f"{name}: exit {rc}, rules {rules}; expected exit 1 and "
                                f"['{rule}']:\n{out}")
            else:
                print(f"ok   {name}: {out.splitlines()[0]}")
    for f in failures:
        print(f"FAIL {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
