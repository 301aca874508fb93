#!/usr/bin/python3
"""The include structure of the layers: golden/ at the bottom, hls/ on it, tb/ and tests/ on top.

Reads the #include lines of every C/C++ file under ROOT/hls and ROOT/golden, resolves each quoted
include to a file of the tree and fails (exit status 1, one line per violation) when
  hls-outside   a file under hls/ includes a file outside hls/ and golden/ (tb/, tests/, rtl/, ...)
  hls-cycle     the hls packages (the folders directly under hls/) include each other in a cycle
  uart-outside  a file under hls/uart includes a file outside hls/uart and hls/types
  golden-up     a file under golden/ includes a file outside golden/
  unresolved    a quoted include names no file of the tree

Resolution of `#include "X"` in a file F, first match wins: F's own folder, then the include roots
hls/ and golden/ (X = "alloc/config.hpp" is hls/alloc/config.hpp), then any other file of the tree
whose path ends in /X (so "apps/cli.hpp" is found in tb/ and reported). An X found in both roots is
reported as ambiguous (the two roots share folder names but no file name). Angle-bracket includes
name the standard library and third-party headers and are not followed.

usage: check_includes.py [--root DIR]   (default: the source tree holding this script)
"""
import argparse
import os
import re
import sys

SOURCE_EXT = (".h", ".hh", ".hpp", ".hxx", ".c", ".cc", ".cpp", ".cxx", ".inc", ".ipp", ".tpp")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
ROOTS = ("hls", "golden")


def tree_files(root):
    """Every file of the tree (relative paths with '/'), build folders and hidden folders left out."""
    out = []
    for d, dirs, files in os.walk(root):
        rel = os.path.relpath(d, root)
        dirs[:] = sorted(x for x in dirs if not x.startswith(".") and
                         not (rel == "." and x.startswith("build")) and
                         not os.path.exists(os.path.join(d, x, "CMakeCache.txt")))
        for f in files:
            out.append(os.path.normpath(os.path.join(rel, f)).replace(os.sep, "/"))
    return out


def includes(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield n, m.group(1)


def resolve(src, name, files, by_suffix):
    """The file `#include "name"` in src refers to, a list of candidates if ambiguous, or None."""
    here = os.path.normpath(os.path.join(os.path.dirname(src), name)).replace(os.sep, "/")
    if here in files:
        return here
    in_roots = [r + "/" + name for r in ROOTS if r + "/" + name in files]
    if len(in_roots) == 1:
        return in_roots[0]
    if in_roots:
        return in_roots
    found = by_suffix.get(name, [])
    return found[0] if len(found) == 1 else (found or None)


def package(path):
    """hls/<package>/... -> <package>; a file directly under hls/ has none."""
    parts = path.split("/")
    return parts[1] if parts[0] == "hls" and len(parts) > 2 else None


def find_cycle(graph):
    """One cycle of the package graph as a list [a, b, ..., a], or None."""
    state = {}
    stack = []

    def visit(v):
        state[v] = 1
        stack.append(v)
        for w in sorted(graph.get(v, ())):
            if state.get(w) == 1:
                return stack[stack.index(w):] + [w]
            if w not in state:
                c = visit(w)
                if c:
                    return c
        stack.pop()
        state[v] = 2
        return None

    for v in sorted(graph):
        if v not in state:
            c = visit(v)
            if c:
                return c
    return None


def check(root):
    """The violations of the tree at root, as lines of text."""
    all_files = tree_files(root)
    files = set(all_files)
    by_suffix = {}
    for f in all_files:
        parts = f.split("/")
        for k in range(1, len(parts)):
            by_suffix.setdefault("/".join(parts[k:]), []).append(f)
    problems = []
    graph = {}
    edges = {}
    for src in all_files:
        top = src.split("/")[0]
        if top not in ROOTS or not src.endswith(SOURCE_EXT):
            continue
        for line, name in includes(os.path.join(root, src)):
            where = f"{src}:{line}: #include \"{name}\""
            target = resolve(src, name, files, by_suffix)
            if target is None:
                problems.append(f"unresolved: {where} names no file of the tree")
                continue
            if isinstance(target, list):
                problems.append(f"unresolved: {where} is ambiguous ({', '.join(target)})")
                continue
            ttop = target.split("/")[0]
            if top == "golden" and ttop != "golden":
                problems.append(f"golden-up: {where} -> {target} (golden/ includes only golden/)")
            if top == "hls" and ttop not in ROOTS:
                problems.append(f"hls-outside: {where} -> {target} "
                                "(hls/ includes only hls/ and golden/)")
            sp, tp = package(src), package(target)
            if sp == "uart" and not (ttop == "hls" and tp in ("uart", "types")):
                problems.append(f"uart-outside: {where} -> {target} "
                                "(hls/uart includes only hls/uart and hls/types)")
            if sp and tp and sp != tp:
                graph.setdefault(sp, set()).add(tp)
                edges.setdefault((sp, tp), where)
    cycle = find_cycle(graph)
    if cycle:
        steps = "; ".join(edges[(a, b)] for a, b in zip(cycle, cycle[1:]))
        problems.append(f"hls-cycle: hls packages {' -> '.join(cycle)} ({steps})")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))), help="source tree (default: this script's)")
    a = ap.parse_args()
    for d in ROOTS:
        if not os.path.isdir(os.path.join(a.root, d)):
            print(f"check_includes: {a.root} has no {d}/ folder", file=sys.stderr)
            return 2
    problems = check(a.root)
    for p in problems:
        print(p)
    if problems:
        print(f"check_includes: {len(problems)} violation(s) in {a.root}", file=sys.stderr)
        return 1
    print(f"check_includes: {a.root}: the layers include one way (hls/ on golden/, hls/uart on "
          "hls/types, no cycle between hls packages)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
