#!/usr/bin/python3
"""Plots of the closed-loop report, in the manner of Figs. 3-5 and 7 of Zhao et al. (IET CTA 2015).

Reads report.json and the trace CSVs that tva_report wrote into one directory and writes, per
scenario, next to report.md:
  <scenario>_states.png     sideslip and yaw rate against their references, every allocator
                            (Fig. 4a)
  <scenario>_path.png       X-Y path through the ISO 3888-1 lanes and cones and, when the road
                            has a grade, the elevation Z along X (Fig. 4b, X-Y-Z)
  <scenario>_steering.png   driver steering delta_d, the controller's compensation delta_f, the
                            applied front-wheel angle delta, and a local expansion of delta around
                            the lane-change peak where the allocators differ most (Fig. 4c, 4d)
  <scenario>_slip.png       longitudinal slip of each wheel (Fig. 5a)
  <scenario>_torque.png     motor torque commands per wheel for sca, mpc_golden and the hardware
                            allocator (mpc_rtl, else mpc_rtl_core, else mpc_csim) (Fig. 5b)
  <scenario>_fig7_rtl.png   only for a scenario with an mpc_rtl trace: the FPGA board top (RTL)
                            in the loop over the simulated serial link, as the paper's Fig. 7
                            (sideslip, yaw rate, slip ratio, torque), sca and mpc_golden thin
Every allocator keeps one colour and line style in every figure. mpc_csim, mpc_rtl_core and
mpc_rtl are equal bit for bit: mpc_csim is a wide pale line, mpc_rtl_core dashed and mpc_rtl
dotted over it, so all three stay visible.
Run with /usr/bin/python3 (Debian's matplotlib). Exit status 1 on unreadable or malformed input.
"""
import argparse
import csv
import json
import math
import os
import sys

WHEELS = ["fl", "fr", "rl", "rr"]
DEG = 180.0 / math.pi

# Allocator -> (colour, line style, width, alpha, z-order, legend label). The drawing order
# follows the z-order so that the bit-identical hardware lines end on top of each other.
ALLOCATORS = {
    "none": ("#8c8c8c", "-", 1.3, 1.0, 2, "none (no control)"),
    "sca": ("#1f77b4", "-", 1.4, 1.0, 3, "sca (pseudo-inverse)"),
    "mpc_exact": ("#2ca02c", (0, (1.5, 1.5)), 1.5, 1.0, 4, "mpc_exact (SLSQP optimum)"),
    "mpc_golden": ("#d62728", "-", 1.3, 1.0, 5, "mpc_golden (PSO, double)"),
    "mpc_csim": ("#ff7f0e", "-", 3.6, 0.40, 6, "mpc_csim (fixed-point C++)"),
    "mpc_rtl_core": ("#6b3e26", (0, (5, 3)), 1.3, 1.0, 7, "mpc_rtl_core (RTL core)"),
    "mpc_rtl": ("#9467bd", (0, (1, 1.6)), 2.0, 1.0, 8, "mpc_rtl (board RTL over RS232)"),
}
EXTRA_COLOURS = ["#17becf", "#bcbd22", "#e377c2", "#7f7f7f"]
# Wheels in the per-wheel figures, apart from the allocator colours: left teal, right magenta;
# front wide and pale, rear dashed and dark over it (sca gives front and rear the same torque).
WHEEL_COLOURS = {"fl": "#26a69a", "fr": "#d81b60", "rl": "#00514a", "rr": "#7a0b3a"}
WHEEL_STYLES = {"fl": "-", "fr": "-", "rl": (0, (4, 2)), "rr": (0, (4, 2))}
WHEEL_WIDTH = {"fl": 2.0, "fr": 2.0, "rl": 0.8, "rr": 0.8}
WHEEL_ALPHA = {"fl": 0.6, "fr": 0.6, "rl": 1.0, "rr": 1.0}
TRACE_COLUMNS = ["t", "x", "y", "beta", "gamma", "gamma_r", "y_ref", "delta_d", "delta_f", "delta",
                 "tt"] + ["tc_" + w for w in WHEELS] + ["kappa_" + w for w in WHEELS]


class InputError(Exception):
    """Malformed report.json or trace: the message names the file and what is wrong."""


