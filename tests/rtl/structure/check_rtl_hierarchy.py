#!/usr/bin/env python3
"""Fails when a module under the RTL folder is not part of the design.

Usage: check_rtl_hierarchy.py --rtl DIR (--target tva_target.json | --top NAME ...)

Reads every .sv file under DIR, finds its module definitions and, in each module's body, the
instances of the other modules defined there (modules defined elsewhere, such as the generated
ROMs, are not checked). The tops are the FPGA top level named in tva_target.json ("board_top",
written by rtl/gen/emit_target.cpp) or the names given with --top. Every module must be reached
from a top through instances: a module no other module instantiates, and a module only dead
modules instantiate, are reported, and the exit status is 1. Exit status 2: a usage error or a
top that is not defined under DIR.
"""
import argparse
import json
import pathlib
import re
import sys

MODULE_RE = re.compile(r"^\s*module\s+(\w+)(.*?)^\s*endmodule\b", re.M | re.S)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def modules_of(rtl_dir):
    """{module: (file, body)} of every module defined under rtl_dir."""
    found = {}
    for path in sorted(pathlib.Path(rtl_dir).rglob("*.sv")):
        for m in MODULE_RE.finditer(strip_comments(path.read_text())):
            name = m.group(1)
            if name in found:
                raise SystemExit("check_rtl_hierarchy: module %s defined twice (%s, %s)"
                                 % (name, found[name][0], path))
            found[name] = (path, m.group(2))
    return found


def instances(body, names):
    """The modules of `names` that `body` instantiates (NAME #(...) u_x (...) or NAME u_x (...))."""
    return {n for n in names if re.search(r"\b%s\s*(#|\w+\s*(\[[^\]]*\]\s*)?\()" % re.escape(n), body)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rtl", required=True, help="folder of the RTL sources (searched recursively)")
    ap.add_argument("--target", help="tva_target.json: its board_top is the top")
    ap.add_argument("--top", action="append", default=[], help="a top module (repeatable)")
    a = ap.parse_args(argv)
    tops = list(a.top)
    if a.target:
        tops.append(json.loads(pathlib.Path(a.target).read_text())["board_top"])
    if not tops:
        print("check_rtl_hierarchy: no top (--target or --top)", file=sys.stderr)
        return 2
    mods = modules_of(a.rtl)
    missing = [t for t in tops if t not in mods]
    if missing:
        print("check_rtl_hierarchy: top %s is not defined under %s" % (", ".join(missing), a.rtl),
              file=sys.stderr)
        return 2
    children = {n: instances(body, set(mods) - {n}) for n, (_, body) in mods.items()}
    reached, todo = set(), list(tops)
    while todo:
        n = todo.pop()
        if n not in reached:
            reached.add(n)
            todo.extend(children[n])
    dead = sorted(set(mods) - reached)
    for n in dead:
        users = sorted(u for u, c in children.items() if n in c)
        why = "instantiated only by %s (not part of the design)" % ", ".join(users) if users \
            else "instantiated by no module"
        print("%s: module %s is %s" % (mods[n][0], n, why))
    print("check_rtl_hierarchy: %d modules under %s, tops %s: %d not part of the design"
          % (len(mods), a.rtl, ", ".join(tops), len(dead)))
    return 1 if dead else 0


if __name__ == "__main__":
    sys.exit(main())
