#!/usr/bin/python3
"""This design against Zhao et al. (IET CTA 2015), Section 5.4 and Table 3: cycles per solve, loop
latency over the serial link, FPGA resources.

Reads report.json (tva_report and the merge_*.py / synthesis scripts) and writes next to it:
  compare_paper.png      (a) cycles per solve, log scale: the paper's PSO-v1 ("paper".cycles)
                             against this design's C++ cycle model and its RTL ("rtl"), the ratio
                             annotated, the bound of the evaluator's schedule as a line
                         (b) loop latency per control period at every baud rate of "link".rates:
                             request frame / solve / response frame, short request and the long
                             one (t_prev carried), against the control period, with the paper's
                             solve time as its own bar; right: the fast rate in detail
                         (c) resources of the allocator core ("synthesis": lut6, mul18) against
                             the budget and the paper's LUTs ("paper".luts); Quartus figures when
                             "synthesis".quartus is there; a note when nothing was synthesised
  synthesis_blocks.png   lut6, ff and mul18 of every block ("synthesis".blocks) in hierarchy
                         order (only when "synthesis".blocks is there)
A missing section or key leaves its bar out with a warning on stderr; the figure is still drawn.
Exit status 1 when report.json cannot be read or is not a JSON object, or matplotlib is missing.
Run with /usr/bin/python3 (Debian's matplotlib).
"""
import argparse
import json
import os
import sys

PROG = "plot_compare.py"
PAPER_C = "#7f7f7f"      # the paper's figures
MODEL_C = "#ff7f0e"      # the C++ cycle model (the colour of mpc_csim in plot_report.py)
RTL_C = "#9467bd"        # the RTL (the colour of mpc_rtl in plot_report.py)
QUARTUS_C = "#2ca02c"
REQ_C, SOLVE_C, RESP_C = "#4e79a7", "#e15759", "#59a14f"


def warn(msg):
    print(f"{PROG}: warning: {msg}", file=sys.stderr)


def num(d, *path, what=None):
    """d[path[0]][path[1]]... as a float, or None with a warning naming the missing key."""
    cur = d
    for k in path:
        if not isinstance(cur, dict) or k not in cur:
            if what:
                warn(f"report.json has no {'.'.join(path)}: {what} left out")
            return None
        cur = cur[k]
    if isinstance(cur, bool) or not isinstance(cur, (int, float)):
        if what:
            warn(f"report.json {'.'.join(path)} is not a number: {what} left out")
        return None
    return float(cur)


def section(report, key):
    v = report.get(key)
    return v if isinstance(v, dict) else None


def note(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=9.5,
            color="0.35", wrap=True,
            bbox={"boxstyle": "round", "fc": "#f7f7f7", "ec": "0.75"})


def clock_hz(report):
    """The board clock: the paper's cycles over its time (both at 50 MHz), else the design's
    cycles over the solve time of "link"."""
    c, t = num(report, "paper", "cycles"), num(report, "paper", "time_ms")
    if c and t:
        return c / (t * 1e-3)
    c = num(report, "rtl", "cycles_per_solve")
    s = num(report, "link", "solve_us")
    if c and s:
        return c / (s * 1e-6)
    return None


def fmt_time(seconds):
    return f"{seconds * 1e3:.2f} ms" if seconds >= 1e-3 else f"{seconds * 1e6:.0f} us"


