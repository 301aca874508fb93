#!/usr/bin/env python3
"""Throughput of the campaign runner, measured: the same small campaign (scripts/campaign/
bench.toml) on 1 and on 2 local workers, and through a one-node Slurm cluster on this machine
(scripts/campaign/slurm_local.sh, one run per array task) when Slurm is installed and this runs
as root. Reports runs per second per worker, the speed-up from 1 to 2 workers, the Slurm overhead
per array task, and an estimate of the full robustness map's wall time on N nodes. Writes
DIR/campaign_bench.json; --report DIR also puts report.json "campaign" and a report.md section.
Timings are measured here and reported, never asserted.

    /usr/bin/python3 scripts/campaign/bench_campaign.py --build build --work build/campaigns/bench [--report build/report]
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import tva_campaign  # noqa: E402


def timed(args: list[str], env=None) -> float:
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, str(HERE / "tva_campaign.py"), *args], capture_output=True,
                       text=True, env=env)
    if p.returncode != 0:
        raise RuntimeError(p.stderr.strip()[-500:])
    return time.monotonic() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", required=True)
    ap.add_argument("--work", required=True, help="scratch folder for the bench's results")
    ap.add_argument("--report", metavar="DIR")
    ap.add_argument("--nodes", type=int, nargs="+", default=[1, 4, 16, 64],
                    help="node counts of the estimate (each with this machine's cores)")
    a = ap.parse_args(argv)
    work = Path(a.work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    camp = HERE / "bench.toml"
    runs = tva_campaign.expand(tva_campaign.load_campaign(camp))
    n = len(runs)
    base = ["run", str(camp), "--build", a.build, "--quiet", "--fresh"]
    out = {"campaign": str(camp.relative_to(HERE.parents[1])), "runs": n, "cores": os.cpu_count()}
    t1 = timed(base + ["--out", str(work / "w1"), "--workers", "1"])
    t2 = timed(base + ["--out", str(work / "w2"), "--workers", "2"])
    out.update({"wall_s_1_worker": t1, "wall_s_2_workers": t2,
                "runs_per_s_per_worker": n / t1, "speedup_1_to_2_workers": t1 / t2})
    slurm_ok = (os.geteuid() == 0 and all(shutil.which(p) for p in ("slurmctld", "slurmd", "munged")))
    if slurm_ok:
        cluster = work / "cluster"
        env = dict(os.environ, SLURM_CONF=str(cluster / "slurm.conf"))
        try:
            p = subprocess.run([str(HERE / "slurm_local.sh"), "start", str(cluster)], capture_output=True, text=True)
            if p.returncode != 0:
                raise RuntimeError(p.stderr.strip()[-300:])
            ts = timed(base + ["--out", str(work / "slurm"), "--backend", "slurm", "--chunk-size", "1",
                               "--poll", "0.2"], env=env)
        finally:
            subprocess.run([str(HERE / "slurm_local.sh"), "stop", str(cluster)], capture_output=True)
        cores = os.cpu_count() or 1
        # n tasks of one run each on `cores` CPUs: overhead per task beyond the local pool's time
        out.update({"wall_s_slurm_1_node": ts, "slurm_tasks": n,
                    "slurm_overhead_s_per_task": max(ts - t2, 0.0) * min(cores, 2) / n})
    else:
        out["slurm"] = "not measured (needs root and Debian's slurmctld, slurmd, munge)"
    # Estimate for the robustness map on N nodes of this machine's cores, chunks of 8 runs.
    rmap = tva_campaign.expand(tva_campaign.load_campaign(HERE / "robustness.toml"))
    per_run = 1.0 / out["runs_per_s_per_worker"]
    cores = os.cpu_count() or 1
    over = out.get("slurm_overhead_s_per_task", 0.0)
    est = {}
    for nodes in a.nodes:
        slots = nodes * cores
        tasks = -(-len(rmap) // 8)
        est[str(nodes)] = (len(rmap) * per_run + tasks * over) / slots
    out["robustness_map_runs"] = len(rmap)
    out["estimate_wall_s_robustness_map_on_nodes"] = est
    (work / "campaign_bench.json").write_text(json.dumps(out, indent=1) + "\n")
    if a.report:
        sys.path.insert(0, str(HERE.parent))
        from report_sections import add_to_report
        lines = [f"The campaign runner on {n} closed-loop runs ({out['campaign']}), this machine "
                 f"({cores} cores). Timings vary with the machine's load.", "",
                 "| figure | value |", "|---|---|",
                 f"| runs per second, 1 worker | {out['runs_per_s_per_worker']:.2f} |",
                 f"| speed-up 1 -> 2 workers | {out['speedup_1_to_2_workers']:.2f} |"]
        if "slurm_overhead_s_per_task" in out:
            lines.append(f"| Slurm (one-node cluster, one run per array task): wall time | {out['wall_s_slurm_1_node']:.1f} s "
                         f"(local, 2 workers: {t2:.1f} s) |")
            lines.append(f"| Slurm overhead per array task | {out['slurm_overhead_s_per_task']:.2f} s |")
        else:
            lines.append(f"| Slurm | {out['slurm']} |")
        for nodes, s in est.items():
            lines.append(f"| robustness map ({len(rmap)} runs, chunks of 8) on {nodes} node(s) of {cores} cores, estimated | {s:.0f} s |")
        add_to_report(a.report, "campaign", out, "## Campaign throughput", lines)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