def style_of(a, order):
    if a in ALLOCATORS:
        c, ls, lw, al, z, lab = ALLOCATORS[a]
    else:
        c = EXTRA_COLOURS[order.index(a) % len(EXTRA_COLOURS)]
        ls, lw, al, z, lab = "-", 1.2, 1.0, 1, a
    return {"color": c, "ls": ls, "lw": lw, "alpha": al, "zorder": z, "label": lab}


def ordered(allocs):
    known = [a for a in ALLOCATORS if a in allocs]
    return known + [a for a in allocs if a not in ALLOCATORS]


def load_trace(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    head = rows[0]
    missing = [c for c in TRACE_COLUMNS if c not in head]
    if missing:
        raise InputError(f"{path}: columns missing: {', '.join(missing)}")
    cols = {h: [] for h in head}
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != len(head):
            raise InputError(f"{path}:{n}: {len(r)} fields, header has {len(head)}")
        try:
            for h, v in zip(head, r):
                cols[h].append(float(v))
        except ValueError:
            raise InputError(f"{path}:{n}: a field is not a number") from None
    return cols


def check_scenario(rj, name, sc):
    """Raises InputError unless the scenario has what the plots read."""
    where = f"{rj}: scenario {name}"
    if not isinstance(sc, dict):
        raise InputError(f"{where} is not an object")
    for k in ("mu", "speed_kmh", "grade"):
        if not isinstance(sc.get(k), (int, float)):
            raise InputError(f"{where}: '{k}' missing or not a number")
    course = sc.get("course")
    if not isinstance(course, dict):
        raise InputError(f"{where}: 'course' missing")
    for k in ("x_entry", "x_exit", "lanes", "cones"):
        if k not in course:
            raise InputError(f"{where}: course.{k} missing")
    try:
        for lane in course["lanes"]:
            float(lane["x0"]), float(lane["x1"]), float(lane["y_centre"]), float(lane["width"])
        for c in course["cones"]:
            float(c[0]), float(c[1])
    except (KeyError, IndexError, TypeError, ValueError):
        raise InputError(f"{where}: course.lanes / course.cones malformed") from None
    if not isinstance(sc.get("allocators"), dict):
        raise InputError(f"{where}: 'allocators' missing or not an object")


def axes_style(ax, xlabel, ylabel, title=None):
    if xlabel:
        ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, loc="left")
    ax.grid(True, alpha=0.3, lw=0.6)


def finish(fig, title, handles, labels=None, ncol=4):
    """Title and legend above the axes, outside the data: both are placed first, then the
    constrained layout is confined to the space below them (Matplotlib 3.6 leaves figure legends
    out of the layout)."""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    hgt = fig.get_window_extent(r).height
    t = fig.text(0.5, 1 - 6 / hgt, title, ha="center", va="top", fontsize=11.5)
    bottom = t.get_window_extent(r).y0 / hgt
    if handles:
        kw = {"labels": labels} if labels else {}
        leg = fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, bottom),
                         ncol=min(len(handles), ncol), frameon=False, fontsize=8.5,
                         handlelength=3.2, columnspacing=1.6, **kw)
        bottom = leg.get_window_extent(r).y0 / hgt
    fig.get_layout_engine().set(rect=(0, 0, 1, bottom - 2 / hgt))


def plot_allocs(ax, np, traces, order, key, scale=1.0, xkey="t", **over):
    hs = []
    for a in order:
        tr = traces[a]
        st = style_of(a, order)
        st.update(over)
        (h,) = ax.plot(tr[xkey], np.asarray(tr[key]) * scale, **st)
        hs.append(h)
    return hs


def zoom_window(np, traces, order, key):
    """(t0, t1, y0, y1) of the local expansion: the peak of |key| (above half the largest) where
    the controlled allocators spread the most, +- 0.22 s, y limits from the controlled lines."""
    ctl = [a for a in order if a != "none"] or order
    ref = "mpc_golden" if "mpc_golden" in ctl else ctl[0]
    t = np.asarray(traces[ref]["t"])
    ys = np.array([np.interp(t, traces[a]["t"], np.asarray(traces[a][key]) * DEG) for a in ctl])
    yr = ys[ctl.index(ref)]
    spread = ys.max(axis=0) - ys.min(axis=0)
    mag = np.abs(yr)
    peaks = [i for i in range(1, len(t) - 1)
             if mag[i] >= mag[i - 1] and mag[i] > mag[i + 1] and mag[i] >= 0.5 * mag.max()]
    half = 0.22
    if peaks:
        def score(i):
            sel = np.abs(t - t[i]) <= 0.25
            return spread[sel].max()
        tc = t[max(peaks, key=score)]
    else:
        tc = t[int(np.argmax(spread))]
    sel = np.abs(t - tc) <= half
    lo, hi = ys[:, sel].min(), ys[:, sel].max()
    pad = max(0.08 * (hi - lo), 1e-3)
    return tc - half, tc + half, lo - pad, hi + pad