def panel_cycles(ax, report):
    paper = num(report, "paper", "cycles")
    if paper is None:
        paper = num(report, "rtl_benchmark", "paper_cycles")
        if paper is None:
            num(report, "paper", "cycles", what="the paper's cycles bar")
        else:
            warn("report.json has no paper.cycles: the paper's cycles are taken from "
                 "rtl_benchmark.paper_cycles")
    bars = []
    if paper is not None:
        bars.append(("paper PSO-v1\n(Table 3)", paper, PAPER_C))
    model = num(report, "rtl", "cycles_per_solve_model", what="the C++ cycle model bar")
    if model is not None:
        bars.append(("this design:\nC++ cycle model", model, MODEL_C))
    rtl = num(report, "rtl", "cycles_per_solve", what="the RTL bar")
    if rtl is not None:
        bars.append(("this design:\nRTL (Verilated)", rtl, RTL_C))
    ax.set_title("(a) clock cycles per solve", loc="left")
    if not bars:
        ax.set_axis_off()
        note(ax, "no cycle counts in report.json")
        return
    f = clock_hz(report)
    xs = range(len(bars))
    ax.bar(xs, [b[1] for b in bars], color=[b[2] for b in bars], width=0.62, zorder=3)
    for x, (_, v, _) in zip(xs, bars):
        label = f"{v:,.0f}" + (f"\n{fmt_time(v / f)}" if f else "")
        ax.text(x, v * 1.15, label, ha="center", va="bottom", fontsize=8.5)
    ax.set_xticks(list(xs), [b[0] for b in bars], fontsize=8.5)
    ax.set_yscale("log")
    top = max(b[1] for b in bars)
    ax.set_ylim(min(b[1] for b in bars) / 4, top * 12)
    ax.set_ylabel("cycles per solve (log)")
    ax.grid(True, axis="y", which="both", alpha=0.3, lw=0.6, zorder=0)
    bound = num(report, "rtl_benchmark", "bound_cycles")
    if bound is not None:
        ax.axhline(bound, color="k", ls=(0, (4, 2)), lw=0.9, zorder=4,
                   label=f"bound of the evaluator's schedule: {bound:,.0f}")
        ax.legend(loc="upper right", fontsize=8)
    if paper is not None and rtl is not None and rtl > 0:
        ia = 0
        ib = len(bars) - 1
        ax.annotate("", xy=(ib, rtl * 7), xytext=(ia + 0.32, paper),
                    arrowprops={"arrowstyle": "->", "lw": 1.1, "color": "k",
                                "connectionstyle": "arc3,rad=-0.25"})
        ax.text((ia + ib) / 2 + 0.25, (paper * rtl) ** 0.5 * 3,
                f"{paper / rtl:,.0f}x\nfewer cycles",
                ha="center", va="center", fontsize=10, fontweight="bold")
    if f:
        ax.text(0.01, 0.99, f"times at {f / 1e6:g} MHz", transform=ax.transAxes, ha="left",
                va="top", fontsize=7.5, color="0.3")


def link_rows(report):
    link = section(report, "link")
    if link is None:
        warn("report.json has no link section: the latency bars are left out")
        return [], None
    rates = link.get("rates")
    if not isinstance(rates, list) or not rates:
        rates = [link]
    rows = []
    period = num(link, "control_period_us")
    for r in rates:
        if not isinstance(r, dict):
            continue
        if period is None:
            period = num(r, "control_period_us")
        baud = num(r, "baud")
        req, solve = num(r, "frame_time_us"), num(r, "solve_us")
        resp = num(r, "response_frame_time_us")
        if None in (baud, req, solve, resp):
            warn("a link rate lacks baud / frame_time_us / solve_us / response_frame_time_us: "
                 "its bars are left out")
            continue
        char = num(r, "char_time_us")
        if char is None and num(r, "request_bytes"):
            char = req / num(r, "request_bytes")
        hdr = num(r, "bytes_during_solve")
        if hdr is None:
            hdr = num(r, "header_bytes")
        # The board sends the response header and STATUS while the solve runs: the rest of the
        # response starts when the solve ends or when they are out, whichever is later.
        overlap = min(solve, hdr * char) if char is not None and hdr is not None else 0.0
        rows.append({"label": f"{baud:,.0f} baud", "req": req, "solve": solve, "resp": resp,
                     "overlap": overlap, "meas": num(r, "loop_latency_us"), "baud": baud,
                     "bytes": num(r, "request_bytes")})
        lbytes = num(r, "request_bytes_with_tprev")
        if char is not None and lbytes is not None:
            rows.append({"label": f"{baud:,.0f} baud,\nlong request", "req": lbytes * char,
                         "solve": solve, "resp": resp, "overlap": overlap,
                         "meas": num(r, "loop_latency_us_max"), "baud": baud, "bytes": lbytes})
    if period is None:
        scs = (section(report, "scenarios") or {}).values()
        ts = [s.get("ts") for s in scs if isinstance(s, dict)]
        ts = [t for t in ts if isinstance(t, (int, float))]
        if ts:
            period = 1e6 * ts[0]
            warn("report.json link has no control_period_us: the period is the scenarios' ts")
        else:
            warn("no control period in report.json: the period line is left out")
    return rows, period


