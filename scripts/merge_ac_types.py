#!/usr/bin/env python3
"""Adds the comparison of the two ac type implementations to report.json ("ac_types") and
report.md: tests/ac_compare's dumps of a tree built with the project's types (hls/types) and of
one built with the real ac_types headers (scripts/run.sh with TVA_AC_TYPES_DIR), line by line,
and the C simulation's time per solve with each.

report.json "ac_types": {version, responses_compared, closed_loop_steps_compared,
  ops_groups_compared, mismatches, csim_us_project_types, csim_us_ac_types, speed_ratio}
(speed_ratio = csim_us_project_types / csim_us_ac_types; <= 1 means the project's types are as
fast or faster). Times are this machine's, reported as figures, never asserted.

Usage: merge_ac_types.py --report DIR --dumps DIR
  --dumps: the ac_types tree's tests/ac_compare folder, holding {responses,loops,ops}_{project,
  ac}_types.txt and responses_{project,ac}_types.json (ctest -R ^ac_compare there writes them).
"""
import argparse
import json
import os
import sys

from report_sections import Report

MARK = "## The project's types against the real ac_types"
PARTS = ("responses", "loops", "ops")


def compare(a_path, b_path):
    """(lines, differing lines, first difference or None, counts by line kind)."""
    with open(a_path) as fa, open(b_path) as fb:
        a, b = fa.read().splitlines(), fb.read().splitlines()
    if not a:
        raise ValueError(f"{a_path} is empty")
    if len(a) != len(b):
        raise ValueError(f"{a_path} has {len(a)} lines, {b_path} {len(b)}")
    differ = [k for k, (x, y) in enumerate(zip(a, b)) if x != y]
    kinds = {}
    for line in a:
        kinds[line.split(" ", 1)[0]] = kinds.get(line.split(" ", 1)[0], 0) + 1
    first = None if not differ else (differ[0] + 1, a[differ[0]], b[differ[0]])
    return len(a), len(differ), first, kinds


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="report directory")
    ap.add_argument("--dumps", required=True, metavar="DIR", help="tests/ac_compare of the ac_types tree")
    a = ap.parse_args(argv)
    try:
        res = {p: compare(os.path.join(a.dumps, f"{p}_project_types.txt"),
                          os.path.join(a.dumps, f"{p}_ac_types.txt")) for p in PARTS}
        times = {}
        for t in ("project", "ac"):
            with open(os.path.join(a.dumps, f"responses_{t}_types.json")) as f:
                times[t] = json.load(f)
        rep = Report(a.report)
    except (OSError, ValueError) as e:
        print(f"merge_ac_types.py: {e}", file=sys.stderr)
        return 1
    mismatches = sum(r[1] for r in res.values())
    us_p, us_a = times["project"]["csim_us_per_solve"], times["ac"]["csim_us_per_solve"]
    sec = {
        "version": times["ac"]["version"],
        "responses_compared": res["responses"][3].get("response", 0),
        "closed_loop_steps_compared": res["loops"][3].get("loop", 0),
        "ops_groups_compared": res["ops"][3].get("ops", 0),
        "mismatches": mismatches,
        "csim_us_project_types": us_p,
        "csim_us_ac_types": us_a,
        "speed_ratio": us_p / us_a if us_a > 0 else None,
    }
    rep.json["ac_types"] = sec
    lines = [f"The fixed-point C++ built twice, against the project's types (hls/types) and against "
             f"the real ac_types headers (AC_VERSION {sec['version']}), on the same inputs "
             f"(tests/ac_compare/ac_dump.cpp): every result's bit pattern compared.", "",
             "| part | compared | differing |", "|---|---:|---:|",
             f"| allocator responses (realistic, friction limit, edge) | {sec['responses_compared']:,} "
             f"| {res['responses'][1]} |",
             f"| closed-loop steps (dlc_mu0.3_60kmh, dlc_mu0.8_80kmh, traction) | "
             f"{sec['closed_loop_steps_compared']:,} | {res['loops'][1]} |",
             f"| random operations, groups of (type pair, operation; every quantisation and overflow "
             f"mode) | {sec['ops_groups_compared']} | {res['ops'][1]} |", "",
             f"C simulation on this machine, the 40,000 responses one after the other: "
             f"{us_p:.0f} us per solve with the project's types, {us_a:.0f} us with ac_types "
             f"(ratio {sec['speed_ratio']:.2f}; timings vary with the machine's load)."]
    for p in PARTS:
        if res[p][2] is not None:
            n, x, y = res[p][2]
            lines += ["", f"First difference in {p}, line {n}:", "", f"    {x}", f"    {y}"]
    rep.set_section(MARK, lines)
    rep.save()
    print(f"merge_ac_types.py: {sec['responses_compared']} responses, "
          f"{sec['closed_loop_steps_compared']} closed-loop steps, {sec['ops_groups_compared']} "
          f"operation groups, {mismatches} mismatches; {us_p:.0f} / {us_a:.0f} us per solve")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
