#!/usr/bin/python3
"""Plots of the closed-loop report, in the manner of Figs. 3-5 of Zhao et al. (IET CTA 2015).

Reads report.json and the trace CSVs that tva_report wrote into one directory and writes, per
scenario, next to report.md:
  <scenario>_states.png    sideslip and yaw rate against their references, every allocator
  <scenario>_path.png      X-Y path through the ISO 3888-1 lanes and cones
  <scenario>_steering.png  driver steering and the controller's compensation
  <scenario>_slip.png      longitudinal slip of each wheel
  <scenario>_torque.png    motor torque commands per wheel for mpc_golden and sca
Run with /usr/bin/python3 (Debian's matplotlib).
"""
import argparse
import csv
import json
import math
import os
import sys

WHEELS = ["fl", "fr", "rl", "rr"]
COLOURS = {"none": "#7f7f7f", "sca": "#1f77b4", "mpc_golden": "#d62728", "mpc_csim": "#ff7f0e",
           "mpc_exact": "#2ca02c", "mpc_rtl_core": "#8c564b"}
# mpc_rtl_core equals mpc_csim bit for bit: dotted over the dashed csim line, both stay visible.
STYLES = {"none": "-", "sca": "-", "mpc_golden": "-", "mpc_csim": "--", "mpc_exact": ":",
          "mpc_rtl_core": ":"}
DEG = 180.0 / math.pi


def load_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        raise ValueError(f"{path}: no data rows")
    head = rows[0]
    cols = {h: [] for h in head}
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != len(head):
            raise ValueError(f"{path}:{n}: {len(r)} fields, header has {len(head)}")
        for h, v in zip(head, r):
            cols[h].append(float(v))
    return cols


def style(ax, xlabel, ylabel, title=None):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.35)


