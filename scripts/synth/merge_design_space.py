#!/usr/bin/env python3
"""The design space: cycles, resources and PSO quality of the chosen design and its variants
(scripts/campaign/main_job.toml: synth_variant.py runs and tva_alloc_quality runs).

report.json gains
  "design_space": [{particles, iterations, pattern_iterations, evaluations, clocks_per_particle,
                    cycles_per_solve, lut6, ff, mul18, pso_gap_median_pct, pso_gap_p99_pct,
                    pso_gap_p99_pct_critical, chosen}, ...]   swarm variants at the chosen word
                   lengths, sorted by cycles; the PSO gap is the golden PSO's to the exact optimum
                   on the closed-loop requests (tag _set = "closed_loop") and on the critical
                   condition's (_set = "critical")
  "word_length_variants": [{slip_frac_bits, coef_width, lut6, ff, mul18, ...}, ...]
and report.md the section "Design space" with design_space.png (resources and PSO gap against
cycles per solve). Cycles are the cycle model's (hls/alloc/cycle_model.hpp, generated into each
variant's tva_target.json); the chosen design's equals the RTL's count (tests/rtl).

Usage: merge_design_space.py --report DIR --target FILE [--synth FILE] [--variant FILE ...]
                             [--quality FILE ...]
A FILE is a program's JSON or a result file of the campaign runner.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from report_sections import Report  # noqa: E402
from merge_synth import core_row, fmt_int, fmt_mul, load, load_table  # noqa: E402

MARK = "## Design space"
# The solve time the design aims at (a couple of thousand cycles), drawn for reference; the
# budget the design meets is cycle_model.hpp's kCycleBudget.
CYCLES_AIM = 2500
SWARM = ("particles", "iterations", "pattern")


def load_run(path, what):
    """(params, result) of a runner's result file; ({}, table) of a program's own JSON."""
    d = load(path, what)
    if isinstance(d, dict) and "result" in d and "params" in d:
        return d["params"], load_table(path, what)
    return {}, d


def plot(rows, target, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
    for n, r in enumerate(rows):
        lab = f"{r['particles']} x (1+{r['iterations']}+{r['pattern_iterations']})"
        mk = "*" if r["chosen"] else "o"
        big = 90 if r["chosen"] else 40
        lut = 100.0 * r["lut6"] / target["budget_lut6"]
        mul = 100.0 * r["mul18"] / target["budget_mul18"]
        ax1.scatter(r["cycles_per_solve"], lut, s=big, marker=mk, color="#0077bb", zorder=3,
                    label="LUT6" if n == 0 else None)
        ax1.scatter(r["cycles_per_solve"], mul, s=big, marker=mk, color="#009988", zorder=3,
                    label="18x18 multipliers" if n == 0 else None)
        ax1.annotate(lab, (r["cycles_per_solve"], mul), textcoords="offset points",
                     xytext=(0, -14 - 9 * (n % 2)), fontsize=6.5, ha="center")
        for key, col, name in (("pso_gap_p99_pct", "#0077bb", "closed loop"),
                               ("pso_gap_p99_pct_critical", "#ee7733", "critical condition")):
            if r.get(key) is not None:
                ax2.scatter(r["cycles_per_solve"], max(r[key], 1e-6), marker=mk, color=col,
                            s=big, zorder=3, label=name if n == 0 else None)
        ax2.annotate(lab, (r["cycles_per_solve"], max(r.get("pso_gap_p99_pct") or 1e-6, 1e-6)),
                     textcoords="offset points", xytext=(5, -10), fontsize=7)
    ax1.axhline(100.0, color="k", lw=0.8, ls="--")
    ax1.set_ylim(0, 115)
    ax1.text(ax1.get_xlim()[1], 100.0, "budget ", va="bottom", ha="right", fontsize=7)
    for ax in (ax1, ax2):
        ax.axvline(CYCLES_AIM, color="grey", lw=0.8, ls=":")
        ax.text(CYCLES_AIM, ax.get_ylim()[1], f" {CYCLES_AIM:,} cycles", va="top", fontsize=7,
                color="grey")
        ax.set_xlabel("cycles per solve (cycle model)")
        ax.grid(alpha=0.3)
    ax1.legend(fontsize=7, loc="lower right")
    ax1.set_ylabel("share of the core's budget [%] (Yosys)")
    ax1.set_title("Resources of the allocator core", fontsize=9)
    ax2.set_yscale("log")
    ax2.set_ylabel("PSO gap to the exact optimum, p99 [%]")
    ax2.set_title("Quality of the swarm (golden PSO)", fontsize=9)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", required=True, metavar="DIR")
    ap.add_argument("--target", required=True, metavar="FILE", help="the build's tva_target.json")
    ap.add_argument("--synth", metavar="FILE", help="the chosen design's synthesis (yosys_synth.py)")
    ap.add_argument("--variant", action="append", default=[], metavar="FILE",
                    help="a variant's synthesis (synth_variant.py); repeatable")
    ap.add_argument("--quality", action="append", default=[], metavar="FILE",
                    help="a tva_alloc_quality run (runner result file with tags _set); repeatable")
    a = ap.parse_args(argv)
    try:
        target = load(a.target, "target")
        rep = Report(a.report)
        chosen_syn = load_table(a.synth, "synthesis table") if a.synth else None
        variants = [load_table(v, "variant synthesis") for v in a.variant]
        bad = [p for p, v in zip(a.variant, variants) if "variant" not in v or core_row(v) is None]
        if bad:
            raise ValueError("not a variant's synthesis (synth_variant.py): " + ", ".join(bad))
        quality = [load_run(q, "quality run") for q in a.quality]
    except (OSError, ValueError) as e:
        print(f"merge_design_space.py: {e}", file=sys.stderr)
        return 1

    chosen = {"slip_frac_bits": target["slip_frac_bits"], "coef_width": target["coef_width"],
              "particles": target["particles"], "iterations": target["move_iterations"],
              "pattern": target["pattern_iterations"], "solve_cycles": target["solve_cycles"]}
    points = []  # (variant parameters, synthesis table or None, chosen?)
    if chosen_syn is not None:
        points.append((chosen, chosen_syn, True))
    for v in variants:
        points.append((v["variant"], v, False))
    gaps = {}  # swarm key -> {set: quality result}
    for params, res in quality:
        if any(k not in params for k in SWARM):
            print(f"merge_design_space.py: a quality run names no {'/'.join(SWARM)} "
                  f"(params {params})", file=sys.stderr)
            return 1
        # A run with gbest_delay = 0 measures the synchronous gbest of the same swarm.
        sync = "_sync" if int(params.get("gbest_delay", target["gbest_delay"])) == 0 else ""
        gaps.setdefault(tuple(int(params[k]) for k in SWARM), {})[params.get("_set", "closed_loop") + sync] = res

    def wl(v):
        return (v["slip_frac_bits"], v["coef_width"]) == (chosen["slip_frac_bits"], chosen["coef_width"])

    def sw(v):
        return tuple(v[k] for k in SWARM) == tuple(chosen[k] for k in SWARM)

    design, words = [], []
    for v, syn, is_chosen in points:
        c = core_row(syn)
        if wl(v):
            g = gaps.get(tuple(v[k] for k in SWARM), {})
            design.append({
                "particles": v["particles"], "iterations": v["iterations"],
                "pattern_iterations": v["pattern"],
                "evaluations": v["particles"] * (1 + v["iterations"] + v["pattern"]),
                "clocks_per_particle": target["eval_interval"],
                "cycles_per_solve": v["solve_cycles"], "lut6": c["lut6"], "ff": c["ff"],
                "mul18": c["mul18"],
                "pso_gap_median_pct": g.get("closed_loop", {}).get("pso_gap_median_pct"),
                "pso_gap_p99_pct": g.get("closed_loop", {}).get("pso_gap_p99_pct"),
                "pso_gap_p99_pct_critical": g.get("critical", {}).get("pso_gap_p99_pct"),
                "pso_gap_p99_pct_sync": g.get("closed_loop_sync", {}).get("pso_gap_p99_pct"),
                "pso_gap_p99_pct_critical_sync": g.get("critical_sync", {}).get("pso_gap_p99_pct"),
                "chosen": is_chosen})
        if sw(v):
            words.append({"slip_frac_bits": v["slip_frac_bits"], "coef_width": v["coef_width"],
                          "lut6": c["lut6"], "ff": c["ff"], "mul18": c["mul18"],
                          "bram_bits": c["bram_bits"], "logic_depth": c["logic_depth"],
                          "within_budget": c["lut6"] <= target["budget_lut6"]
                          and c["mul18"] <= target["budget_mul18"], "chosen": is_chosen})
    design.sort(key=lambda r: r["cycles_per_solve"])
    words.sort(key=lambda r: (r["slip_frac_bits"], r["coef_width"]))
    rep.json["design_space"] = design
    if len(words) > 1:
        rep.json["word_length_variants"] = words

    def pct(x):
        return "-" if x is None else f"{x:.4f}"

    lines = []
    if design:
        lines += [f"The allocator core for other swarms at the chosen word lengths: every point "
                  f"synthesised by Yosys (scripts/synth/synth_variant.py, the package generated for "
                  f"it), its cycles from the cycle model ({target['eval_interval']} clocks per "
                  f"particle, the same evaluator), its PSO gap that of the golden PSO with the same "
                  f"swarm against the exact optimum, on the requests of the dlc_mu0.3_60kmh closed "
                  f"loop and of the critical condition (dlc_mu0.3_60kmh_traction), each recorded "
                  f"with mpc_golden. Budget: {fmt_int(target['budget_lut6'])} LUT6, "
                  f"{target['budget_mul18']} multipliers. Only the chosen design is co-simulated.", "",
                  "| particles x (1 + moves + pattern) | evaluations | cycles per solve | core LUT6 "
                  "| FF | mul18 | PSO gap median % | p99 % | p99 % critical | p99 % with a synchronous gbest "
                  "(closed loop / critical) |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
        for r in design:
            lines.append(f"| {r['particles']} x (1 + {r['iterations']} + {r['pattern_iterations']})"
                         f"{' (chosen)' if r['chosen'] else ''} | {fmt_int(r['evaluations'])} | "
                         f"{fmt_int(r['cycles_per_solve'])} | {fmt_int(r['lut6'])} | "
                         f"{fmt_int(r['ff'])} | {fmt_mul(r['mul18'])} | {pct(r['pso_gap_median_pct'])} | "
                         f"{pct(r['pso_gap_p99_pct'])} | {pct(r['pso_gap_p99_pct_critical'])} | "
                         + ("-" if r["pso_gap_p99_pct_sync"] is None else
                            f"{pct(r['pso_gap_p99_pct_sync'])} / {pct(r['pso_gap_p99_pct_critical_sync'])}")
                         + " |")
        out_png = os.path.join(a.report, "design_space.png")
        if plot(design, target, out_png):
            lines += ["", "![design space](design_space.png)"]
    if len(words) > 1:
        lines += ["", "Word-length variants of the chosen swarm (the section \"Word lengths of the "
                  "fixed-point allocator\" gives their cost gap):", "",
                  "| slip frac bits | coef width | core LUT6 | FF | mul18 | memory bits | "
                  "logic depth | within budget |", "|---:|---:|---:|---:|---:|---:|---:|---|"]
        for r in words:
            lines.append(f"| {r['slip_frac_bits']}{' (chosen)' if r['chosen'] else ''} | "
                         f"{r['coef_width']} | {fmt_int(r['lut6'])} | {fmt_int(r['ff'])} | "
                         f"{fmt_mul(r['mul18'])} | {fmt_int(r['bram_bits'])} | {r['logic_depth']} | "
                         f"{'yes' if r['within_budget'] else 'NO'} |")
    if lines:
        rep.set_section(MARK, lines)
    rep.save()
    print(f"merge_design_space.py: {len(design)} design points, {len(words)} word-length points "
          f"into {rep.json_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
