#!/usr/bin/env python3
"""README.md's generated blocks, from a report (report.json of scripts/run.sh).

Each block lies between the lines `<!-- NAME:begin ... -->` and `<!-- NAME:end -->` of
README.md:
  results       the headline figures (cycles, resources, loop latency, the PSO's and the fixed
                point's gaps, solve times, the link fault campaign) and the closed-loop tables of
                every scenario;
  paper         the paper's Table 3 beside this design;
  design_space  the swarm sizes synthesised and measured (report.json design_space);
  link          the loop latency over the serial link at each baud rate (report.json link.rates).
They are written by `scripts/run.sh` (`--write`) and nothing else; the prose points to them.

`--check` compares the committed block with the block a fresh report gives, row by row, on
every row the fresh report can fill: a partial report (the suite's entry `readme_results` runs
the closed loops without the exact optimum, the RTL and the link, and the Yosys synthesis)
checks the deterministic figures it has (cycles, resources, the closed-loop indices and
states); rows it cannot fill are left alone. Exit status 1 lists every differing row.

Usage:
  readme_results.py --report DIR [--target tva_target.json] [--readme README.md] --write
  readme_results.py --report DIR [--target tva_target.json] [--readme README.md] --check
  readme_results.py --report DIR [--target ...] --print
"""
import argparse
import json
import math
import os
import re
import sys

BLOCKS = ("results", "paper", "design_space", "link")


def begin(name):
    return f"<!-- {name}:begin (scripts/readme_results.py writes this block from build/report/report.json) -->"


def end(name):
    return f"<!-- {name}:end -->"
PAPER_SCENARIOS = ("dlc_mu0.3_60kmh", "dlc_mu0.8_80kmh")
ALLOCATORS = ("none", "sca", "mpc_golden", "mpc_exact", "mpc_csim")
TWINS = ("mpc_rtl_core", "mpc_rtl")  # shown on mpc_csim's row when every figure is equal


def sig(x, n):
    """n significant digits, exponent written as e5 / e-3."""
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2), f"{x:.{n}g}")


def n0(x):
    return f"{int(round(x)):,}"


def pct(x):
    """Two significant digits in fixed notation: 0.022 %, 0.000043 %."""
    if x == 0:
        return "0 %"
    return f"{x:.{max(0, 1 - math.floor(math.log10(abs(x))))}f} %"


def gaps(median, p99, worst):
    return f"median {pct(median)}, p99 {pct(p99)}, max {pct(worst)}"


def completed(a):
    if a.get("completed"):
        return "yes"
    m = re.search(r"lane of section (\d+)", a.get("verdict", ""))
    return f"no (lane {m.group(1)})" if m else f"no ({a.get('verdict', 'not completed')})"


def scenario_row_cells(a, critical):
    cells = [completed(a), "yes" if a.get("yaw_stable") else "no",
             sig(a["J1e"], 4), sig(a["J2e"], 4), sig(a["J3e"], 4),
             f"{a['max_abs_beta_deg']:.2f} deg", sig(a["max_abs_kappa"], 3)]
    if critical:
        cells += [f"{a['spin_time_max_s']:.2f}", str(a["slip_penalty_active_steps"]),
                  str(a["demand_beyond_road_steps"])]
    return cells


def scenario_label(name, s):
    return f"`{name}` (mu {s['mu']:g}, {s['speed_kmh']:g} km/h, {s['grade'] * 100:g} %" + \
        (f", pedal {s['pedal_torque_nm']:,.0f} Nm)" if s.get("pedal_torque_nm") else ")")


def scenario_table(rep, names, critical):
    """[(key, markdown row)]: the header, then a row per scenario and allocator."""
    head = ["scenario", "allocator", "completed", "yaw stable", "J1e", "J2e", "J3e",
            "max abs beta", "max abs kappa"]
    if critical:
        head += ["wheel spin [s]", "slip penalty steps", "demand beyond the road [steps]"]
    rows = [(None, "| " + " | ".join(head) + " |"), (None, "|" + "---|" * len(head))]
    for name in names:
        s = rep["scenarios"][name]
        al = s["allocators"]
        first = True
        for k in ALLOCATORS:
            if k not in al:
                continue
            cells = scenario_row_cells(al[k], critical)
            label = k
            if k == "mpc_csim":
                twins = [t for t in TWINS if t in al and scenario_row_cells(al[t], critical) == cells]
                label = " = ".join([k] + twins)
            rows.append(((name, k), "| " + " | ".join([scenario_label(name, s) if first else "", label] + cells) + " |"))
            first = False
    return rows