def draw_latency(ax, rows, paper_solve_us, period, unit, detail=False):
    """Horizontal bars, one row per (baud, request kind); unit 1e3 draws in ms, 1 in us."""
    labels = []
    y = 0
    for r in rows:
        s0 = r["req"]
        r0 = s0 + r["solve"] - r["overlap"]
        end = r0 + r["resp"]
        ax.barh(y, r["req"] / unit, height=0.62, color=REQ_C, zorder=3,
                label="request frame" if y == 0 else None)
        ax.barh(y, r["resp"] / unit, left=r0 / unit, height=0.62, color=RESP_C, zorder=3,
                label="response frame" if y == 0 else None)
        ax.barh(y + 0.21, r["solve"] / unit, left=s0 / unit, height=0.3, color=SOLVE_C, zorder=4,
                label="solve (RTL cycles at the board clock)" if y == 0 else None)
        meas = r["meas"]
        if meas is not None:
            ax.plot([meas / unit] * 2, [y - 0.4, y + 0.4], color="k", lw=1.4, zorder=5,
                    label="measured on the simulated pins" if y == 0 else None)
        shown = meas if meas is not None else end
        if detail or unit == 1.0:
            txt = f"{shown:,.0f} us"
        else:
            txt = f"{shown / 1e3:.2f} ms" + (f" = {100 * shown / period:.1f} % of the period"
                                             if period else "")
        ax.text(max(shown, end) / unit, y, "  " + txt, va="center", ha="left", fontsize=8, zorder=6)
        labels.append(r["label"])
        y += 1
    if paper_solve_us is not None:
        ax.barh(y, paper_solve_us / unit, height=0.62, color=PAPER_C, zorder=3,
                label="paper: solve alone (Table 3)")
        txt = f"{paper_solve_us / 1e3:.2f} ms"
        if period:
            txt += f" = {100 * paper_solve_us / period:.0f} % of the period"
        ax.text(paper_solve_us / unit, y, "  " + txt, va="center", ha="left", fontsize=8)
        labels.append("paper PSO-v1,\nsolve only")
        y += 1
    ax.set_yticks(range(len(labels)), labels, fontsize=8.5)
    ax.set_ylim(y - 0.5, -0.6)
    ax.grid(True, axis="x", alpha=0.3, lw=0.6, zorder=0)


def panel_latency(ax, axd, report):
    rows, period = link_rows(report)
    pt = num(report, "paper", "time_ms", what="the paper's solve-time bar")
    paper_us = pt * 1e3 if pt is not None else None
    ax.set_title("(b) loop latency within one control period", loc="left")
    axd.set_title("(b) the fastest rate in detail", loc="left")
    if not rows and paper_us is None:
        for a in (ax, axd):
            a.set_axis_off()
        note(ax, "no link figures in report.json")
        return
    draw_latency(ax, rows, paper_us, period, 1e3)
    ax.set_xlabel("time from the first request bit [ms]")
    if period:
        ax.axvline(period / 1e3, color="k", lw=1.2, ls=(0, (5, 2)), zorder=2)
        ax.text(period / 1e3, -0.55, f"control period {period / 1e3:g} ms ", ha="right",
                va="top", fontsize=8)
        ax.set_xlim(0, period / 1e3 * 1.05)
    fast = [r for r in rows if r["baud"] == max(x["baud"] for x in rows)] if rows else []
    if fast:
        draw_latency(axd, fast, None, period, 1.0, detail=True)
        hi = max(max(r["meas"] or 0, r["req"] + r["solve"] - r["overlap"] + r["resp"])
                 for r in fast)
        axd.set_xlim(0, hi * 1.3)
        r = fast[0]
        axd.set_xlabel("time from the first request bit [us]" +
                       (f"\nthe response's header and STATUS go out during the solve ({r['overlap']:.0f} of "
                        f"{r['solve']:.0f} us)" if r["overlap"] > 0 else ""))
    else:
        axd.set_axis_off()
    h, lab = ax.get_legend_handles_labels()
    if h:
        ax.legend(h, lab, loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=8, ncol=3,
                  frameon=False)