def plot_states(plt, np, name, sc, traces, order, title, t_end):
    fig, axs = plt.subplots(2, 1, figsize=(10, 7), sharex=True, layout="constrained")
    hs = plot_allocs(axs[0], np, traces, order, "beta", DEG)
    plot_allocs(axs[1], np, traces, order, "gamma", DEG)
    for a in order:
        st = style_of(a, order)
        axs[1].plot(traces[a]["t"], np.asarray(traces[a]["gamma_r"]) * DEG, color=st["color"],
                    ls=(0, (3, 2)), lw=0.8, alpha=0.75, zorder=1)
    extra = [axs[0].axhline(0.0, color="k", lw=0.8, label="reference beta_r = 0")]
    bound = sc.get("beta_bound_deg")
    if bound:
        for s in (1, -1):
            h = axs[0].axhline(s * bound, color="k", ls=":", lw=0.9,
                               label=f"stability bound atan(0.02 mu g) = {bound:.2f} deg")
        extra.append(h)
    axes_style(axs[0], "", "sideslip angle beta [deg]", "(a) sideslip angle")
    axes_style(axs[1], "time [s]", "yaw rate gamma [deg/s]", "(b) yaw rate and its reference")
    axs[0].legend(handles=extra, loc="upper left", fontsize=8)
    proxy = [plt.Line2D([], [], color="k", lw=1.3, label="gamma (measured)"),
             plt.Line2D([], [], color="k", ls=(0, (3, 2)), lw=0.8,
                        label="gamma_r (reference model, eqs. 1-4), colour of its run")]
    axs[1].legend(handles=proxy, loc="upper left", fontsize=8)
    axs[1].set_xlim(0, t_end)
    finish(fig, title + " - vehicle states", hs)
    return fig


def plot_path(plt, np, name, sc, traces, order, title):
    course = sc["course"]
    grades = [g for tr in traces.values() for g in tr.get("grade", [])]
    has_grade = any(abs(g) > 0 for g in grades) and all("grade" in tr for tr in traces.values())
    if has_grade:
        fig, axs = plt.subplots(2, 1, figsize=(12, 6.6), sharex=True, layout="constrained",
                                gridspec_kw={"height_ratios": [2.3, 1]})
        ax = axs[0]
    else:
        fig, ax = plt.subplots(figsize=(12, 4.6), layout="constrained")
    for lane in course["lanes"]:
        for yb in (lane["y_centre"] - lane["width"] / 2, lane["y_centre"] + lane["width"] / 2):
            ax.plot([lane["x0"], lane["x1"]], [yb, yb], color="#f28e2b", lw=1.4, zorder=1)
    cx = [c[0] for c in course["cones"]]
    cy = [c[1] for c in course["cones"]]
    h_cones = ax.plot(cx, cy, "^", color="#f28e2b", ms=5.5, zorder=1,
                      label="cones and lane lines (ISO 3888-1)")[0]
    first = traces[order[0]]
    h_ref = ax.plot(first["x"], first["y_ref"], color="k", ls=(0, (4, 2)), lw=0.9, zorder=1,
                    label="reference centre-line")[0]
    hs = plot_allocs(ax, np, traces, order, "y", xkey="x")
    x_end = max(tr["x"][-1] for tr in traces.values())
    x0 = min(0.0, course["x_entry"] - 20.0) if has_grade else course["x_entry"] - 20.0
    x1 = x_end if has_grade else course["x_exit"] + 30.0
    ys = [y for tr in traces.values() for x, y in zip(tr["x"], tr["y"]) if x0 <= x <= x1]
    ax.set_xlim(x0, x1)
    ax.set_ylim(min(-2.0, min(ys) - 0.5), max(5.5, max(ys) + 0.9))
    axes_style(ax, "" if has_grade else "X [m]", "Y [m]",
               "(b) path of the centre of gravity (X and Y not to the same scale)")
    ax.legend(handles=[h_cones, h_ref], loc="upper left", fontsize=8)
    if has_grade:
        # Elevation of the centre of gravity: Z = integral of tan(theta) dX along the ground X.
        zax = axs[1]
        for a in order:
            tr = traces[a]
            x = np.asarray(tr["x"])
            g = np.asarray(tr["grade"])
            z = np.concatenate([[0.0], np.cumsum(0.5 * (g[1:] + g[:-1]) * np.diff(x))])
            st = style_of(a, order)
            zax.plot(x, z, **st)
        x_s = sc.get("slope_start_x")
        if isinstance(x_s, (int, float)) and x_s < x1:
            for a_ in axs:
                a_.axvspan(x_s, x1, color="#d9c9a3", alpha=0.25, lw=0, zorder=0)
            zax.annotate(f"grade {100 * sc['grade']:g} % from X = {x_s:g} m", xy=(x_s, 0.0),
                         xytext=(-8, 12), textcoords="offset points", ha="right", fontsize=8.5,
                         arrowprops={"arrowstyle": "->", "lw": 0.8})
        axes_style(zax, "X [m]", "elevation Z [m]",
                   "elevation Z of the centre of gravity (shaded: slope)")
        zax.set_ylim(bottom=-0.5)
    finish(fig, title + " - displacement X-Y" + ("-Z" if has_grade else ""), hs)
    return fig