def figures(rep, target):
    """[(key, markdown row)] of the headline figures the report (and target) hold."""
    rows = [(None, "| figure | value |"), (None, "|---|---|")]
    clock_mhz = target.get("clock_hz", 50e6) / 1e6 if target else 50.0
    model = (target or {}).get("solve_cycles") or rep.get("rtl", {}).get("cycles_per_solve_model")
    if model:
        paper = ""
        if target and target.get("paper_cycles"):
            paper = f" (the paper: {n0(target['paper_cycles'])} cycles, {target['paper_time_ms']:.2f} ms)"
        rows.append(("cycles per solve (cycle model)",
                     f"| cycles per solve (cycle model) | {n0(model)}: {model / clock_mhz:.2f} us at "
                     f"{clock_mhz:g} MHz{paper} |"))
    rtl = rep.get("rtl")
    if rtl:
        lo, hi = rtl["cycles_per_solve_min"], rtl["cycles_per_solve"]
        cyc = n0(hi) if lo == hi else f"{n0(lo)} to {n0(hi)}"
        rows.append(("RTL in the loop",
                     f"| RTL in the loop (mpc_rtl_core) | {cyc} cycles per solve; {rtl['steps_mismatched']} of "
                     f"{n0(rtl['steps_compared'])} steps differ from mpc_csim |"))
    syn = rep.get("synthesis")
    if syn:
        b = syn.get("budget", {})
        rows.append(("core", f"| core `{syn['core']}` (Yosys, Cyclone V ALMs) | {n0(syn['lut6'])} LUT6, "
                     f"{n0(syn['ff'])} FF, {syn['mul18']:g} mul18, {n0(syn['bram_bits'])} memory bits "
                     f"(budget {n0(b.get('lut6', 0))} LUT6, {b.get('mul18', 0):g} mul18) |"))
        top = next((x for x in syn.get("blocks", []) if x.get("block") == syn.get("top")), None)
        if top:
            rows.append(("board", f"| board `{top['block']}` | {n0(top['lut6'])} LUT6, {n0(top['ff'])} FF; "
                         f"logic depth {top.get('logic_depth_flat', top.get('logic_depth'))} levels, flattened |"))
    link = rep.get("link")
    if link and "loop_latency_us" in link:
        rows.append(("loop latency", f"| loop latency over the serial link at {n0(link['baud'])} baud | "
                     f"{link['loop_latency_us']:.1f} us (with t_prev {link['loop_latency_us_max']:.1f} us; "
                     f"the frames alone {link['frames_time_us']:.0f} us) |"))
    q = rep.get("allocator_quality")
    if q:
        rows.append(("PSO gap", f"| PSO against the exact optimum ({n0(q['instances'])} closed-loop requests) | "
                     f"{gaps(q['pso_gap_median_pct'], q['pso_gap_p99_pct'], q['pso_gap_max_pct'])} |"))
    st = rep.get("solve_time_us")
    if st:
        us = lambda x: f"{x:,.0f} us" if x >= 100 else f"{x:.3g} us"
        parts = [f"{k} {us(st['solve.' + k])}" for k in ("none", "sca", "mpc_golden", "mpc_exact", "mpc_csim")
                 if "solve." + k in st]
        rows.append(("solve time", f"| CPU time per solve on this machine ({st.get('machine', '')}; "
                     f"`tva_bench_alloc`, varies with the load) | {', '.join(parts)} |"))
    lf = rep.get("link_faults")
    if lf:
        rows.append(("link faults", f"| link fault campaign ({n0(lf['random_bytes'])} random bytes, "
                     f"{n0(lf['corrupted_frames'])} corrupted frames among {n0(lf['good_requests'])} good "
                     f"requests) | {n0(lf['solved'])} solved, {n0(lf['refused'])} refused, "
                     f"{lf['unanswered']} unanswered, {lf['torque_mismatches']} torque mismatches |"))
    fx = rep.get("fixed_point")
    if fx:
        rows.append(("fixed-point gap", f"| fixed point against the golden PSO ({n0(fx['instances'])} requests) | "
                     f"{gaps(fx['cost_gap_vs_golden_median_pct'], fx['cost_gap_vs_golden_p99_pct'], fx['cost_gap_vs_golden_max_pct'])} |"))
    return rows