def panel_resources(axl, axm, report):
    syn = section(report, "synthesis")
    paper_luts = num(report, "paper", "luts", what="the paper's LUT bar")
    axl.set_title("(c) resources: logic", loc="left")
    axm.set_title("(c) resources: 18x18 multipliers", loc="left")
    bars_l, bars_m = [], []
    budget_l = budget_m = dev_l = dev_m = None
    if syn is None:
        warn("report.json has no synthesis section (no Yosys run): panel (c) shows a note")
    else:
        core = str(syn.get("core", "core"))
        v = num(syn, "lut6")
        if v is not None:
            bars_l.append((f"{core}\n(Yosys LUT6)", v, RTL_C))
        else:
            warn("synthesis.lut6 missing: its bar is left out")
        v = num(syn, "mul18")
        if v is not None:
            bars_m.append((f"{core}\n(Yosys, 18x18)", v, RTL_C))
        else:
            warn("synthesis.mul18 missing: its bar is left out")
        q = section(syn, "quartus")
        if q is not None:
            v = num(q, "aluts")
            if v is not None:
                bars_l.append(("board top\n(Quartus ALUTs)", v, QUARTUS_C))
            v = num(q, "dsp18")
            if v is not None:
                bars_m.append(("board top\n(Quartus DSP 18)", v, QUARTUS_C))
        budget_l = num(syn, "budget", "lut6", what="the LUT budget line")
        budget_m = num(syn, "budget", "mul18", what="the multiplier budget line")
        dev_l = num(syn, "device", "aluts")
        dev_m = num(syn, "device", "mul18")
    if paper_luts is not None:
        bars_l.append(("paper PSO-v1\n(Table 3 LUTs)", paper_luts, PAPER_C))
    for ax, bars, budget, dev, unit, devname in (
            (axl, bars_l, budget_l, dev_l, "LUTs", "ALUTs"),
            (axm, bars_m, budget_m, dev_m, "18x18 multipliers", "18x18")):
        xs = list(range(len(bars)))
        if bars:
            ax.bar(xs, [b[1] for b in bars], color=[b[2] for b in bars], width=0.6, zorder=3)
        peak = max([b[1] for b in bars] + [budget or 0, 1.0])
        # The device's capacity is drawn as a line when it is near the bars, else named in a corner.
        dev_line = dev is not None and dev <= 1.6 * peak
        ymax = max(peak, dev if dev_line else 0) * 1.25
        if bars:
            for x, (_, v, _) in zip(xs, bars):
                txt = f"{v:,.0f}" if v == int(v) else f"{v:,.1f}"
                inside = v > 0.15 * ymax
                ax.text(x, v, txt, ha="center", va="top" if inside else "bottom", fontsize=8.5,
                        color="white" if inside else "k", fontweight="bold" if inside else None,
                        zorder=5)
            ax.set_xticks(xs, [b[0] for b in bars], fontsize=8)
        else:
            ax.set_xticks([])
            ax.set_yticks([])
        ax.set_xlim(-0.7, max(len(bars), 1) - 0.3)
        ax.set_ylabel(unit)
        ax.grid(True, axis="y", alpha=0.3, lw=0.6, zorder=0)
        dev_sec = section(syn, "device") if syn else None
        name = str(dev_sec.get("device", "device")) if dev_sec else "device"
        if budget is not None:
            ax.axhline(budget, color="#c0392b", lw=1.2, ls=(0, (5, 2)), zorder=4,
                       label=f"budget of the core: {budget:,.0f}")
        if dev_line:
            ax.axhline(dev, color="0.25", lw=1.0, ls=":", zorder=4,
                       label=f"whole {name}: {dev:,.0f} {devname}")
        if budget is not None or dev_line:
            ax.legend(loc="upper left", bbox_to_anchor=(0.0, 0.93), fontsize=8)
        if dev is not None and not dev_line:
            ax.annotate(f"{name}: {dev:,.0f} {devname}", xy=(1.0, 1.0), xycoords="axes fraction",
                        xytext=(-3, -3), textcoords="offset points", ha="right", va="top",
                        fontsize=7.5, color="0.3")
        ax.set_ylim(0, ymax)
    if syn is None:
        note(axm, "not synthesised\nin this run")
        if not bars_l:
            note(axl, "not synthesised in this run")
        else:
            axl.text(0.5, 0.6, "not synthesised in this run", transform=axl.transAxes,
                     ha="center", fontsize=9, color="0.35")
    elif isinstance(syn.get("quartus"), dict):
        fmax = num(syn["quartus"], "fmax_mhz")
        if fmax is not None:
            axl.text(0.02, 0.97, f"Quartus fmax {fmax:.1f} MHz", transform=axl.transAxes,
                     fontsize=8, color=QUARTUS_C, va="top")


