#!/usr/bin/env python3
"""Adds the allocator solve times of a Google Benchmark JSON file (tva_bench_alloc
--benchmark_out) to report.json ("solve_time_us") and to report.md (a table).

Usage: merge_bench.py --report DIR [--bench FILE]   (FILE defaults to DIR/bench_alloc.json)
Timings are measurements of this machine, reported as figures and ratios, never asserted.
"""
import argparse
import json
import os
import sys

from report_sections import Report

MARK = "## Solve time per allocation"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="report directory")
    ap.add_argument("--bench", metavar="FILE", help="benchmark JSON (default DIR/bench_alloc.json)")
    args = ap.parse_args(argv)
    bench_path = args.bench or os.path.join(args.report, "bench_alloc.json")
    try:
        with open(bench_path) as f:
            bench = json.load(f)
        rep = Report(args.report)
    except (OSError, ValueError) as e:
        print(f"merge_bench.py: {e}", file=sys.stderr)
        return 1
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
    times = {}
    for b in bench.get("benchmarks", []):
        name = b.get("name", "")
        unit = b.get("time_unit", "ns")
        if unit not in scale or "real_time" not in b:
            print(f"merge_bench.py: benchmark {name!r} has no usable time", file=sys.stderr)
            return 1
        times[name.replace("/", ".")] = b["real_time"] * scale[unit]
    if not times:
        print(f"merge_bench.py: {bench_path} holds no benchmarks", file=sys.stderr)
        return 1
    ctx = bench.get("context", {})
    rep.json["solve_time_us"] = {"machine": f"{ctx.get('num_cpus', '?')} x "
                                            f"{ctx.get('mhz_per_cpu', '?')} MHz",
                                 **{k: round(v, 4) for k, v in times.items()}}
    rows = ["Wall time per call on this machine (tva_bench_alloc on the requests of the "
            "mu = 0.3 mpc_golden run; Google Benchmark, single thread).", "",
            "| benchmark | time [us] | ratio to sca |", "|---|---|---|"]
    sca = times.get("solve.sca")
    for k, v in times.items():
        ratio = f"{v / sca:.3g}x" if sca else "-"
        rows.append(f"| {k} | {v:.3f} | {ratio} |")
    rep.set_section(MARK, rows)
    rep.save()
    print(f"merge_bench.py: {len(times)} timings into {rep.json_path} and {rep.md_path}")
    return 0

if __name__ == "__main__":
    sys.exit(main())
