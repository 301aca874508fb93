#!/usr/bin/env python3
"""Checks of scripts/campaign/tva_campaign.py on small campaigns of tva_sim runs.

  --mode local   expansion (cross products, seeded samples, ids), the local pool (results, a
                 failing run retried and reported, exit status), resuming (finished runs are not
                 run again), merge; a campaign of two programs (tva_sim and echo_run.py) with
                 placeholders, profiles, a shared sample stream, files --where, --exclude.
  --mode slurm   a one-node Slurm cluster on this machine (scripts/campaign/slurm_local.sh,
                 under the build folder), the same campaign through the Slurm backend and the
                 local one: identical result files. The cluster is stopped whatever happens.
"""
import argparse
import filecmp
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "scripts" / "campaign" / "tva_campaign.py"
SLURM = ROOT / "scripts" / "campaign" / "slurm_local.sh"

CAMPAIGN = """
[campaign]
name = "check"
seed = 7

[[block]]
scenario = ["dlc_mu0.3_60kmh", "dlc_mu0.8_80kmh"]
allocator = ["none", "sca"]
duration = 5.0

[[block]]
scenario = "dlc_mu0.3_60kmh"
allocator = "mpc_golden"
duration = 5.0
[block.sample]
n = 2
q = { lo = 4275.0, hi = 17100.0 }
w_slip = { lo = 1e5, hi = 1e7, log = true }
"""
# Two programs on one pool, placeholders, profiles, a shared sample stream.
MIXED = """
[campaign]
name = "mixed"
seed = 3

[[block]]
scenario = "dlc_mu0.3_60kmh"
allocator = "none"
duration = 2.0

[[block]]
program = "tests/campaign/echo_run.py"
tag = ["a", "b"]
where = "{build}/x"
work = "{run_dir}"

[[block]]
profile = "full"
program = "tests/campaign/echo_run.py"
tag = "c"

[[block]]
program = "tests/campaign/echo_run.py"
tag = "s1"
[block.sample]
n = 2
stream = "w"
q = { lo = 1.0, hi = 2.0 }

[[block]]
program = "tests/campaign/echo_run.py"
tag = "s2"
[block.sample]
n = 2
stream = "w"
q = { lo = 1.0, hi = 2.0 }
"""
BROKEN = """
[[block]]
scenario = "no_such_scenario"
allocator = "sca"
duration = 0.5
"""


def check(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)
    print("ok:", what)


def tool(*args, env=None):
    return subprocess.run([sys.executable, str(TOOL), *map(str, args)], capture_output=True, text=True,
                          env=env)


def results(out):
    return sorted((out / "runs").glob("*.json"))


