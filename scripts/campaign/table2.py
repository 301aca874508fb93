#!/usr/bin/env python3
"""The paper's Table 2 from a finished campaign (scripts/campaign/table2.toml): per scenario, sca's
J1e / J2e / J3e, the MPC allocators' mean, median, min and max over the random weight sets, the
improvement of the mean over sca next to the paper's 47 / 41 / 86 %, the share of sets in which
the MPC beats sca, and the completion and yaw-stability counts. Writes table2.json, table2.md and
table2.png (per-set scatter) into the campaign's result folder.

    /usr/bin/python3 scripts/campaign/table2.py scripts/campaign/table2.toml --out build/campaigns/table2 [--profile full]
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import tva_campaign  # noqa: E402

INDICES = ("J1e", "J2e", "J3e")
PAPER_PCT = {"J1e": 47.0, "J2e": 41.0, "J3e": 86.0}
MPC = ("mpc_golden", "mpc_exact")


def table2(results: list[dict]) -> dict:
    by_sc: dict[str, dict] = {}
    for r in results:
        p, m = r["params"], r["result"]
        sc = by_sc.setdefault(p["scenario"], {"sca": None, **{a: {} for a in MPC}})
        if p["allocator"] == "sca" and "set" not in p:
            sc["sca"] = m
        elif p["allocator"] in MPC and "set" in p:
            sc[p["allocator"]][p["set"]] = m
    out = {}
    for name, sc in sorted(by_sc.items()):
        sca = sc["sca"]
        if sca is None:
            continue
        entry = {"sets": max((len(sc[a]) for a in MPC), default=0),
                 "sca": {k: sca[k] for k in INDICES},
                 "completed": {"sca": bool(sca["completed"])},
                 "yaw_stable": {"sca": bool(sca["yaw_stable"])}}
        for a in MPC:
            runs = [sc[a][k] for k in sorted(sc[a])]
            if not runs:
                continue
            st = {}
            for k in INDICES:
                v = [x[k] for x in runs]
                st.update({f"{k}_mean": statistics.fmean(v), f"{k}_median": statistics.median(v),
                           f"{k}_min": min(v), f"{k}_max": max(v),
                           f"{k}_beats_sca_share": sum(x < sca[k] for x in v) / len(v)})
            entry[a] = st
            entry["completed"][a] = sum(bool(x["completed"]) for x in runs)
            entry["yaw_stable"][a] = sum(bool(x["yaw_stable"]) for x in runs)
            key = "improvement_pct" if a == "mpc_golden" else f"improvement_pct_{a}"
            entry[key] = {k: (100.0 * (sca[k] - st[f"{k}_mean"]) / sca[k] if sca[k] else None)
                          for k in INDICES}
        entry["paper_improvement_pct"] = PAPER_PCT
        out[name] = entry
    return out


def markdown(t: dict) -> str:
    md = ["# Table 2 over random weight sets", "",
          "Per scenario: sca once; mpc_golden and mpc_exact for every weight set (Q, R0, S0, P scale;"
          " scripts/campaign/table2.toml). Improvement = 100 (sca - mean) / sca; the paper's Table 2:"
          " 47 / 41 / 86 %.", ""]
    for name, e in t.items():
        md += [f"### {name} ({e['sets']} sets)", "",
               "| | J1e | J2e | J3e |", "|---|---|---|---|",
               "| sca | " + " | ".join(f"{e['sca'][k]:.4g}" for k in INDICES) + " |"]
        for a in MPC:
            if a not in e:
                continue
            for stat in ("mean", "median", "min", "max"):
                md.append(f"| {a} {stat} | " + " | ".join(f"{e[a][f'{k}_{stat}']:.4g}" for k in INDICES) + " |")
            md.append(f"| {a} beats sca (share of sets) | " +
                      " | ".join(f"{100 * e[a][f'{k}_beats_sca_share']:.0f} %" for k in INDICES) + " |")
            key = "improvement_pct" if a == "mpc_golden" else f"improvement_pct_{a}"
            md.append(f"| {a} improvement of the mean | " +
                      " | ".join("-" if e[key][k] is None else f"{e[key][k]:.1f} %" for k in INDICES) + " |")
        md.append("| paper (Table 2) | 47 % | 41 % | 86 % |")
        md += ["", "completed: " + ", ".join(f"{a} {v}" for a, v in e["completed"].items()) +
               "; yaw stable: " + ", ".join(f"{a} {v}" for a, v in e["yaw_stable"].items()), ""]
    return "\n".join(md) + "\n"


def plot(t: dict, results: list[dict], path: Path) -> bool:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    names = list(t)
    fig, axes = plt.subplots(len(names), 3, figsize=(13, 3.2 * len(names)), squeeze=False)
    for i, name in enumerate(names):
        for j, k in enumerate(INDICES):
            ax = axes[i][j]
            for a, style in (("mpc_golden", "o"), ("mpc_exact", "x")):
                pts = sorted((r["params"]["set"], r["result"][k]) for r in results
                             if r["params"]["scenario"] == name and r["params"]["allocator"] == a
                             and "set" in r["params"])
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], style, ms=4, label=a)
            ax.axhline(t[name]["sca"][k], color="k", lw=1, label="sca")
            ax.set_title(f"{name}: {k}", fontsize=9)
            ax.set_xlabel("weight set")
            ax.set_yscale("log")
            if i == 0 and j == 0:
                ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("campaign")
    ap.add_argument("--out", required=True, help="the campaign's result folder")
    ap.add_argument("--report", metavar="DIR",
                    help="also put the table into DIR/report.json (\"table2\") and report.md")
    ap.add_argument("--profile", default="default",
                    help="the campaign's profile that was run (full: every scenario)")
    a = ap.parse_args(argv)
    out = Path(a.out)
    try:
        results = tva_campaign.finished_results(Path(a.campaign), out, a.profile)
    except tva_campaign.MissingResults as e:
        sys.stderr.write(f"table2: {e}\n")
        return 1
    except tva_campaign.CampaignError as e:
        sys.stderr.write(f"table2: {e}\n")
        return 2
    t = table2(results)
    (out / "table2.json").write_text(json.dumps(t, indent=1) + "\n")
    (out / "table2.md").write_text(markdown(t))
    plotted = plot(t, results, out / "table2.png")
    if a.report:
        sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
        from report_sections import add_to_report
        add_to_report(a.report, "table2", t, "## Table 2 over 50 random weight sets",
                      [markdown(t).split("\n", 1)[1].strip()],
                      image=out / "table2.png" if plotted else None, alt="Table 2 per weight set")
    sys.stderr.write(f"table2: {', '.join(t)} into {out}/table2.json, table2.md"
                     f"{', table2.png' if plotted else ' (no matplotlib: no plot)'}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