def plot_compare(plt, report, path, dpi):
    fig = plt.figure(figsize=(15, 9.2), layout="constrained")
    outer = fig.add_gridspec(2, 1, height_ratios=[1.0, 1.0])
    top = outer[0].subgridspec(1, 3, width_ratios=[1.25, 1.0, 0.75])
    bot = outer[1].subgridspec(1, 2, width_ratios=[2.1, 1.0])
    ax_a = fig.add_subplot(top[0])
    ax_cl = fig.add_subplot(top[1])
    ax_cm = fig.add_subplot(top[2])
    ax_b = fig.add_subplot(bot[0])
    ax_bd = fig.add_subplot(bot[1])
    panel_cycles(ax_a, report)
    panel_resources(ax_cl, ax_cm, report)
    panel_latency(ax_b, ax_bd, report)
    fig.suptitle("This design against the FPGA controller of Zhao et al. (IET CTA 2015), "
                 "Section 5.4 and Table 3", fontsize=12)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def hierarchy(blocks):
    """Rows in depth-first order from the top (parent null), siblings in their order in the list,
    with their depth. Rows whose parent is not in the list follow at depth 0."""
    names = [b["block"] for b in blocks]
    kids = {}

    def parent(b):
        p = b.get("parent")
        return p if isinstance(p, str) else None
    for b in blocks:
        kids.setdefault(parent(b), []).append(b)
    out, seen = [], set()

    def walk(b, d):
        if b["block"] in seen:
            return
        seen.add(b["block"])
        out.append((b, d))
        for c in kids.get(b["block"], []):
            walk(c, d + 1)
    for b in blocks:
        if parent(b) is None or parent(b) not in names:
            walk(b, 0)
    for b in blocks:  # rows caught in a cycle of parents
        walk(b, 0)
    return out