def plot_steering(plt, np, name, sc, traces, order, title, t_end):
    fig = plt.figure(figsize=(13, 8), layout="constrained")
    gs = fig.add_gridspec(3, 2, width_ratios=[2.1, 1])
    ax_d = fig.add_subplot(gs[0, 0])
    ax_f = fig.add_subplot(gs[1, 0], sharex=ax_d)
    ax_s = fig.add_subplot(gs[2, 0], sharex=ax_d)
    ax_z = fig.add_subplot(gs[:, 1])
    hs = plot_allocs(ax_d, np, traces, order, "delta_d", DEG)
    plot_allocs(ax_f, np, traces, order, "delta_f", DEG)
    plot_allocs(ax_s, np, traces, order, "delta", DEG)
    plot_allocs(ax_z, np, traces, order, "delta", DEG)
    axes_style(ax_d, "", "delta_d [deg]", "driver steering angle delta_d (preview driver)")
    axes_style(ax_f, "", "delta_f [deg]", "compensation delta_f (upper controller; 0 for none)")
    axes_style(ax_s, "time [s]", "delta [deg]",
               "(c) front-wheel steering angle delta = delta_d + delta_f")
    ax_s.set_xlim(0, t_end)
    for a_ in (ax_d, ax_f):
        a_.tick_params(labelbottom=False)
    t0, t1, y0, y1 = zoom_window(np, traces, order, "delta")
    ax_z.set_xlim(t0, t1)
    ax_z.set_ylim(y0, y1)
    axes_style(ax_z, "time [s]", "delta [deg]", "(d) local expansion of delta")
    rect, connectors = ax_s.indicate_inset((t0, y0, t1 - t0, y1 - y0), inset_ax=ax_z,
                                           edgecolor="k", lw=0.8, alpha=0.8)
    # The connectors would cross the panels above: the rectangle and its label mark the window.
    rect.set_in_layout(False)
    for art in connectors:
        art.set_visible(False)
        art.set_in_layout(False)
    ax_s.annotate("(d)", xy=(t1, y1), xytext=(4, 2), textcoords="offset points", fontsize=8.5)
    ax_z.xaxis.set_major_locator(plt.MaxNLocator(6))
    finish(fig, title + " - steering angle", hs)
    return fig


# Slip axis of the slip figure: a spinning wheel (|kappa| up to hundreds) would flatten every
# other line, so the axis stops here and the off-scale maxima are written in the panel.
SLIP_AXIS = (-0.06, 0.36)
PAPER_MPC_SLIP = 0.02    # Section 5.2.2: "kappa is controlled in the range of 0.02 by MPC"
PAPER_NONE_SLIP = 0.3    # "the kappa on no-control condition is beyond 0.3"