def plot_scenario(plt, outdir, name, sc, traces, dpi):
    allocs = list(traces)
    t_end = max(tr["t"][-1] for tr in traces.values())
    title = f"{name}: mu = {sc['mu']:g}, {sc['speed_kmh']:g} km/h, grade {100 * sc['grade']:g} %"
    written = []

    # States: beta and gamma with references.
    fig, axs = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for a in allocs:
        tr = traces[a]
        axs[0].plot(tr["t"], [b * DEG for b in tr["beta"]], STYLES.get(a, "-"), color=COLOURS.get(a),
                    lw=1.2, label=a)
        axs[1].plot(tr["t"], [g * DEG for g in tr["gamma"]], STYLES.get(a, "-"), color=COLOURS.get(a),
                    lw=1.2, label=f"{a}: gamma")
        axs[1].plot(tr["t"], [g * DEG for g in tr["gamma_r"]], "--", color=COLOURS.get(a),
                    lw=0.9, alpha=0.8, label=f"{a}: gamma_r")
    bound = sc.get("beta_bound_deg")
    axs[0].axhline(0.0, color="k", lw=0.8, label="beta_r = 0")
    if bound:
        for s in (1, -1):
            axs[0].axhline(s * bound, color="k", ls=":", lw=0.8,
                           label="stability bound atan(0.02 mu g)" if s == 1 else None)
    style(axs[0], "", "sideslip beta [deg]", title)
    style(axs[1], "time [s]", "yaw rate [deg/s]")
    axs[0].legend(fontsize=8, ncol=3, loc="best")
    axs[1].legend(fontsize=7, ncol=2, loc="best")
    axs[1].set_xlim(0, t_end)
    fig.tight_layout()
    written.append(save(fig, outdir, f"{name}_states.png", dpi))
    plt.close(fig)

    # Path through the cones.
    course = sc["course"]
    fig, ax = plt.subplots(figsize=(11, 4.2))
    for lane in course["lanes"]:
        for yb in (lane["y_centre"] - lane["width"] / 2, lane["y_centre"] + lane["width"] / 2):
            ax.plot([lane["x0"], lane["x1"]], [yb, yb], color="#ff7f0e", lw=1.5)
    cx = [c[0] for c in course["cones"]]
    cy = [c[1] for c in course["cones"]]
    ax.plot(cx, cy, "^", color="#ff7f0e", ms=6, label="cones / lane lines")
    first = next(iter(traces.values()))
    xs = first["x"]
    ax.plot(xs, first["y_ref"], "k--", lw=0.8, label="reference centre-line")
    for a in allocs:
        tr = traces[a]
        ax.plot(tr["x"], tr["y"], STYLES.get(a, "-"), color=COLOURS.get(a), lw=1.3, label=a)
    x0 = course["x_entry"] - 20.0
    x1 = course["x_exit"] + 30.0
    ax.set_xlim(x0, x1)
    ys = [y for tr in traces.values() for x, y in zip(tr["x"], tr["y"]) if x0 <= x <= x1]
    ax.set_ylim(min(-2.0, min(ys) - 0.5), max(5.5, max(ys) + 0.5))
    style(ax, "X [m]", "Y [m]", title + " - path of the centre of gravity (axes not to the same scale)")
    ax.legend(fontsize=8, ncol=3, loc="upper right")
    fig.tight_layout()
    written.append(save(fig, outdir, f"{name}_path.png", dpi))
    plt.close(fig)

    # Steering.
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for a in allocs:
        tr = traces[a]
        axs[0].plot(tr["t"], [d * DEG for d in tr["delta_d"]], STYLES.get(a, "-"), color=COLOURS.get(a),
                    lw=1.2, label=a)
        axs[1].plot(tr["t"], [d * DEG for d in tr["delta_f"]], STYLES.get(a, "-"), color=COLOURS.get(a),
                    lw=1.2, label=a)
    style(axs[0], "", "driver delta_d [deg]", title + " - front-wheel steering")
    style(axs[1], "time [s]", "compensation delta_f [deg]")
    axs[0].legend(fontsize=8, ncol=4)
    axs[1].legend(fontsize=8, ncol=4)
    axs[1].set_xlim(0, t_end)
    fig.tight_layout()
    written.append(save(fig, outdir, f"{name}_steering.png", dpi))
    plt.close(fig)

    # Slip per wheel.
    fig, axs = plt.subplots(2, 2, figsize=(11, 6.5), sharex=True)
    for k, w in enumerate(WHEELS):
        ax = axs[k // 2][k % 2]
        for a in allocs:
            tr = traces[a]
            ax.plot(tr["t"], tr["kappa_" + w], STYLES.get(a, "-"), color=COLOURS.get(a), lw=1.0, label=a)
        style(ax, "time [s]" if k >= 2 else "", f"slip kappa_{w} [-]", f"wheel {w.upper()}")
        ax.set_xlim(0, t_end)
        if k == 0:
            ax.legend(fontsize=8, ncol=2)
    fig.suptitle(title + " - longitudinal slip", fontsize=11)
    fig.tight_layout()
    written.append(save(fig, outdir, f"{name}_slip.png", dpi))
    plt.close(fig)

    # Torques of sca, mpc_golden and the hardware allocator (the RTL in the loop when it ran, else
    # the C simulation), in the manner of the paper's Fig. 7.
    hw = "mpc_rtl_core" if "mpc_rtl_core" in traces else "mpc_csim"
    shown = [a for a in ("sca", "mpc_golden", hw) if a in traces]
    if shown:
        fig, axs = plt.subplots(len(shown), 1, figsize=(9, 3.3 * len(shown) + 0.4), sharex=True,
                                squeeze=False)
        wc = {"fl": "#1f77b4", "fr": "#d62728", "rl": "#2ca02c", "rr": "#9467bd"}
        for k, a in enumerate(shown):
            ax = axs[k][0]
            tr = traces[a]
            for w in WHEELS:
                ax.plot(tr["t"], tr["tc_" + w], color=wc[w], lw=1.0, label=f"Tc {w.upper()}")
            ax.plot(tr["t"], [t / 4 for t in tr["tt"]], "k--", lw=0.8, label="Tt / 4")
            note = " (equal torques per side: FL on RL, FR on RR)" if a == "sca" else ""
            style(ax, "time [s]" if k == len(shown) - 1 else "", "torque command [Nm]",
                  f"{title} - {a}{note}")
            ax.legend(fontsize=8, ncol=5, loc="upper left")
            ax.set_xlim(0, t_end)
        fig.tight_layout()
        written.append(save(fig, outdir, f"{name}_torque.png", dpi))
        plt.close(fig)
    return written


def save(fig, outdir, fname, dpi):
    path = os.path.join(outdir, fname)
    fig.savefig(path, dpi=dpi)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR",
                    help="directory with report.json and the trace CSVs (tva_report --out)")
    ap.add_argument("--dpi", type=int, default=130, help="resolution of the PNGs (default 130)")
    args = ap.parse_args(argv)
    rj = os.path.join(args.report, "report.json")
    try:
        with open(rj) as f:
            report = json.load(f)
    except OSError as e:
        print(f"plot_report.py: cannot read {rj}: {e.strerror}", file=sys.stderr)
        return 1
    except json.JSONDecodeError as e:
        print(f"plot_report.py: {rj} is not valid JSON: {e}", file=sys.stderr)
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_report.py: matplotlib not found; run with /usr/bin/python3", file=sys.stderr)
        return 1
    scenarios = report.get("scenarios")
    if not isinstance(scenarios, dict) or not scenarios:
        print(f"plot_report.py: {rj} has no scenarios", file=sys.stderr)
        return 1
    for name, sc in scenarios.items():
        traces = {}
        for a, m in sc.get("allocators", {}).items():
            if "trace" not in m:
                continue
            try:
                traces[a] = load_trace(os.path.join(args.report, m["trace"]))
            except (OSError, ValueError) as e:
                print(f"plot_report.py: {e}", file=sys.stderr)
                return 1
        if not traces:
            print(f"plot_report.py: scenario {name} has no traces", file=sys.stderr)
            return 1
        for p in plot_scenario(plt, args.report, name, sc, traces, args.dpi):
            print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