def plot_blocks(plt, report, path, dpi):
    syn = section(report, "synthesis")
    if syn is None:
        warn("report.json has no synthesis section: synthesis_blocks.png is not drawn")
        return False
    blocks = syn.get("blocks")
    if not isinstance(blocks, list) or not blocks:
        warn("report.json synthesis.blocks missing or empty: synthesis_blocks.png is not drawn")
        return False
    good = [b for b in blocks if isinstance(b, dict) and isinstance(b.get("block"), str)]
    if len(good) != len(blocks):
        warn("synthesis.blocks has rows without a block name: they are left out")
    rows = hierarchy(good)
    core = syn.get("core")
    labels = []
    for b, d in rows:
        n = b.get("instances", 1)
        mult = f" \u00d7{n:g}" if isinstance(n, (int, float)) and n > 1 else ""
        labels.append("  " * d + ("└ " if d else "") + b["block"] + mult)
    n = len(rows)
    fig, axs = plt.subplots(1, 3, figsize=(14, 1.2 + 0.3 * n), sharey=True, layout="constrained",
                            gridspec_kw={"width_ratios": [1.3, 1.0, 0.8]})
    budget = section(syn, "budget") or {}
    shades = ["#3b2a6b", "#6a51a3", "#9e9ac8", "#cbc9e2", "#dadaeb"]
    for ax, key, unit in zip(axs, ("lut6", "ff", "mul18"), ("six-input LUTs", "flip-flops",
                                                             "18x18 multipliers")):
        vals = []
        for b, _ in rows:
            v = b.get(key, 0)
            ok = isinstance(v, (int, float)) and not isinstance(v, bool)
            vals.append(float(v) if ok else 0.0)
        cols = [RTL_C if b["block"] == core else shades[min(d, len(shades) - 1)] for b, d in rows]
        ax.barh(range(n), vals, color=cols, height=0.7, zorder=3)
        hi = max(vals + [1.0])
        for y, v in enumerate(vals):
            ax.text(v + hi * 0.01, y, f"{v:,.0f}" if v == int(v) else f"{v:,.1f}", va="center",
                    fontsize=7.5)
        lim = hi
        b = budget.get(key)
        if isinstance(b, (int, float)):
            ax.axvline(b, color="#c0392b", lw=1.1, ls=(0, (5, 2)), zorder=4,
                       label=f"budget of the core: {b:,.0f}")
            ax.legend(loc="lower right", fontsize=8)
            lim = max(lim, b)
        ax.set_xlim(0, lim * 1.18)
        ax.set_xlabel(unit + " (the block and all below it)")
        ax.set_title(key, loc="left")
        ax.grid(True, axis="x", alpha=0.3, lw=0.6, zorder=0)
    # Left-aligned names so that the indentation shows the hierarchy (monospace: 0.6 em each).
    fs = 8
    axs[0].set_yticks(range(n), labels, fontsize=fs, family="monospace", ha="left")
    axs[0].tick_params(axis="y", pad=max(len(t) for t in labels) * 0.6 * fs + 6)
    axs[0].set_ylim(n - 0.5, -0.6)
    for tl, (b, _) in zip(axs[0].get_yticklabels(), rows):
        if b["block"] == core:
            tl.set_fontweight("bold")
            tl.set_color(RTL_C)
    tool = syn.get("tool", "synthesis")
    fig.suptitle(f"Resources per block of {syn.get('top', rows[0][0]['block'])} ({tool}); "
                 f"the allocator core {core} highlighted", fontsize=11)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return True


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="PATH",
                    help="report directory (tva_report --out) or the report.json in it; "
                         "the PNGs are written beside report.json")
    ap.add_argument("--dpi", type=int, default=130, help="resolution of the PNGs (default 130)")
    args = ap.parse_args(argv)
    if args.dpi < 20 or args.dpi > 1200:
        ap.error("--dpi must be between 20 and 1200")
    rj = args.report if args.report.endswith(".json") else os.path.join(args.report, "report.json")
    outdir = os.path.dirname(os.path.abspath(rj))
    try:
        with open(rj) as f:
            report = json.load(f)
    except OSError as e:
        print(f"{PROG}: cannot read {rj}: {e.strerror}", file=sys.stderr)
        return 1
    except json.JSONDecodeError as e:
        print(f"{PROG}: {rj} is not valid JSON: {e}", file=sys.stderr)
        return 1
    if not isinstance(report, dict):
        print(f"{PROG}: {rj}: the top level is not a JSON object", file=sys.stderr)
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"{PROG}: matplotlib not found; run with /usr/bin/python3", file=sys.stderr)
        return 1
    plt.rcParams.update({"font.size": 9.5, "axes.titlesize": 10, "axes.labelsize": 9.5,
                         "legend.fontsize": 8.5})
    p = os.path.join(outdir, "compare_paper.png")
    plot_compare(plt, report, p, args.dpi)
    print(p)
    p = os.path.join(outdir, "synthesis_blocks.png")
    if plot_blocks(plt, report, p, args.dpi):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
