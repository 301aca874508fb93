#!/usr/bin/env python3
"""Adds the RTL benchmark (tva_bench_rtl --json, DIR/bench_rtl.json) to report.json
("rtl_benchmark") and report.md (a table: cycles per solve against the model, the paper and the
one-particle-per-clock bound; Verilator speed).

Usage: merge_rtl_bench.py --report DIR [--bench FILE]
Speeds are measurements of this machine, reported as figures, never asserted.
"""
import argparse
import json
import os
import sys

from report_sections import Report

MARK = "## RTL cycles per solve and simulation speed"

ROWS = [
    ("cycles_per_solve", "cycles per solve, counted on the RTL", "{:.0f}"),
    ("cycles_per_solve_model", "cycles per solve, C++ cycle model", "{:.0f}"),
    ("paper_cycles", "paper (Table 3)", "{:.0f}"),
    ("ratio_to_paper", "fewer cycles than the paper", "{:.1f}x"),
    ("bound_cycles", "bound: evaluations x clocks per particle + pipeline depth", "{:.0f}"),
    ("ratio_to_bound", "this design over the bound", "{:.2f}x"),
    ("sim_cycles_per_s_solves", "Verilator, back-to-back solves [cycles/s]", "{:.3g}"),
    ("sim_cycles_per_s_closed_loop", "Verilator, full closed loop [cycles/s]", "{:.3g}"),
]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="report directory")
    ap.add_argument("--bench", metavar="FILE", help="benchmark JSON (default DIR/bench_rtl.json)")
    args = ap.parse_args(argv)
    bench_path = args.bench or os.path.join(args.report, "bench_rtl.json")
    try:
        with open(bench_path) as f:
            bench = json.load(f)
        rep = Report(args.report)
    except (OSError, ValueError) as e:
        print(f"merge_rtl_bench.py: {e}", file=sys.stderr)
        return 1
    missing = [k for k, _, _ in ROWS if k not in bench]
    if missing:
        print(f"merge_rtl_bench.py: {bench_path}: missing {', '.join(missing)}", file=sys.stderr)
        return 1
    rep.json["rtl_benchmark"] = bench
    rows = ["tva_bench_rtl on this machine (speeds are figures, not targets).", "",
            "| figure | value |", "|---|---|"]
    rows += [f"| {label} | {fmt.format(bench[k])} |" for k, label, fmt in ROWS]
    rep.set_section(MARK, rows)
    rep.save()
    print(f"merge_rtl_bench.py: RTL benchmark into {rep.json_path} and {rep.md_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