def plot_slip(plt, np, name, sc, traces, order, title, t_end):
    fig, axs = plt.subplots(2, 2, figsize=(12, 7), sharex=True, layout="constrained")
    hs = []
    allocs = sc.get("allocators", {})
    big = max((float(np.max(np.abs(np.asarray(tr["kappa_" + w])))) for tr in traces.values()
               for w in WHEELS), default=0.0)
    clip = big > SLIP_AXIS[1]
    for k, w in enumerate(WHEELS):
        ax = axs[k // 2][k % 2]
        hs = plot_allocs(ax, np, traces, order, "kappa_" + w)
        axes_style(ax, "time [s]" if k >= 2 else "", f"slip ratio kappa_{w} [-]",
                   f"wheel {w.upper()}")
        ax.set_xlim(0, t_end)
        peak = next((a["kappa_peak"][k] for a in allocs.values()
                     if isinstance(a.get("kappa_peak"), list) and len(a["kappa_peak"]) == 4), None)
        if peak is not None:
            ax.axhline(peak, color="#555555", ls=(0, (6, 3)), lw=0.9, zorder=1)
            ax.text(0.01 * t_end, peak, f" tyre force peak {peak:.3f}", va="bottom", fontsize=7,
                    color="#555555")
        ax.axhspan(-PAPER_MPC_SLIP, PAPER_MPC_SLIP, color="#2ca02c", alpha=0.08, zorder=0)
        if clip:
            ax.set_ylim(*SLIP_AXIS)
            ax.axhline(PAPER_NONE_SLIP, color="#8c8c8c", ls=":", lw=0.9, zorder=1)
            off = []
            for a in order:
                m = float(np.max(np.abs(np.asarray(traces[a]["kappa_" + w]))))
                if m > SLIP_AXIS[1]:
                    off.append(f"{a}: max |kappa| {m:.3g}")
            if off:
                ax.text(0.99, 0.97, "off scale\n" + "\n".join(off), transform=ax.transAxes,
                        ha="right", va="top", fontsize=7,
                        bbox=dict(boxstyle="round", fc="white", ec="#bbbbbb", alpha=0.9))
    note = ("\n(green band: the paper's MPC range |kappa| <= 0.02; dashed: the tyre's force peak"
            + ("; dotted: the paper's no-control 0.3)" if clip else ")"))
    finish(fig, title + " - (a) tyre longitudinal slip ratio" + note, hs)
    return fig


def wheel_lines(ax, np, tr, key, lw=1.0, ref_tt=False):
    hs = []
    for w in WHEELS:
        (h,) = ax.plot(tr["t"], np.asarray(tr[key + w]), color=WHEEL_COLOURS[w], ls=WHEEL_STYLES[w],
                       lw=WHEEL_WIDTH[w] * lw, alpha=WHEEL_ALPHA[w], zorder=5, label=f"{w.upper()}")
        hs.append(h)
    if ref_tt:
        (h,) = ax.plot(tr["t"], np.asarray(tr["tt"]) / 4, color="k", ls=(0, (1, 1.5)), lw=1.0,
                       zorder=6, label="Tt / 4 (driver's total torque per wheel)")
        hs.append(h)
    return hs


def plot_torque(plt, np, name, sc, traces, order, title, t_end):
    hw = next((a for a in ("mpc_rtl", "mpc_rtl_core", "mpc_csim") if a in traces), None)
    shown = [a for a in ("sca", "mpc_golden", hw) if a and a in traces]
    if not shown:
        return None
    fig, axs = plt.subplots(len(shown), 1, figsize=(10, 2.7 * len(shown) + 0.9), sharex=True,
                            squeeze=False, layout="constrained")
    notes = {"sca": " - equal torques per side (FL on RL, FR on RR)",
             "mpc_rtl": " - equal to mpc_csim and mpc_rtl_core bit for bit",
             "mpc_rtl_core": " - equal to mpc_csim bit for bit"}
    hs = []
    lo = min(min(traces[a]["tc_" + w]) for a in shown for w in WHEELS)
    hi = max(max(traces[a]["tc_" + w]) for a in shown for w in WHEELS)
    pad = 0.06 * (hi - lo)
    for k, a in enumerate(shown):
        ax = axs[k][0]
        hs = wheel_lines(ax, np, traces[a], "tc_", ref_tt=True)
        axes_style(ax, "time [s]" if k == len(shown) - 1 else "", "torque Tc [Nm]",
                   f"{style_of(a, order)['label']}{notes.get(a, '')}")
        ax.title.set_color(style_of(a, order)["color"])
        ax.set_xlim(0, t_end)
        ax.set_ylim(lo - pad, hi + pad)
    finish(fig, title + " - (b) motor torque commands (|Tc| <= 500 Nm, sum = Tt)", hs, ncol=5)
    return fig


def plot_fig7(plt, np, name, sc, traces, order, title, t_end, report):
    rtl = traces["mpc_rtl"]
    refs = [a for a in ("sca", "mpc_golden") if a in traces]
    link = report.get("link") if isinstance(report.get("link"), dict) else {}
    baud = link.get("baud")
    line = f"a simulated {baud:,.0f}-baud RS232 line" if isinstance(baud, (int, float)) \
        else "a simulated RS232 line"
    fig, axs = plt.subplots(2, 2, figsize=(13, 8), sharex=True, layout="constrained")
    a_b, a_g, a_k, a_t = axs[0][0], axs[0][1], axs[1][0], axs[1][1]
    rtl_st = dict(style_of("mpc_rtl", order), ls="-", lw=2.2, alpha=1.0, zorder=5)

    def thin(a):
        st = style_of(a, order)
        return {"color": st["color"], "lw": 0.7, "ls": "-", "alpha": 0.9, "zorder": 6,
                "label": st["label"]}

    h_rtl = a_b.plot(rtl["t"], np.asarray(rtl["beta"]) * DEG, **rtl_st)[0]
    h_refs = [a_b.plot(traces[a]["t"], np.asarray(traces[a]["beta"]) * DEG, **thin(a))[0]
              for a in refs]
    bound = sc.get("beta_bound_deg")
    if bound:
        for s in (1, -1):
            a_b.axhline(s * bound, color="k", ls=":", lw=0.9)
        a_b.annotate(f"stability bound atan(0.02 mu g) = {bound:.2f} deg", xy=(0, bound),
                     xytext=(4, -3), textcoords="offset points", va="top", fontsize=8)
    axes_style(a_b, "", "sideslip angle beta [deg]", "(a) sideslip angle")

    a_g.plot(rtl["t"], np.asarray(rtl["gamma"]) * DEG, **rtl_st)
    for a in refs:
        a_g.plot(traces[a]["t"], np.asarray(traces[a]["gamma"]) * DEG, **thin(a))
    h_gr = a_g.plot(rtl["t"], np.asarray(rtl["gamma_r"]) * DEG, color="k", ls=(0, (3, 2)), lw=1.0,
                    zorder=7, label="gamma_r (reference of the mpc_rtl run)")[0]
    axes_style(a_g, "", "yaw rate gamma [deg/s]", "(b) yaw rate")
    a_g.legend(handles=[h_gr], loc="upper left", fontsize=8)

    hw = wheel_lines(a_k, np, rtl, "kappa_", lw=1.2)
    for a in refs:
        for w in WHEELS:
            a_k.plot(traces[a]["t"], traces[a]["kappa_" + w], **dict(thin(a), lw=0.7, zorder=3))
    axes_style(a_k, "time [s]", "slip ratio kappa [-]",
               "(c) slip ratio response, per wheel (sca, mpc_golden thin, underneath)")
    wheel_lines(a_t, np, rtl, "tc_", lw=1.2, ref_tt=True)
    for a in refs:
        for w in WHEELS:
            a_t.plot(traces[a]["t"], traces[a]["tc_" + w], **dict(thin(a), lw=0.7, zorder=3))
    axes_style(a_t, "time [s]", "torque command Tc [Nm]",
               "(d) torque response, per wheel (sca, mpc_golden thin, underneath)")
    hw_t = [plt.Line2D([], [], color=WHEEL_COLOURS[w], ls=WHEEL_STYLES[w], lw=1.2 * WHEEL_WIDTH[w],
                       alpha=WHEEL_ALPHA[w], label=f"mpc_rtl {w.upper()}") for w in WHEELS]
    a_k.legend(handles=hw_t, loc="upper left", fontsize=8, ncol=2)
    a_t.legend(handles=[plt.Line2D([], [], color="k", ls=(0, (1, 1.5)), lw=1.0,
                                   label="Tt / 4")], loc="upper left", fontsize=8)
    del hw
    a_t.set_xlim(0, t_end)

    run = link.get("runs", {}).get(name, {}) if isinstance(link.get("runs"), dict) else {}
    facts = []
    if isinstance(run.get("steps_compared"), (int, float)):
        facts.append(f"torques equal to mpc_csim bit for bit in "
                     f"{run['steps_compared'] - run.get('steps_mismatched', 0):,.0f} of "
                     f"{run['steps_compared']:,.0f} steps")
    if all(isinstance(run.get(k), (int, float)) for k in ("answered", "requests")):
        facts.append(f"{run['answered']:,.0f} of {run['requests']:,.0f} requests answered, "
                     f"{run.get('fallbacks', 0):,.0f} fallbacks")
    lat = run.get("loop_latency_us_min", link.get("loop_latency_us"))
    if isinstance(lat, (int, float)):
        facts.append(f"loop latency {lat:,.0f} us on the pins")
    if facts:
        a_b.text(0.99, 0.03, "\n".join(facts), transform=a_b.transAxes, ha="right", va="bottom",
                 fontsize=8, bbox={"boxstyle": "round", "fc": "white", "ec": "0.7", "alpha": 0.9})
    finish(fig, f"{title} - FPGA board top (RTL, Verilated) in the loop over {line}\n"
           "mpc_rtl: plant -> RS232 bits -> UART -> frame decoder -> allocator -> encoder -> "
           "UART -> plant, in the manner of the paper's Fig. 7",
           [h_rtl] + h_refs, labels=["mpc_rtl (FPGA board RTL over the serial link)"] +
           [f"{style_of(a, order)['label']}, for reference (thin)" for a in refs], ncol=3)
    return fig


def plot_scenario(plt, np, outdir, name, sc, traces, dpi, report):
    order = ordered(list(traces))
    t_end = max(tr["t"][-1] for tr in traces.values())
    title = f"{name}: mu = {sc['mu']:g}, {sc['speed_kmh']:g} km/h, grade {100 * sc['grade']:g} %"
    figs = [("states", plot_states(plt, np, name, sc, traces, order, title, t_end)),
            ("path", plot_path(plt, np, name, sc, traces, order, title)),
            ("steering", plot_steering(plt, np, name, sc, traces, order, title, t_end)),
            ("slip", plot_slip(plt, np, name, sc, traces, order, title, t_end)),
            ("torque", plot_torque(plt, np, name, sc, traces, order, title, t_end))]
    if "mpc_rtl" in traces:
        figs.append(("fig7_rtl", plot_fig7(plt, np, name, sc, traces, order, title, t_end, report)))
    written = []
    for suffix, fig in figs:
        if fig is None:
            continue
        path = os.path.join(outdir, f"{name}_{suffix}.png")
        fig.savefig(path, dpi=dpi)
        plt.close(fig)
        written.append(path)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR",
                    help="directory with report.json and the trace CSVs (tva_report --out)")
    ap.add_argument("--dpi", type=int, default=130, help="resolution of the PNGs (default 130)")
    args = ap.parse_args(argv)
    if args.dpi < 20 or args.dpi > 1200:
        ap.error("--dpi must be between 20 and 1200")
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
    if not isinstance(report, dict):
        print(f"plot_report.py: {rj}: the top level is not an object", file=sys.stderr)
        return 1
    scenarios = report.get("scenarios")
    if not isinstance(scenarios, dict) or not scenarios:
        print(f"plot_report.py: {rj} has no scenarios", file=sys.stderr)
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError:
        print("plot_report.py: matplotlib or numpy not found; run with /usr/bin/python3",
              file=sys.stderr)
        return 1
    plt.rcParams.update({"font.size": 9.5, "axes.titlesize": 10, "axes.labelsize": 9.5,
                         "legend.fontsize": 8.5, "figure.titlesize": 11.5,
                         "figure.constrained_layout.h_pad": 0.06})
    try:
        loaded = {}
        for name, sc in scenarios.items():
            check_scenario(rj, name, sc)
            traces = {}
            for a, m in sc["allocators"].items():
                if isinstance(m, dict) and "trace" in m:
                    traces[a] = load_trace(os.path.join(args.report, str(m["trace"])))
            if not traces:
                raise InputError(f"{rj}: scenario {name} has no traces")
            loaded[name] = traces
    except InputError as e:
        print(f"plot_report.py: {e}", file=sys.stderr)
        return 1
    for name, traces in loaded.items():
        for p in plot_scenario(plt, np, args.report, name, scenarios[name], traces, args.dpi,
                               report):
            print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
