#!/usr/bin/env python3
"""Adds the link fault campaign (tva_link_faults --json, one file per part) to report.json
("link_faults": the parts and their sums) and report.md (a table), and draws the link's time
budget (plot_link.png: request, solve, response against the 10 ms control period, per baud rate)
from report.json "link".

Usage: merge_link_faults.py --report DIR FILE...

A FILE is tva_link_faults' --json output, or a result file of the campaign runner
(scripts/campaign/main_job.toml: {"id", "params", "result"}, its wall time beside it in
timing/<id>.json).
"""
import argparse
import json
import sys
from pathlib import Path

from report_sections import Report

sys.path.insert(0, str(Path(__file__).resolve().parent / "campaign"))
from tva_campaign import result_wall_s  # noqa: E402

MARK = "## Serial link under faults"
SUM_KEYS = ["random_bytes", "corrupted_frames", "good_requests", "solved", "refused", "unanswered",
            "unexpected_replies", "torque_mismatches", "clocks", "wall_s"]


def plot_link(rep, directory):
    link = rep.json.get("link")
    if not link or "rates" not in link:
        return None
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    rates = link["rates"]
    period = rates[0]["control_period_us"]
    fig, ax = plt.subplots(figsize=(7.5, 3.0))
    for i, r in enumerate(rates):
        req, solve, resp = r["frame_time_us"], r["solve_us"], r["response_frame_time_us"]
        meas = r.get("loop_latency_us", req + resp)
        # the response's first bytes (header, then STATUS) overlap the solve: what is left of it
        wait = max(0.0, solve - r.get("bytes_during_solve", r["header_bytes"]) * r["char_time_us"])
        ax.barh(i, req, color="#4477aa", label="request frame" if i == 0 else None)
        ax.barh(i, wait, left=req, color="#ee6677", label="solve not hidden" if i == 0 else None)
        ax.barh(i, resp, left=req + wait, color="#228833", label="response frame" if i == 0 else None)
        ax.text(meas * 1.02, i, f"{meas:.0f} us measured ({r['share_of_control_period_pct']:.1f} % "
                f"of {period / 1000:g} ms)",
                va="center", fontsize=8)
    ax.set_yticks(range(len(rates)))
    ax.set_yticklabels([f"{r['baud']:,.0f} baud" for r in rates])
    ax.set_xscale("log")
    ax.set_xlim(50, 60000)
    ax.set_ylim(-0.55, len(rates) - 0.45)
    ax.axvline(period, color="k", lw=1, ls="--")
    ax.text(period * 0.95, -0.45, f"control period {period / 1000:g} ms", ha="right", va="bottom",
            fontsize=8)
    ax.axvline(500, color="grey", lw=0.8, ls=":")
    for i, r in enumerate(rates):
        if "frames_time_us" in r:
            ax.plot([r["frames_time_us"]] * 2, [i - 0.4, i + 0.4], color="k", lw=1.2,
                    label="character-time limit (both frames)" if i == 0 else None)
    ax.set_xlabel("time from the first request bit [us] (log)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.3), ncol=4, fontsize=7, frameon=False)
    ax.set_title("Loop latency over the serial link: 8N1, request 30 B, response 15 B", fontsize=9)
    fig.tight_layout()
    path = f"{directory}/plot_link.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return "plot_link.png"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="report directory")
    ap.add_argument("parts", nargs="+", metavar="FILE", help="tva_link_faults --json outputs")
    args = ap.parse_args(argv)
    try:
        rep = Report(args.report)
        parts = []
        for p in args.parts:
            with open(p) as f:
                part = json.load(f)
            if "result" in part and "params" in part:  # a campaign result file
                wall = result_wall_s(Path(p))
                part = dict(part["result"])
                if wall is not None:
                    part["wall_s"] = wall
            parts.append(part)
    except (OSError, ValueError) as e:
        print(f"merge_link_faults.py: {e}", file=sys.stderr)
        return 1
    total = {k: sum(p.get(k, 0) for p in parts) for k in SUM_KEYS}
    total["max_abs_torque_nm"] = max(p.get("max_abs_torque_nm", 0.0) for p in parts)
    total["passed"] = all(p.get("passed", False) for p in parts)
    total["baud"] = parts[0].get("baud")
    total["parts"] = parts
    rep.json["link_faults"] = total
    rows = [f"The Verilated board top at {total['baud']:,.0f} baud through the line model, bit by bit "
            "(tva_link_faults): random bytes in bursts of 1-2000 between good requests, then "
            "corrupted request frames (1-3 flipped bits, or a burst of <= 16 bits: all detected by "
            "CRC-16) back to back among good ones. Refusals are explicit answers to requests that "
            "arrived while the previous response was still going out.", "",
            "| figure | value |", "|---|---|"]
    for k in ["random_bytes", "corrupted_frames", "good_requests", "solved", "refused",
              "unanswered", "unexpected_replies", "torque_mismatches", "max_abs_torque_nm",
              "clocks", "wall_s", "passed"]:
        v = total[k]
        rows.append(f"| {k} | {v:,.0f} |" if isinstance(v, (int, float)) and not isinstance(v, bool)
                    and k != "max_abs_torque_nm" and k != "wall_s" else f"| {k} | {v} |")
    png = plot_link(rep, args.report)
    if png:
        rows += ["", f"![serial link time budget]({png})"]
    rep.set_section(MARK, rows)
    rep.save()
    print(f"merge_link_faults.py: {len(parts)} part(s) into {rep.json_path} and {rep.md_path}")
    return 0 if total["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
