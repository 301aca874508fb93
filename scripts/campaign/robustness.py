#!/usr/bin/env python3
"""Robustness map from a finished campaign (scripts/campaign/robustness.toml): per allocator the
runs that complete the double lane change, stay yaw-stable and spin a wheel, as heat maps over
mu x speed (one column per drive demand), and the conditions where mpc_golden holds the car
(yaw-stable) and sca does not. Writes robustness.json and robustness.png into the result folder;
--report DIR also puts report.json "robustness" and a report.md section.

    /usr/bin/python3 scripts/campaign/robustness.py scripts/campaign/robustness.toml --out build/campaigns/robustness
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import tva_campaign  # noqa: E402

ALLOCATORS = ("none", "sca", "mpc_golden")


def cond(p: dict) -> tuple:
    return (p["mu"], p["speed_kmh"], p["pedal_grip"])


def summarise(results: list[dict]) -> dict:
    by = {a: {} for a in ALLOCATORS}
    for r in results:
        a = r["params"]["allocator"]
        if a in by:
            by[a][cond(r["params"])] = r["result"]
    out = {"runs": len(results), "conditions": len(set().union(*[set(v) for v in by.values()]))}
    for a, runs in by.items():
        out[a] = {"runs": len(runs),
                  "completed": sum(bool(m["completed"]) for m in runs.values()),
                  "yaw_stable": sum(bool(m["yaw_stable"]) for m in runs.values()),
                  "spun": sum(m["spin_time_max_s"] > 0 for m in runs.values()),
                  "aborted": sum(bool(m["aborted"]) for m in runs.values())}
    both = set(by["sca"]) & set(by["mpc_golden"])
    out["mpc_holds_sca_fails"] = sum(by["mpc_golden"][c]["yaw_stable"] and not by["sca"][c]["yaw_stable"]
                                     for c in both)
    out["sca_holds_mpc_fails"] = sum(by["sca"][c]["yaw_stable"] and not by["mpc_golden"][c]["yaw_stable"]
                                     for c in both)
    out["mpc_no_spin_sca_spins"] = sum(by["mpc_golden"][c]["spin_time_max_s"] == 0
                                       and by["sca"][c]["spin_time_max_s"] > 0 for c in both)
    return out, by


def plot(by: dict, path: Path) -> bool:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError:
        return False
    conds = sorted(set().union(*[set(v) for v in by.values()]))
    mus = sorted({c[0] for c in conds})
    speeds = sorted({c[1] for c in conds})
    demands = sorted({c[2] for c in conds})
    rows = [(a, "state") for a in ALLOCATORS] + [("mpc_golden vs sca", "diff")]
    fig, axes = plt.subplots(len(rows), len(demands), figsize=(3.8 * len(demands), 2.9 * len(rows)),
                             squeeze=False, layout="constrained")
    from matplotlib.colors import ListedColormap
    state_cmap = ListedColormap(["#c0392b", "#f5b041", "#58d68d", "#1e8449"])
    diff_cmap = ListedColormap(["#c0392b", "#d5d8dc", "#1e8449"])
    for i, (a, kind) in enumerate(rows):
        for j, d in enumerate(demands):
            ax = axes[i][j]
            z = np.full((len(mus), len(speeds)), np.nan)
            spin = np.zeros_like(z, dtype=bool)
            for u, mu in enumerate(mus):
                for v, sp in enumerate(speeds):
                    c = (mu, sp, d)
                    if kind == "state":
                        m = by[a].get(c)
                        if m is None:
                            continue
                        # 0 unstable, 1 yaw-stable, 2 completed (not stable), 3 completed and stable
                        z[u, v] = (2 if m["completed"] else 0) + (1 if m["yaw_stable"] else 0)
                        spin[u, v] = m["spin_time_max_s"] > 0
                    else:
                        s, g = by["sca"].get(c), by["mpc_golden"].get(c)
                        if s is None or g is None:
                            continue
                        z[u, v] = int(bool(g["yaw_stable"])) - int(bool(s["yaw_stable"])) + 1
            im = ax.imshow(z, origin="lower", aspect="auto", vmin=0, vmax=3 if kind == "state" else 2,
                           cmap=state_cmap if kind == "state" else diff_cmap,
                           extent=(speeds[0] - 5, speeds[-1] + 5, mus[0] - 0.05, mus[-1] + 0.05))
            if kind == "state":
                for u, mu in enumerate(mus):
                    for v, sp in enumerate(speeds):
                        if spin[u, v]:
                            ax.plot(sp, mu, "x", color="k", ms=4)
            ax.set_title(f"{a}: demand {d:.2f} mu M g Re", fontsize=8)
            ax.set_xlabel("speed [km/h]", fontsize=8)
            ax.set_ylabel("mu", fontsize=8)
            ax.tick_params(labelsize=7)
        if kind == "state":
            cb = fig.colorbar(im, ax=axes[i].tolist(), ticks=[0, 1, 2, 3], fraction=0.03)
            cb.ax.set_yticklabels(["unstable", "yaw-stable", "completed", "both"], fontsize=7)
        else:
            cb = fig.colorbar(im, ax=axes[i].tolist(), ticks=[0, 1, 2], fraction=0.03)
            cb.ax.set_yticklabels(["sca holds, MPC not", "same", "MPC holds, sca not"], fontsize=7)
    fig.suptitle("Double lane change, flat road: x = a wheel spun past its force peak", fontsize=10)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("campaign")
    ap.add_argument("--out", required=True, help="the campaign's result folder")
    ap.add_argument("--report", metavar="DIR", help="also into DIR/report.json and report.md")
    a = ap.parse_args(argv)
    out = Path(a.out)
    try:
        results = tva_campaign.finished_results(Path(a.campaign), out)
    except tva_campaign.MissingResults as e:
        sys.stderr.write(f"robustness: {e}\n")
        return 1
    except tva_campaign.CampaignError as e:
        sys.stderr.write(f"robustness: {e}\n")
        return 2
    summary, by = summarise(results)
    (out / "robustness.json").write_text(json.dumps(summary, indent=1) + "\n")
    plotted = plot(by, out / "robustness.png")
    if a.report:
        sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
        from report_sections import add_to_report
        lines = [f"{summary['runs']} runs over {summary['conditions']} conditions (scripts/campaign/"
                 "robustness.toml: mu 0.2-1.0, 40-100 km/h, the pedal at 1/3, 2/3 and 1 of mu M g Re"
                 " from X = 60 to 200 m, flat road).", "",
                 "| allocator | runs | completed | yaw stable | a wheel spun | aborted |",
                 "|---|---|---|---|---|---|"]
        for al in ALLOCATORS:
            s = summary[al]
            lines.append(f"| {al} | {s['runs']} | {s['completed']} | {s['yaw_stable']} | {s['spun']} | {s['aborted']} |")
        lines += ["", f"Conditions where mpc_golden stays yaw-stable and sca does not: "
                  f"{summary['mpc_holds_sca_fails']}; the reverse: {summary['sca_holds_mpc_fails']}; "
                  f"mpc_golden spins no wheel where sca does: {summary['mpc_no_spin_sca_spins']}."]
        add_to_report(a.report, "robustness", summary, "## Robustness map", lines,
                      image=out / "robustness.png" if plotted else None, alt="robustness map")
    sys.stderr.write(f"robustness: {summary['runs']} runs into {out}/robustness.json"
                     f"{', robustness.png' if plotted else ''}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
