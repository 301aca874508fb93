#!/usr/bin/env python3
"""Adds the word-length sweep (DIR/sweep/sweep.csv and sweep.md of tva_wordlength_sweep, sweep.png
of plot_sweep.py) to report.json ("word_lengths") and report.md (the table, the decision and the
plot).

Usage: merge_sweep.py --report DIR
"""
import argparse
import csv
import os
import sys

from report_sections import Report

MARK = "## Word lengths of the fixed-point allocator"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="report directory")
    args = ap.parse_args(argv)
    sweep_dir = os.path.join(args.report, "sweep")
    try:
        with open(os.path.join(sweep_dir, "sweep.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(sweep_dir, "sweep.md")) as f:
            sweep_md = f.read()
        rep = Report(args.report)
    except (OSError, ValueError) as e:
        print(f"merge_sweep.py: {e}", file=sys.stderr)
        return 1
    if not rows:
        print("merge_sweep.py: sweep.csv holds no rows", file=sys.stderr)
        return 1
    try:
        entries = [{
            "slip_frac_bits": int(r["slip_frac_bits"]),
            "coef_width": int(r["coef_width"]),
            "chosen": r["chosen"] == "1",
            "requests": int(r["requests"]),
            "gap_median_pct": float(r["gap_median_pct"]),
            "gap_p99_pct": float(r["gap_p99_pct"]),
            "gap_max_pct": float(r["gap_max_pct"]),
            "meets_targets": r["meets_targets"] == "1",
            "meets_with_margin": r["meets_with_margin"] == "1",
        } for r in rows]
        targets = {"median_pct": float(rows[0]["target_median_pct"]),
                   "p99_pct": float(rows[0]["target_p99_pct"]),
                   "margin": float(rows[0]["margin"])}
    except (KeyError, ValueError) as e:
        print(f"merge_sweep.py: sweep.csv: bad or missing column ({e})", file=sys.stderr)
        return 1
    chosen = [e for e in entries if e["chosen"]]
    rep.json["word_lengths"] = {"targets": targets,
                                "chosen": chosen[0] if chosen else None,
                                "sweep": entries}
    body = sweep_md.split("\n", 1)[1].strip() if sweep_md.startswith("#") else sweep_md.strip()
    section = [body, ""]
    if os.path.exists(os.path.join(sweep_dir, "sweep.png")):
        section += ["![word-length sweep](sweep/sweep.png)"]
    rep.set_section(MARK, section)
    rep.save()
    print(f"merge_sweep.py: {len(entries)} sweep points into {rep.json_path} and {rep.md_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
