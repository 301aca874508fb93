#!/usr/bin/env python3
"""Adds the synthesis table and the comparison with the paper to a report directory.

report.json gains
  "synthesis": {"tool", "top", "core", "lut6", "ff", "mul18", "bram_bits", "logic_depth"
                (the allocator core's figures), "budget", "device", "blocks": [...],
                optional "quartus": {...}}        (from scripts/synth/yosys_synth.py)
  "paper":     {"cycles": 344741, "time_ms": 6.894820, "luts": 62939, "slack_ns": 0.61}
and report.md the sections "Synthesis (Yosys)" and "Against the paper (Table 3)". The paper's
figures, the device and the budget come from build/rtl/generated/tva_target.json (generated from
hls/alloc/target.hpp); the cycles from report.json "rtl" (counted on the RTL) and the C++ cycle
model; the link figures from report.json "link".

Usage: merge_synth.py --report DIR --target FILE [--synth FILE] [--quartus FILE]
Without --synth (no Yosys run) the comparison is written without the resource rows.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "campaign"))
from report_sections import Report  # noqa: E402
from tva_campaign import result_wall_s  # noqa: E402

MARK_SYN = "## Synthesis (Yosys)"
MARK_PAPER = "## Against the paper (Table 3)"


def load(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise ValueError(f"{what} {path}: {e}") from None


def load_table(path, what):
    """A synthesis table: yosys_synth.py's JSON, or a result file of the campaign runner
    ({"id", "params", "result"}; its wall time, if any, from timing/<id>.json beside runs/)."""
    d = load(path, what)
    if isinstance(d, dict) and "result" in d and "params" in d:
        table = dict(d["result"])
        wall = result_wall_s(path)
        if wall is not None:
            table["wall_s"] = wall
        return table
    return d


def core_row(syn):
    return next((b for b in syn.get("blocks", []) if b["block"] == syn.get("core")), None)


def fmt_int(x):
    return f"{int(round(x)):,}"


def fmt_mul(x):
    return f"{x:g}"


def synthesis_section(syn, target):
    core = next((b for b in syn["blocks"] if b["block"] == syn["core"]), None)
    took = f", {syn['wall_s']:.0f} s" if syn.get("wall_s") is not None else ""
    rows = [f"{syn['tool']} on `{syn['top']}`{took}. Each block's figures "
            "include the blocks below it and all its instances. lut6: ALUT cells (each at most one "
            "six-input LUT; adder bits included); mul18: Stratix III 18x18 multipliers (an 18x18 "
            "product 1; a wider one, Yosys's 27x27 cell, 4: Stratix III's 36x36 mode; 9x9 0.5); memory bits: width x depth of the inferred memories; logic depth: "
            "logic levels (a LUT, an entry into a carry chain, a DSP one level each) of the longest "
            "path inside the block; shared units (used inside several blocks) are listed after "
            "the tree, counted over all their instances.", "",
            "| block | instances | LUT6 | FF | mul18 | memory bits | logic depth |",
            "|---|---:|---:|---:|---:|---:|---:|"]
    depth_of = {}
    for b in syn["blocks"]:
        d = 0 if b["parent"] is None else depth_of.get(b["parent"], 0) + 1
        depth_of[b["block"]] = d
        name = "&nbsp;&nbsp;" * d + f"`{b['block']}`"
        if b.get("used_in"):
            name = f"`{b['block']}` (shared: in {', '.join(b['used_in'])})"
        rows.append(f"| {name} | {b['instances']} | {fmt_int(b['lut6'])} | {fmt_int(b['ff'])} | "
                    f"{fmt_mul(b['mul18'])} | {fmt_int(b['bram_bits'])} | {b['logic_depth']} |")
    if core:
        bl, bm = target["budget_lut6"], target["budget_mul18"]
        ok_l = "within" if core["lut6"] <= bl else "OVER"
        ok_m = "within" if core["mul18"] <= bm else "OVER"
        if "logic_depth_flat" in syn:
            rows += ["", f"Register to register across the whole board (flattened netlist): "
                     f"{syn['logic_depth_flat']} logic levels."]
        rows += ["", f"Allocator core `{syn['core']}` against the budget: {fmt_int(core['lut6'])} "
                 f"LUT6 of {fmt_int(bl)} ({ok_l}, {100.0 * core['lut6'] / bl:.0f} %), "
                 f"{fmt_mul(core['mul18'])} mul18 of {bm} ({ok_m}, {100.0 * core['mul18'] / bm:.0f} %).",
                 f"Against the {target['device']} ({fmt_int(target['device_aluts'])} ALUTs, "
                 f"{fmt_int(target['device_registers'])} registers, "
                 f"{fmt_int(target['device_block_ram_bits'])} block-RAM bits, "
                 f"{target['device_mul18']} 18x18 multipliers), the board top uses "
                 f"{100.0 * syn['blocks'][0]['lut6'] / target['device_aluts']:.0f} % of the ALUTs, "
                 f"{100.0 * syn['blocks'][0]['ff'] / target['device_registers']:.0f} % of the registers, "
                 f"{100.0 * syn['blocks'][0]['mul18'] / target['device_mul18']:.0f} % of the multipliers."]
    q = syn.get("quartus")
    if q:
        rows += ["", f"Quartus ({q.get('tool')}, {q.get('device')}): {q.get('aluts')} ALUTs, "
                 f"{q.get('registers')} registers, {q.get('memory_bits')} memory bits, "
                 f"{q.get('dsp18')} DSP 18-bit elements, Fmax {q.get('fmax_mhz')} MHz, "
                 f"worst setup slack {q.get('slack_ns')} ns."]
    else:
        rows += ["", "Quartus figures: none in this run (compile the project of scripts/quartus/ "
                 "with Quartus II 13.1 and run scripts/run.sh with TVA_QUARTUS_PROJECT=<dir>)."]
    rows += ["", "![resources per block](synthesis_blocks.png)"]
    return rows


def paper_section(rep, target, syn):
    rtl = rep.json.get("rtl", {})
    link = rep.json.get("link", {})
    clock_mhz = target["clock_hz"] / 1e6
    cyc_model = target["solve_cycles"]
    cyc_rtl = rtl.get("cycles_per_solve")
    rows = ["The paper's Table 3 (PSO-v1 on the EP3SL150 at 50 MHz) next to this design on the same "
            "device and clock.", "",
            "| figure | paper | this design | ratio |", "|---|---:|---:|---:|"]
    rows.append(f"| cycles per solve (C++ cycle model) | {fmt_int(target['paper_cycles'])} | "
                f"{fmt_int(cyc_model)} | {target['paper_cycles'] / cyc_model:.0f}x fewer |")
    if cyc_rtl is not None:
        rows.append(f"| cycles per solve (counted on the RTL) | {fmt_int(target['paper_cycles'])} | "
                    f"{fmt_int(cyc_rtl)} | {target['paper_cycles'] / cyc_rtl:.0f}x fewer |")
    t_ms = cyc_model / (clock_mhz * 1e3)
    rows.append(f"| solve time at {clock_mhz:g} MHz [ms] | {target['paper_time_ms']:.6f} | "
                f"{t_ms:.6f} | {target['paper_time_ms'] / t_ms:.0f}x shorter |")
    if syn:
        core = next((b for b in syn["blocks"] if b["block"] == syn["core"]), None)
        if core:
            rows.append(f"| area [LUTs] (this design: Yosys LUT6 of the core) | "
                        f"{fmt_int(target['paper_luts'])} | {fmt_int(core['lut6'])} | "
                        f"{core['lut6'] / target['paper_luts']:.2f}x the paper's |")
            rows.append(f"| 18x18 multipliers (core) | not given | {fmt_mul(core['mul18'])} | |")
    q = (syn or {}).get("quartus") or {}
    rows.append(f"| slack at {clock_mhz:g} MHz [ns] | {target['paper_slack_ns']} | "
                + (f"{q['slack_ns']} (Quartus)" if q.get("slack_ns") is not None
                   else "not measured (no Quartus here)") + " | |")
    period_us = link.get("control_period_us")
    # One row per baud: the closed-loop run's own figures (link), then the other rates measured.
    runs = ([link] if "baud" in link else []) + [r for r in (link.get("rates") or [])
                                                 if r.get("baud") != link.get("baud")]
    runs.sort(key=lambda r: r["baud"])
    if runs:
        rows += ["", "Serial link (simulated pins, report section \"Board over the serial link\"): "
                 "the whole loop from the first request bit to the last response bit.", "",
                 "| baud | request frame [us] | response frame [us] | character-time limit [us] | "
                 "loop latency [us] | with t_prev [us] | share of the control period |",
                 "|---:|---:|---:|---:|---:|---:|---:|"]
        for r in runs:
            limit = r.get("frames_time_us")
            rows.append(f"| {fmt_int(r['baud'])} | {r['frame_time_us']:.1f} | "
                        f"{r['response_frame_time_us']:.1f} | "
                        + (f"{limit:.1f}" if limit is not None else "n/a") + f" | {r['loop_latency_us']:.1f} | "
                        f"{r.get('loop_latency_us_max', float('nan')):.1f} | "
                        f"{r['share_of_control_period_pct']:.1f} % |")
        if period_us:
            rows.append("")
            rows.append(f"Control period {period_us / 1000:g} ms. The paper's solve alone took "
                        f"{target['paper_time_ms']:.2f} ms of it "
                        f"({100.0 * target['paper_time_ms'] * 1000 / period_us:.0f} %).")
    rows += ["", "![cycles, latency and resources against the paper](compare_paper.png)"]
    figs = [name for name in sorted(rep.json.get("scenarios", {}))
            if os.path.exists(os.path.join(os.path.dirname(rep.json_path),
                                           f"trace_{name}_mpc_rtl.csv"))]
    if figs:
        rows += ["", "The board's RTL in the closed loop over the serial link, in the manner of the "
                 "paper's Fig. 7 (its FPGA experiment on mu = 0.3):", ""]
        rows += [f"![{name}: RTL in the loop]({name}_fig7_rtl.png)" for name in figs]
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="report directory")
    ap.add_argument("--target", required=True, metavar="FILE",
                    help="tva_target.json (build/rtl/generated)")
    ap.add_argument("--synth", metavar="FILE",
                    help="synthesis table of yosys_synth.py (its JSON, or the campaign runner's "
                         "result file of the run)")
    ap.add_argument("--quartus", metavar="FILE", help="JSON of scripts/quartus/quartus_report.py")
    args = ap.parse_args(argv)
    try:
        target = load(args.target, "target")
        rep = Report(args.report)
        syn = load_table(args.synth, "synthesis table") if args.synth else None
        if syn and args.quartus:
            syn["quartus"] = load(args.quartus, "Quartus figures")
    except (OSError, ValueError) as e:
        print(f"merge_synth.py: {e}", file=sys.stderr)
        return 1
    rep.json["paper"] = {"cycles": target["paper_cycles"], "time_ms": target["paper_time_ms"],
                         "luts": target["paper_luts"], "slack_ns": target["paper_slack_ns"]}
    if syn:
        core = core_row(syn)
        if core is None:
            print(f"merge_synth.py: {args.synth}: no row for the core {syn.get('core')}",
                  file=sys.stderr)
            return 1
        # report.json "synthesis": the core's figures at the top, the table below.
        for k in ("lut6", "ff", "mul18", "bram_bits", "logic_depth"):
            syn[k] = core[k]
        rep.json["synthesis"] = syn
        rep.set_section(MARK_SYN, synthesis_section(syn, target))
    rep.set_section(MARK_PAPER, paper_section(rep, target, syn))
    rep.save()
    print(f"merge_synth.py: synthesis and paper comparison into {rep.json_path} and {rep.md_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