def paper_table(rep, target):
    """[(key, row)]: the paper's Table 3 beside this design (needs the target and the synthesis)."""
    syn = rep.get("synthesis")
    if not target or not syn:
        return []
    mhz = target["clock_hz"] / 1e6
    cyc = target["solve_cycles"]
    rows = [(None, "| | paper (Table 3) | this design | budget (`hls/alloc/target.hpp`) |"),
            (None, "|---|---:|---:|---:|"),
            ("cycles per solve", f"| cycles per solve (C++ cycle model = RTL) | {n0(target['paper_cycles'])} | "
             f"{n0(cyc)} ({target['paper_cycles'] / cyc:.1f}x fewer) | |"),
            ("solve time", f"| solve time at {mhz:g} MHz | {target['paper_time_ms']:.3f} ms | "
             f"{cyc / mhz / 1000:.3f} ms | |"),
            ("LUTs", f"| LUTs of the allocator core `{syn['core']}` | {n0(target['paper_luts'])} | {n0(syn['lut6'])} LUT6 "
             f"({syn['lut6'] / target['budget_lut6'] * 100:.0f} % of the budget) | {n0(target['budget_lut6'])} |"),
            ("multipliers", f"| 18x18 multipliers of the core (Stratix III) | not given | {syn['mul18']:g} (of the "
             f"device's {target['device_mul18']}) | {target['budget_mul18']} |"),
            ("FF", f"| flip-flops / memory bits of the core | | {n0(syn['ff'])} / {n0(syn['bram_bits'])} | |"),
            ("depth", f"| logic levels, register to register (board, flattened) | slack {target['paper_slack_ns']:g} ns | "
             f"{syn.get('logic_depth_flat', '')} | |")]
    return rows


def design_space_table(rep):
    ds = rep.get("design_space")
    if not ds:
        return []
    rows = [(None, "| swarm: particles x (1 + moves + pattern) | evaluations | cycles per solve | core LUT6 | mul18 | "
                   "PSO gap p99, closed loop / critical |"),
            (None, "|---|---:|---:|---:|---:|---|")]
    for d in ds:
        name = f"{d['particles']} x (1 + {d['iterations']} + {d['pattern_iterations']})"
        gap = f"{pct(d['pso_gap_p99_pct'])} / {pct(d['pso_gap_p99_pct_critical'])}"
        if d.get("pso_gap_p99_pct_sync") is not None:
            gap += (f" (synchronous global best: {pct(d['pso_gap_p99_pct_sync'])} / "
                    f"{pct(d['pso_gap_p99_pct_critical_sync'])})")
        rows.append((name, f"| {name}{' (chosen)' if d.get('chosen') else ''} | {n0(d['evaluations'])} | "
                     f"{n0(d['cycles_per_solve'])} | {n0(d['lut6'])} | {d['mul18']:g} | {gap} |"))
    return rows


def link_table(rep):
    rates = rep.get("link", {}).get("rates")
    if not rates:
        return []
    rows = [(None, "| baud (clocks per bit) | frames alone | loop latency | with t_prev (the long request) | "
                   "share of the period |"),
            (None, "|---|---:|---:|---:|---:|")]
    for x in rates:
        real = "" if abs(x["baud_actual"] / x["baud"] - 1) < 0.01 else f": {x['baud_actual'] / 1e6:.2f} Mbaud"
        key = f"{n0(x['baud'])} ({x['clocks_per_bit']}{real})"
        rows.append((key, f"| {key} | {x['frames_time_us']:,.0f} us | {x['loop_latency_us']:,.1f} us | "
                     f"{x['loop_latency_us_max']:,.1f} us | {x['share_of_control_period_pct']:.2g} % |"))
    return rows


def block(name, rep, target):
    """[(key, line)]: the whole block; key None for lines that are not compared."""
    out = [(None, begin(name)), (None, "")]
    if name == "results":
        names = list(rep["scenarios"].keys())
        paper = [n for n in PAPER_SCENARIOS if n in names]
        critical = [n for n in names if n not in paper]
        out += [(("figure", k) if k else None, line) for k, line in figures(rep, target)]
        out += [(None, ""), (None, "The paper's two runs:"), (None, "")]
        out += [(("paper",) + k if k else None, line) for k, line in scenario_table(rep, paper, False)]
        if critical:
            out += [(None, ""), (None, "The critical driving condition:"), (None, "")]
            out += [(("critical",) + k if k else None, line) for k, line in scenario_table(rep, critical, True)]
    elif name == "paper":
        out += [(("row", k) if k else None, line) for k, line in paper_table(rep, target)]
    elif name == "design_space":
        out += [(("row", k) if k else None, line) for k, line in design_space_table(rep)]
    else:
        out += [(("row", k) if k else None, line) for k, line in link_table(rep)]
    out += [(None, ""), (None, end(name))]
    return out