def local(build, work, with_main_job):
    camp = work / "c.toml"
    camp.write_text(CAMPAIGN)
    e1, e2 = tool("expand", camp), tool("expand", camp)
    check(e1.returncode == 0, "expand runs")
    runs = [json.loads(x) for x in e1.stdout.splitlines()]
    check(e1.stdout == e2.stdout, "expansion is deterministic (seeded samples)")
    check(len(runs) == 4 + 2, "4 cross-product runs + 2 sampled sets")
    sets = [r["params"] for r in runs if "set" in r["params"]]
    check(sorted(s["set"] for s in sets) == [0, 1] and all(4275 <= s["q"] <= 17100 for s in sets)
          and all(1e5 <= s["w_slip"] <= 1e7 for s in sets), "sampled sets inside their ranges")
    check(len({r["id"] for r in runs}) == len(runs), "run ids distinct")

    out = work / "local"
    p = tool("run", camp, "--out", out, "--build", build, "--workers", 2, "--quiet")
    check(p.returncode == 0, f"local run succeeds ({p.stderr.strip()})")
    files = results(out)
    check(len(files) == 6, "one result file per run")
    r0 = json.loads(files[0].read_text())
    check({"id", "params", "result"} <= set(r0) and "J1e" in r0["result"] and "wall_s" not in r0["result"],
          "result files hold the parameters and the metrics, not the wall time")
    stamp = {f.name: f.stat().st_mtime_ns for f in files}
    p = tool("run", camp, "--out", out, "--build", build, "--workers", 2, "--quiet")
    check(p.returncode == 0 and {f.name: f.stat().st_mtime_ns for f in results(out)} == stamp,
          "a second run resumes: finished runs are not run again")
    (out / "program.sha1").write_text("0" * 40 + "\n")
    p = tool("run", camp, "--out", out, "--build", build, "--quiet")
    check(p.returncode == 2 and "another build" in p.stderr, "results of another build are not resumed")
    p = tool("run", camp, "--out", out, "--build", build, "--workers", 2, "--quiet", "--fresh")
    check(p.returncode == 0 and len(results(out)) == 6, "--fresh starts over")
    summary = json.loads((out / "summary.json").read_text())
    check(summary["results"] == 6 and summary["failed"] == 0, "merge: summary.json counts the results")
    check(len((out / "summary.csv").read_text().splitlines()) == 7, "merge: summary.csv, one line per run")

    t2 = subprocess.run([sys.executable, str(ROOT / "scripts" / "campaign" / "table2.py"), str(camp),
                         "--out", str(out)], capture_output=True, text=True)
    check(t2.returncode == 0, f"table2.py on the campaign ({t2.stderr.strip()})")
    t = json.loads((out / "table2.json").read_text())["dlc_mu0.3_60kmh"]
    mpc = [json.loads(f.read_text()) for f in results(out)]
    mpc = [r["result"]["J3e"] for r in mpc if r["params"]["allocator"] == "mpc_golden"]
    sca = [json.loads(f.read_text()) for f in results(out)]
    sca = [r["result"]["J3e"] for r in sca if r["params"]["allocator"] == "sca"
           and r["params"]["scenario"] == "dlc_mu0.3_60kmh"][0]
    mean = sum(mpc) / len(mpc)
    check(t["sets"] == 2 and abs(t["mpc_golden"]["J3e_mean"] - mean) <= 1e-9 * mean
          and abs(t["improvement_pct"]["J3e"] - 100 * (sca - mean) / sca) <= 1e-9,
          "table2: the sets' mean and its improvement over sca from the result files")

    mixed(build, work)
    if with_main_job:
        main_job(build)
    else:
        print("left out: the main_job.toml check (this build has no tva_link_faults or "
              "tva_wordlength_sweep)")

    bad = work / "bad.toml"
    bad.write_text(BROKEN)
    p = tool("run", bad, "--out", work / "bad", "--build", build, "--retries", 1, "--quiet")
    failed = list((work / "bad" / "failed").glob("*.txt"))
    check(p.returncode == 1 and len(failed) == 1, "a failing run is reported, the exit status is 1")
    text = failed[0].read_text()
    check("attempts: 2" in text and "no_such_scenario" in text, "the failure names its command, attempts, error")
    p = tool("run", work / "missing.toml", "--out", work / "x", "--build", build)
    check(p.returncode == 2 and "no campaign file" in p.stderr, "a missing campaign file is a clear error")
    return 0


def mixed(build, work):
    camp = work / "mixed.toml"
    camp.write_text(MIXED)
    runs = [json.loads(x) for x in tool("expand", camp).stdout.splitlines()]
    full = [json.loads(x) for x in tool("expand", camp, "--profile", "full").stdout.splitlines()]
    check(len(runs) == 1 + 2 + 2 + 2 and len(full) == len(runs) + 1,
          "a block with profile = \"full\" runs only in the full profile")
    qs = {r["params"]["tag"]: [] for r in runs if "set" in r["params"]}
    for r in runs:
        if "set" in r["params"]:
            qs[r["params"]["tag"]].append(r["params"]["q"])
    check(qs["s1"] == qs["s2"], "blocks naming one sample stream draw the same sets")
    out = work / "mixed"
    p = tool("run", camp, "--out", out, "--build", build, "--workers", 2, "--quiet")
    check(p.returncode == 0, f"a campaign of two programs runs ({p.stderr.strip()[-300:]})")
    res = {r["id"]: json.loads((out / "runs" / f"{r['id']}.json").read_text()) for r in runs}
    echo = [v for v in res.values() if v["params"].get("program") == "tests/campaign/echo_run.py"
            and v["params"]["tag"] in ("a", "b")]
    check(len(echo) == 2 and all(v["result"]["flags"]["where"] == f"{build}/x" for v in echo),
          "{build} is replaced by the build folder in the command")
    check(all(v["result"]["flags"]["work"] == str(out.resolve() / "work" / v["id"])
              and (out / "work" / v["id"] / "left_here.txt").exists() for v in echo),
          "{run_dir} is the run's own kept folder OUT/work/<id>")
    check(all("program" not in v["result"]["flags"] and "tag" in v["result"]["flags"] for v in echo),
          "a block's program is a parameter of the run, not a flag")
    sim = [v for v in res.values() if "program" not in v["params"]]
    check(len(sim) == 1 and "J1e" in sim[0]["result"], "the campaign's default program ran the other block")
    f = tool("files", camp, "--out", out, "--where", "program=tests/campaign/echo_run.py",
             "--where", "tag=a")
    check(f.returncode == 0 and len(f.stdout.split()) == 1 and f.stdout.strip().endswith(
          f"{echo[0]['id'] if echo[0]['params']['tag'] == 'a' else echo[1]['id']}.json"),
          "files --where selects result files by parameters")
    ex = work / "mixed_ex"
    p = tool("run", camp, "--out", ex, "--build", build, "--quiet", "--exclude",
             "program=tests/campaign/echo_run.py")
    check(p.returncode == 0 and len(results(ex)) == 1, "--exclude leaves runs out")
    badph = work / "badph.toml"
    badph.write_text('[[block]]\nscenario = "dlc_mu0.3_60kmh"\ntrace = "{nowhere}/x.csv"\n')
    p = tool("run", badph, "--out", work / "badph", "--build", build, "--quiet")
    check(p.returncode == 2 and "bad placeholder" in p.stderr and not (work / "badph" / "runs").exists(),
          "an unknown placeholder is a clear error before any run starts")


