#!/usr/bin/python3
"""Plot the word-length sweep of the fixed-point allocator (sweep.csv of tva_wordlength_sweep).

Draws sweep.png: median and p99 cost gap against the golden PSO versus the fraction bits of the
slip state, one line per coefficient width, log y axis, the targets (dashed) and the targets
divided by the margin the chosen widths keep (dotted), both read from sweep.csv (the tool writes
them from hls/alloc/csim_quality.hpp), and the chosen configuration (FxConfig) circled.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Gaps at or below this floor (including negative medians: the fixed-point plan was better) are
# drawn on the floor, since a log axis cannot show them.
FLOOR = 1e-4


def read_rows(path):
    need = ["slip_frac_bits", "coef_width", "chosen", "gap_median_pct", "gap_p99_pct",
            "target_median_pct", "target_p99_pct", "margin"]
    with open(path, newline="") as f:
        rd = csv.DictReader(f)
        missing = [c for c in need if c not in (rd.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: missing column(s) {', '.join(missing)}")
        rows = []
        for k, r in enumerate(rd, start=2):
            try:
                rows.append({
                    "slip": int(r["slip_frac_bits"]),
                    "coef": int(r["coef_width"]),
                    "chosen": r["chosen"].strip() == "1",
                    "median": float(r["gap_median_pct"]),
                    "p99": float(r["gap_p99_pct"]),
                    "t_median": float(r["target_median_pct"]),
                    "t_p99": float(r["target_p99_pct"]),
                    "margin": float(r["margin"]),
                })
            except (TypeError, ValueError) as e:
                raise ValueError(f"{path}:{k}: bad value ({e})") from None
    if not rows:
        raise ValueError(f"{path}: no rows")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default=".", help="folder holding sweep.csv (default: .)")
    ap.add_argument("--out", help="PNG to write (default: DIR/sweep.png)")
    a = ap.parse_args()
    src = os.path.join(a.dir, "sweep.csv")
    out = a.out or os.path.join(a.dir, "sweep.png")
    try:
        rows = read_rows(src)
    except (OSError, ValueError) as e:
        print(f"plot_sweep.py: error: {e}", file=sys.stderr)
        return 1

    t_median, t_p99, margin = rows[0]["t_median"], rows[0]["t_p99"], rows[0]["margin"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    widths = sorted({r["coef"] for r in rows}, reverse=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, key, target, title in ((axes[0], "median", t_median, "median gap"),
                                   (axes[1], "p99", t_p99, "p99 gap")):
        for ci, w in enumerate(widths):
            pts = sorted((r for r in rows if r["coef"] == w), key=lambda r: r["slip"])
            xs = [r["slip"] for r in pts]
            ys = [max(r[key], FLOOR) for r in pts]
            ax.plot(xs, ys, marker="o", color=colours[ci % len(colours)],
                    label=f"coef width {w} b")
        for r in rows:
            if r["chosen"]:
                ax.plot(r["slip"], max(r[key], FLOOR), marker="o", markersize=14,
                        markerfacecolor="none", markeredgecolor="black", markeredgewidth=1.5,
                        linestyle="none", label="chosen (FxConfig)")
        ax.axhline(target, color="red", linestyle="--", linewidth=1.2)
        ax.annotate(f"target {target:g} %", xy=(0.99, target), xycoords=("axes fraction", "data"),
                    xytext=(0, 3), textcoords="offset points", color="red", fontsize=9,
                    ha="right")
        ax.axhline(target / margin, color="red", linestyle=":", linewidth=1.0)
        ax.annotate(f"with margin x{margin:g}: {target / margin:g} %", xy=(0.99, target / margin),
                    xycoords=("axes fraction", "data"), xytext=(0, 3),
                    textcoords="offset points", color="red", fontsize=8, ha="right")
        ax.set_yscale("log")
        ax.set_xlabel("slip state fraction bits")
        ax.set_title(title)
        ax.set_xticks(sorted({r["slip"] for r in rows}))
        ax.grid(True, which="major", alpha=0.4)
        ax.grid(True, which="minor", alpha=0.1)
    floored = any(min(r["median"], r["p99"]) < FLOOR for r in rows)
    axes[0].set_ylabel("cost gap vs golden PSO [%]" + (f" (floor {FLOOR:g})" if floored else ""))
    lo = min(max(min(r["median"], r["p99"]), FLOOR) for r in rows)
    hi = max(max(r["median"], r["p99"]) for r in rows)
    axes[0].set_ylim(lo / 2.0, max(t_p99 * 4.0, hi * 2.0))
    handles, labels = axes[1].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9, frameon=False)
    fig.suptitle("Fixed-point allocator word-length sweep: cost gap against the golden PSO")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