def parse_committed(name, lines):
    """{key: row} from the README's block, keyed as check() keys the fresh rows."""
    rows = {}
    if name != "results":
        table = [line for line in lines if line.startswith("| ")]
        for line in table[1:]:  # the first is the header
            rows[("row", row_key(line))] = line
        return rows
    section = None
    scenario = None
    for line in lines:
        if line.startswith("The paper's two runs"):
            section = "paper"
        elif line.startswith("The critical driving condition"):
            section = "critical"
        if not line.startswith("| ") or line.startswith("| figure") or line.startswith("| scenario"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if section is None:
            rows[("figure", cells[0])] = line
            continue
        m = re.match(r"`([^`]+)`", cells[0])
        if m:
            scenario = m.group(1)
        rows[(section, scenario, cells[1].split(" = ")[0])] = line
    return rows


def figure_key(line):
    return line.strip().strip("|").split("|")[0].strip()


def row_key(line):
    return figure_key(line).replace(" (chosen)", "")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR", help="the report directory (report.json)")
    ap.add_argument("--target", metavar="JSON", help="build/rtl/generated/tva_target.json (cycle model, paper figures)")
    ap.add_argument("--readme", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "README.md"))
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="write the block into the README")
    mode.add_argument("--check", action="store_true", help="compare the README's block with the report's rows")
    mode.add_argument("--print", action="store_true", help="print the block")
    a = ap.parse_args(argv)
    try:
        with open(os.path.join(a.report, "report.json")) as f:
            rep = json.load(f)
        target = None
        if a.target:
            with open(a.target) as f:
                target = json.load(f)
        if "scenarios" not in rep or not rep["scenarios"]:
            raise ValueError(f"{a.report}/report.json has no scenarios")
        with open(a.readme) as f:
            text = f.read().split("\n")
    except (OSError, ValueError, KeyError) as e:
        print(f"readme_results.py: {e}", file=sys.stderr)
        return 2
    bad, n_fresh, n_left = [], 0, 0
    printed = []
    for name in BLOCKS:
        try:
            i, j = text.index(begin(name)), text.index(end(name))
        except ValueError:
            print(f"readme_results.py: {a.readme} has no {name} block (the lines {begin(name)!r} and "
                  f"{end(name)!r})", file=sys.stderr)
            return 2
        new = block(name, rep, target)
        if a.print:
            printed += [line for _, line in new]
            continue
        if a.write:
            text[i:j + 1] = [line for _, line in new]
            continue
        committed = parse_committed(name, text[i + 1:j])
        fresh = {}
        for k, line in new:
            if k is None:
                continue
            if k[0] == "figure":
                key = ("figure", figure_key(line))
            elif k[0] == "row":
                key = ("row", row_key(line))
            else:
                key = k
            fresh[key] = line
        n_fresh += len(fresh)
        n_left += len(committed) - len(fresh)
        for key, line in fresh.items():
            old = committed.get(key)
            if old is None:
                bad.append(f"  {name} {key}: not in the README's block\n    fresh:  {line}")
            elif key[0] in ("paper", "critical"):
                if cells(old)[2:] != cells(line)[2:]:
                    bad.append(f"  {name} {key}:\n    README: {old}\n    fresh:  {line}")
            elif old != line:
                bad.append(f"  {name} {key}:\n    README: {old}\n    fresh:  {line}")
    if a.print:
        print("\n".join(printed))
        return 0
    if a.write:
        with open(a.readme, "w") as f:
            f.write("\n".join(text))
        print(f"readme_results.py: {a.readme}: blocks {', '.join(BLOCKS)} written")
        return 0
    if bad:
        print(f"readme_results.py: {len(bad)} of {n_fresh} rows of {a.readme}'s generated blocks differ from "
              f"{a.report}/report.json (scripts/run.sh writes the blocks):\n" + "\n".join(bad), file=sys.stderr)
        return 1
    print(f"readme_results.py: {n_fresh} rows of the generated blocks equal the fresh report's "
          f"({n_left} rows it cannot fill left alone)")
    return 0


def cells(s):
    return [c.strip() for c in s.strip().strip("|").split("|")]


if __name__ == "__main__":
    sys.exit(main())