def main_job(build):
    """scripts/campaign/main_job.toml names exactly the sweep's configurations (the program's
    compile-time list) and the programs it names exist in this build."""
    camp = ROOT / "scripts" / "campaign" / "main_job.toml"
    for prof in ("default", "full"):
        e = tool("expand", camp, "--profile", prof)
        check(e.returncode == 0, f"main_job.toml expands ({prof})")
        runs = [json.loads(x)["params"] for x in e.stdout.splitlines()]
        progs = {r["program"] for r in runs}
        check(all((ROOT / p).is_file() if p.endswith(".py") else os.access(build / "tb" / p, os.X_OK)
                  for p in progs), f"main_job.toml ({prof}): every program exists: {sorted(progs)}")
    sweep = build / "tb" / "bench" / "tva_wordlength_sweep"
    lst = subprocess.run([str(sweep), "--list"], capture_output=True, text=True)
    check(lst.returncode == 0, "tva_wordlength_sweep --list")
    listed = sorted(tuple(map(int, x.split())) for x in lst.stdout.splitlines() if x.strip())
    named = sorted((r["slip_frac"], r["coef_width"]) for r in runs
                   if r["program"] == "bench/tva_wordlength_sweep")
    check(listed == named and len(named) > 1,
          f"main_job.toml's sweep runs are the program's configurations ({len(listed)})")


def slurm(build, work):
    if os.geteuid() != 0:
        # The one-node cluster's daemons run as root (SlurmUser=root, munged forced); CI runs as
        # root and runs this test. Anywhere else it says so and counts as skipped.
        print("SKIP: the one-node Slurm cluster needs root (the daemons run as root); not run")
        return 77
    for prog in ("slurmctld", "slurmd", "munged", "sbatch"):
        check(shutil.which(prog) is not None, f"{prog} installed (scripts/setup.sh)")
    camp = work / "c.toml"
    camp.write_text(CAMPAIGN)
    cluster = Path(build) / "slurm_cluster"
    env = dict(os.environ)
    try:
        p = subprocess.run([str(SLURM), "start", str(cluster)], capture_output=True, text=True)
        check(p.returncode == 0, f"one-node cluster starts ({p.stderr.strip()[-400:]})")
        env["SLURM_CONF"] = str(cluster / "slurm.conf")
        ps = tool("run", camp, "--out", work / "slurm", "--build", build, "--backend", "slurm",
                  "--chunk-size", 2, "--poll", 0.5, "--quiet", env=env)
        check(ps.returncode == 0, f"Slurm backend run succeeds ({ps.stderr.strip()[-400:]})")
        pl = tool("run", camp, "--out", work / "local", "--build", build, "--workers", 2, "--quiet")
        check(pl.returncode == 0, "local backend run succeeds")
        a, b = results(work / "slurm"), results(work / "local")
        check(len(a) == 6 and [f.name for f in a] == [f.name for f in b], "the same runs from both backends")
        check(all(filecmp.cmp(x, y, shallow=False) for x, y in zip(a, b)),
              "identical result files from the Slurm and the local backend")
        t = json.loads((work / "slurm" / "timing" / a[0].name).read_text())
        check(t["backend"] == "slurm", "the Slurm runs ran in array tasks")
    finally:
        subprocess.run([str(SLURM), "stop", str(cluster)], capture_output=True)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build", required=True)
    ap.add_argument("--mode", choices=["local", "slurm"], required=True)
    ap.add_argument("--main-job", action="store_true",
                    help="local: also check scripts/campaign/main_job.toml against the build")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(dir=a.build, prefix="campaign_test_") as d:
        if a.mode == "local":
            return local(Path(a.build).resolve(), Path(d), a.main_job)
        return slurm(Path(a.build).resolve(), Path(d))


if __name__ == "__main__":
    sys.exit(main())
