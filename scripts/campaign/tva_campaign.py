#!/usr/bin/env python3
"""Campaigns of runs (closed loops, link fault runs, sweep configurations, syntheses): expand a
campaign file, run it on a local pool of workers or as a Slurm job array, resume, retry, report
failures, merge the results.

A campaign file is TOML (Python's tomllib):

    [campaign]
    name = "table2"
    seed = 2015                 # seeds every random sample of the file
    program = "tva_sim"         # a program of build/tb (its flags are the run parameters)

    [[block]]                   # a cross product of the lists; scalars are fixed
    scenario = ["dlc_mu0.3_60kmh", "dlc_mu0.3_60kmh_traction"]
    allocator = "sca"

    [[block]]
    scenario = ["dlc_mu0.3_60kmh"]
    allocator = ["mpc_golden", "mpc_exact"]
    [block.sample]              # n seeded random sets, crossed with the lists above
    n = 50
    stream = "weights"          # optional: blocks naming the same stream draw the same sets
    q = { lo = 4275.0, hi = 17100.0 }           # uniform
    w_slip = { lo = 1e5, hi = 1e7, log = true }  # log-uniform

Each run is a dict of parameters; a parameter `foo_bar` becomes the flag `--foo-bar VALUE` of the
program (`true` becomes a bare `--foo-bar`). A sampled run also carries `set` (0 .. n-1), the same
for every run crossed with that set. A run's id is a hash of its parameters, so a campaign resumes:
runs with a result file are skipped.

A block may name its own `program` (then it is a parameter of its runs, part of their ids, not a
flag): a campaign can mix programs, for example the link fault runs, the word-length sweep's
configurations and Yosys syntheses on one pool. A program is one of build/tb (`tva_sim`,
`bench/tva_link_faults`), or, when its name ends in `.py`, a script of the source tree run by this
Python (`scripts/synth/yosys_synth.py`). Every program takes `--quiet` and `--json FILE` (its
result) besides the run's flags.

A parameter whose name starts with `_` is a tag: part of the run's id and its result file, not a
flag (e.g. `_set = "critical"` to tell two request sets apart in a merge).

In a string value, `{build}` (the build folder), `{src}` (the source tree) and `{run_dir}` (a folder
kept for the run's own files, OUT/work/<id>) are replaced when the command is made; the ids use
the text as written, so they do not depend on the machine.

A block with `profile = "full"` runs only with `run --profile full` (blocks without a profile run
in every profile): one file holds a campaign's reduced form and its full form.

Results (under --out): runs/<id>.json {"id", "params", "result"} with the program's --json output
less its wall time (identical whatever the backend); timing/<id>.json {"wall_s", "attempts",
"backend"}; failed/<id>.txt (the last attempt's command and error) for runs that failed every
attempt.
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import hashlib
import itertools
import json
import math
import os
import random
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# Keys of the program's JSON that depend on the machine, not on the run: kept out of the result
# at every depth (the run's own wall time is in timing/<id>.json).
TIMING_KEYS = ("wall_s",)


def without_timing(x):
    if isinstance(x, dict):
        return {k: without_timing(v) for k, v in x.items() if k not in TIMING_KEYS}
    if isinstance(x, list):
        return [without_timing(v) for v in x]
    return x


class CampaignError(Exception):
    pass


class MissingResults(CampaignError):
    """Some runs of the campaign have no result yet."""


# ------------------------------------------------------------------------------------------ expand
def _sample_value(rng: random.Random, key: str, spec) -> float:
    if not isinstance(spec, dict) or "lo" not in spec or "hi" not in spec:
        raise CampaignError(f"sample.{key}: expected {{lo = .., hi = ..[, log = true]}}, got {spec!r}")
    lo, hi = float(spec["lo"]), float(spec["hi"])
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        raise CampaignError(f"sample.{key}: need finite lo <= hi, got {lo}, {hi}")
    if spec.get("log", False):
        if lo <= 0:
            raise CampaignError(f"sample.{key}: a log-uniform range needs lo > 0")
        return math.exp(rng.uniform(math.log(lo), math.log(hi)))
    return rng.uniform(lo, hi)


def run_id(params: dict) -> str:
    text = json.dumps(params, sort_keys=True, separators=(",", ":"))
    return hashlib.sha1(text.encode()).hexdigest()[:16]


def expand(campaign: dict, profile: str = "default") -> list[dict]:
    """Every run of a parsed campaign file in `profile`, in a fixed order, each {"id", "params"}."""
    head = campaign.get("campaign", {})
    blocks = campaign.get("block", [])
    if not blocks:
        raise CampaignError("the campaign has no [[block]]")
    seed = int(head.get("seed", 0))
    runs, seen = [], set()
    for b, block in enumerate(blocks):
        lists, fixed, sample = {}, {}, block.get("sample")
        wanted = block.get("profile")
        if wanted is not None and not isinstance(wanted, str):
            raise CampaignError(f"block {b}: profile must be a name")
        if wanted is not None and wanted != profile:
            continue
        if isinstance(block.get("program", ""), list):
            raise CampaignError(f"block {b}: program must be one name, not a list")
        for key, value in block.items():
            if key in ("sample", "profile"):
                continue
            if isinstance(value, list):
                if not value:
                    raise CampaignError(f"block {b}: {key} is an empty list")
                lists[key] = value
            elif isinstance(value, (str, int, float, bool)):
                fixed[key] = value
            else:
                raise CampaignError(f"block {b}: {key} must be a value or a list of values")
        sets = [None]
        if sample is not None:
            n = int(sample.get("n", 0))
            if n < 1:
                raise CampaignError(f"block {b}: sample.n must be >= 1")
            # The random stream: the block's own, or one shared by name (blocks with the same
            # stream and keys draw the same sets, e.g. one set list over two profiles' blocks).
            stream = sample.get("stream", b)
            rng = random.Random(f"{seed}/{stream}")
            keys = sorted(k for k in sample if k not in ("n", "stream"))
            sets = [{k: _sample_value(rng, k, sample[k]) for k in keys} for _ in range(n)]
        names = list(lists)
        for k, drawn in enumerate(sets):
            for combo in itertools.product(*(lists[n] for n in names)):
                params = dict(fixed)
                params.update(zip(names, combo))
                if drawn is not None:
                    params.update(drawn)
                    params["set"] = k
                rid = run_id(params)
                if rid not in seen:
                    seen.add(rid)
                    runs.append({"id": rid, "params": params})
    if not runs:
        raise CampaignError(f"the campaign has no run in profile {profile!r}")
    return runs


def load_campaign(path: Path) -> dict:
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise CampaignError(f"no campaign file {path}") from None
    except tomllib.TOMLDecodeError as e:
        raise CampaignError(f"{path}: {e}") from None


# -------------------------------------------------------------------------------------- one run
def program_path(name: str, build: Path) -> Path:
    """A program of build/tb, or (a name ending in .py) a script of the source tree."""
    return ROOT / name if name.endswith(".py") else build / "tb" / name


def program_of(run: dict, default: str, build: Path) -> Path:
    return program_path(run["params"].get("program", default), build)


def command_of(params: dict, program: Path, json_out: Path, ctx: dict) -> list[str]:
    """The run's command line; ctx = {"build", "src", "run_dir"} for the placeholders."""
    cmd = [sys.executable, str(program)] if program.suffix == ".py" else [str(program)]
    for key, value in params.items():
        if key in ("set", "program") or key.startswith("_"):
            continue
        flag = "--" + key.replace("_", "-")
        if value is True:
            cmd.append(flag)
        elif value is False:
            continue
        elif isinstance(value, str):
            cmd += [flag, value.format_map(ctx) if "{" in value else value]
        else:
            cmd += [flag, repr(value) if isinstance(value, float) else str(value)]
    return cmd + ["--quiet", "--json", str(json_out)]


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp_", suffix=path.suffix)
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def execute(run: dict, out: Path, retries: int, backend: str, timeout_s: float | None,
            build: Path) -> bool:
    """Runs one run (up to 1 + retries attempts) with its program run["program"]; writes its
    result or its failure. True if done."""
    rid, params, program = run["id"], run["params"], Path(run["program"])
    run_dir = out / "work" / rid
    ctx = {"build": str(build), "src": str(ROOT), "run_dir": str(run_dir)}
    if any(isinstance(v, str) and "{run_dir}" in v for v in params.values()):
        run_dir.mkdir(parents=True, exist_ok=True)
    result_path = out / "runs" / f"{rid}.json"
    if result_path.exists():
        return True
    err = ""
    cmd: list[str] = []
    for attempt in range(1, retries + 2):
        with tempfile.TemporaryDirectory(dir=out, prefix=".run_") as tmp:
            json_out = Path(tmp) / "metrics.json"
            try:
                cmd = command_of(params, program, json_out, ctx)
            except (KeyError, ValueError) as e:
                raise CampaignError(f"run {rid}: bad placeholder in its parameters ({e}); "
                                    "known: {build}, {src}, {run_dir}") from None
            t0 = time.monotonic()
            try:
                p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                   timeout=timeout_s)
                ok, err = p.returncode == 0 and json_out.exists(), p.stderr.strip()
                if p.returncode != 0 and not err:
                    err = f"exit code {p.returncode}"
            except subprocess.TimeoutExpired:
                ok, err = False, f"timed out after {timeout_s} s"
            wall = time.monotonic() - t0
            if ok:
                metrics = without_timing(json.loads(json_out.read_text()))
                _write_atomic(out / "timing" / f"{rid}.json",
                              json.dumps({"wall_s": wall, "attempts": attempt, "backend": backend}) + "\n")
                _write_atomic(result_path, json.dumps({"id": rid, "params": params, "result": metrics},
                                                      indent=1, sort_keys=True) + "\n")
                failed = out / "failed" / f"{rid}.txt"
                if failed.exists():
                    failed.unlink()
                return True
    _write_atomic(out / "failed" / f"{rid}.txt",
                  f"command: {shlex.join(cmd)}\nattempts: {retries + 1}\nerror: {err}\n")
    return False


# ------------------------------------------------------------------------------------ progress
class Progress:
    def __init__(self, total: int, done: int, quiet: bool):
        self.total, self.done0, self.quiet = total, done, quiet
        self.t0 = time.monotonic()
        self.last = 0.0

    def show(self, done: int, failed: int, force: bool = False) -> None:
        now = time.monotonic()
        tty = sys.stderr.isatty()  # a terminal: one line redrawn every second; a log: every 10 s
        if self.quiet or (not force and now - self.last < (1.0 if tty else 10.0)):
            return
        self.last = now
        new = done - self.done0
        rate = new / (now - self.t0) if now > self.t0 else 0.0
        left = self.total - done - failed
        eta = f"{left / rate:.0f} s" if rate > 0 else "?"
        lead, pad = ("\r", "   ") if tty else ("", "")
        sys.stderr.write(f"{lead}[campaign] {done}/{self.total} done, {failed} failed, "
                         f"{rate:.2f} runs/s, ETA {eta}{pad}")
        if force or not tty:
            sys.stderr.write("\n")
        sys.stderr.flush()


def count(out: Path, runs: list[dict]) -> tuple[int, int]:
    done = sum((out / "runs" / f"{r['id']}.json").exists() for r in runs)
    failed = sum((out / "failed" / f"{r['id']}.txt").exists() for r in runs)
    return done, failed


# ---------------------------------------------------------------------------------- backends
def run_local(runs: list[dict], out: Path, build: Path, workers: int, retries: int,
              quiet: bool, timeout_s: float | None) -> int:
    todo = [r for r in runs if not (out / "runs" / f"{r['id']}.json").exists()]
    for r in todo:  # a new attempt starts clean
        f = out / "failed" / f"{r['id']}.txt"
        if f.exists():
            f.unlink()
    done, _ = count(out, runs)
    prog = Progress(len(runs), done, quiet)
    failed = 0
    with cf.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(execute, r, out, retries, "local", timeout_s, build) for r in todo]
        try:
            for fut in cf.as_completed(futures):
                if fut.result():
                    done += 1
                else:
                    failed += 1
                prog.show(done, failed)
        except KeyboardInterrupt:
            for f in futures:
                f.cancel()
            raise
    prog.show(done, failed, force=True)
    return failed


def _slurm(cmd: list[str]) -> str:
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise CampaignError(f"{shlex.join(cmd)}: {p.stderr.strip() or 'exit code %d' % p.returncode}")
    return p.stdout


def run_slurm(runs: list[dict], out: Path, build: Path, chunk: int, retries: int, quiet: bool,
              sbatch_args: list[str], timeout_s: float | None, poll_s: float) -> int:
    todo = [r for r in runs if not (out / "runs" / f"{r['id']}.json").exists()]
    if not todo:
        return 0
    for r in todo:
        f = out / "failed" / f"{r['id']}.txt"
        if f.exists():
            f.unlink()
    chunks = math.ceil(len(todo) / chunk)
    _write_atomic(out / "slurm" / "todo.json", json.dumps(todo) + "\n")
    worker = [sys.executable, str(Path(__file__).resolve()), "worker", "--out", str(out),
              "--build", str(build), "--chunk-size", str(chunk), "--retries", str(retries)]
    if timeout_s:
        worker += ["--timeout", str(timeout_s)]
    script = "#!/bin/sh\nexec " + shlex.join(worker) + ' --chunk "$SLURM_ARRAY_TASK_ID"\n'
    _write_atomic(out / "slurm" / "task.sh", script)
    logs = out / "slurm" / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    cmd = ["sbatch", "--parsable", f"--array=0-{chunks - 1}", f"--job-name=tva_{out.name}",
           f"--output={logs}/task_%a.log", *sbatch_args, str(out / "slurm" / "task.sh")]
    job = _slurm(cmd).strip().split(";")[0]
    if not quiet:
        sys.stderr.write(f"[campaign] Slurm job {job}: {len(todo)} runs in {chunks} array tasks\n")
    done, failed = count(out, runs)
    prog = Progress(len(runs), done, quiet)
    try:
        while True:
            left = _slurm(["squeue", "-h", "-j", job, "-o", "%i %T"]).split("\n")
            left = [x for x in left if x.strip()]
            done, failed = count(out, runs)
            prog.show(done, failed)
            if not left:
                break
            time.sleep(poll_s)
    except KeyboardInterrupt:
        subprocess.run(["scancel", job])
        sys.stderr.write(f"\n[campaign] cancelled Slurm job {job}\n")
        raise
    # Runs that no task finished (a task killed by its time limit, a node lost): failures too.
    for r in todo:
        if not (out / "runs" / f"{r['id']}.json").exists() and not (out / "failed" / f"{r['id']}.txt").exists():
            _write_atomic(out / "failed" / f"{r['id']}.txt",
                          f"command: (Slurm job {job})\nerror: no result from its array task "
                          f"(see {logs})\n")
    done, failed = count(out, runs)
    prog.show(done, failed, force=True)
    return failed


def worker_main(a: argparse.Namespace) -> int:
    out = Path(a.out)
    todo = json.loads((out / "slurm" / "todo.json").read_text())
    part = todo[a.chunk * a.chunk_size:(a.chunk + 1) * a.chunk_size]
    bad = 0
    for r in part:
        bad += not execute(r, out, a.retries, "slurm", a.timeout, Path(a.build))
    return 1 if bad else 0


# ------------------------------------------------------------------------------------- merge
def load_results(out: Path, runs: list[dict]) -> list[dict]:
    res = []
    for r in runs:
        f = out / "runs" / f"{r['id']}.json"
        if f.exists():
            res.append(json.loads(f.read_text()))
    return res


def finished_results(campaign: Path, out: Path, profile: str = "default") -> list[dict]:
    """Every result of a campaign's runs in `profile`; MissingResults if one has none yet."""
    runs = expand(load_campaign(campaign), profile)
    res = load_results(out, runs)
    if len(res) < len(runs):
        raise MissingResults(f"{len(runs) - len(res)} of {len(runs)} runs have no result yet "
                            "(run the campaign first)")
    return res


def result_wall_s(result_file: Path) -> float | None:
    """The wall time of a result file's run (timing/<id>.json beside runs/), if it has one."""
    t = Path(result_file).resolve().parent.parent / "timing" / Path(result_file).name
    try:
        return float(json.loads(t.read_text())["wall_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def merge(out: Path, runs: list[dict]) -> dict:
    """summary.csv (one line per run: its parameters and the main metrics) and summary.json."""
    res = load_results(out, runs)
    keys = sorted({k for r in res for k in r["params"]})
    metrics = ["J1e", "J2e", "J3e", "max_abs_kappa", "max_abs_beta_deg", "spin_time_max_s",
               "completed", "yaw_stable", "aborted"]
    lines = [",".join(["id"] + keys + metrics)]
    for r in res:
        row = [r["id"]] + [str(r["params"].get(k, "")) for k in keys]
        row += [str(r["result"].get(m, "")) for m in metrics]
        lines.append(",".join(row))
    _write_atomic(out / "summary.csv", "\n".join(lines) + "\n")
    timing = [json.loads((out / "timing" / f"{r['id']}.json").read_text())["wall_s"]
              for r in res if (out / "timing" / f"{r['id']}.json").exists()]
    summary = {"runs": len(runs), "results": len(res),
               "failed": sum((out / "failed" / f"{r['id']}.txt").exists() for r in runs),
               "run_wall_s_mean": sum(timing) / len(timing) if timing else None}
    _write_atomic(out / "summary.json", json.dumps(summary, indent=1) + "\n")
    return summary


# --------------------------------------------------------------------------------------- main
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="tva_campaign.py",
        description="Runs a campaign (a TOML file of runs of the project's programs: closed loops, "
                    "link fault runs, sweep configurations, syntheses) on a local pool of workers "
                    "or as a Slurm job array; resumable; merges the results.")
    sub = ap.add_subparsers(dest="cmd", required=True, metavar="{expand,run,merge,files}")
    def common(p):
        p.add_argument("campaign", help="campaign file (TOML)")
        p.add_argument("--out", required=True, help="result folder (a shared folder for Slurm)")
    def profile(p):
        p.add_argument("--profile", default="default",
                       help="which blocks: those without a profile and those of this one (e.g. full)")
    pe = sub.add_parser("expand", help="list the runs (id and parameters) as JSON lines")
    pe.add_argument("campaign")
    profile(pe)
    pr = sub.add_parser("run", help="run what has no result yet, then merge")
    common(pr)
    profile(pr)
    pr.add_argument("--exclude", action="append", default=[], metavar="KEY=VALUE",
                    help="leave out the runs whose parameter KEY has the text VALUE (repeatable), "
                         "e.g. --exclude program=scripts/synth/yosys_synth.py")
    pr.add_argument("--backend", choices=["local", "slurm"], default="local")
    pr.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="local: worker processes")
    pr.add_argument("--chunk-size", type=int, default=8, help="slurm: runs per array task")
    pr.add_argument("--retries", type=int, default=1, help="extra attempts of a failing run")
    pr.add_argument("--timeout", type=float, default=None, help="seconds before a run counts as failed")
    pr.add_argument("--build", default=str(ROOT / "build"), help="build folder with tb/<program>")
    pr.add_argument("--sbatch-arg", action="append", default=[],
                    help="slurm: extra sbatch argument, e.g. --sbatch-arg=--partition=batch "
                         "--sbatch-arg=--account=proj --sbatch-arg=--time=00:30:00")
    pr.add_argument("--poll", type=float, default=2.0, help="slurm: seconds between squeue polls")
    pr.add_argument("--quiet", action="store_true", help="no progress line")
    pr.add_argument("--fresh", action="store_true", help="drop the results in --out and run everything")
    pm = sub.add_parser("merge", help="summary.csv and summary.json of the results so far")
    common(pm)
    profile(pm)
    pf = sub.add_parser("files", help="the result files of the runs, one path per line "
                                      "(--where key=value selects runs by a parameter)")
    common(pf)
    profile(pf)
    pf.add_argument("--where", action="append", default=[], metavar="KEY=VALUE",
                    help="keep runs whose parameter KEY has the text VALUE (repeatable)")
    pf.add_argument("--exclude", action="append", default=[], metavar="KEY=VALUE",
                    help="leave out runs whose parameter KEY has the text VALUE (repeatable)")
    pw = sub.add_parser("worker", help=argparse.SUPPRESS)
    pw.add_argument("--out", required=True)
    pw.add_argument("--build", required=True)
    pw.add_argument("--chunk", type=int, required=True)
    pw.add_argument("--chunk-size", type=int, required=True)
    pw.add_argument("--retries", type=int, default=1)
    pw.add_argument("--timeout", type=float, default=None)
    a = ap.parse_args(argv)
    try:
        if a.cmd == "worker":
            return worker_main(a)
        campaign = load_campaign(Path(a.campaign))
        runs = expand(campaign, a.profile)
        def pairs(opts, name):
            out = []
            for w in opts:
                if "=" not in w:
                    raise CampaignError(f"{name} {w}: expected KEY=VALUE")
                out.append(tuple(w.split("=", 1)))
            return out
        drop = pairs(getattr(a, "exclude", []), "--exclude")
        runs = [r for r in runs if not any(str(r["params"].get(k)) == v for k, v in drop)]
        if not runs:
            raise CampaignError("every run is excluded")
        if a.cmd == "expand":
            for r in runs:
                print(json.dumps(r, sort_keys=True))
            return 0
        out = Path(a.out).resolve()
        out.mkdir(parents=True, exist_ok=True)
        if a.cmd == "merge":
            print(json.dumps(merge(out, runs)))
            return 0
        if a.cmd == "files":
            want = pairs(a.where, "--where")
            for r in runs:
                f = out / "runs" / f"{r['id']}.json"
                if f.exists() and all(str(r["params"].get(k)) == v for k, v in want):
                    print(f)
            return 0
        build = Path(a.build).resolve()
        default = campaign.get("campaign", {}).get("program", "tva_sim")
        for r in runs:
            r["program"] = str(program_of(r, default, build))
        for r in runs:  # placeholders checked before any run starts
            try:
                command_of(r["params"], Path(r["program"]), Path("x"),
                           {"build": "", "src": "", "run_dir": ""})
            except (KeyError, ValueError, IndexError) as e:
                raise CampaignError(f"run {r['id']}: bad placeholder in its parameters ({e}); "
                                    "known: {build}, {src}, {run_dir}") from None
        programs = sorted({r["program"] for r in runs})
        for prog in map(Path, programs):
            if prog.suffix == ".py" and not prog.is_file():
                raise CampaignError(f"no script {prog}")
            if prog.suffix != ".py" and not os.access(prog, os.X_OK):
                raise CampaignError(f"no program {prog} (build the project first, or pass --build)")
        # Results are resumed only from the same build of the programs: a hash of them is kept
        # beside the results (other inputs, such as the RTL a synthesis reads, are not in it: after
        # changing those, run with --fresh).
        h = hashlib.sha1()
        for prog in programs:
            h.update(Path(prog).read_bytes())
        digest = h.hexdigest()
        stamp = out / "program.sha1"
        if a.fresh:
            for sub in ("runs", "timing", "failed", "slurm", "work"):
                shutil.rmtree(out / sub, ignore_errors=True)
        elif stamp.exists() and stamp.read_text().strip() != digest and any((out / "runs").glob("*.json")):
            raise CampaignError(f"the results in {out} come from another build of "
                                f"{', '.join(Path(p).name for p in programs)}; pass --fresh to start over")
        _write_atomic(stamp, digest + "\n")
        if a.workers < 1 or a.chunk_size < 1 or a.retries < 0:
            raise CampaignError("--workers and --chunk-size must be >= 1, --retries >= 0")
        if a.backend == "local":
            failed = run_local(runs, out, build, a.workers, a.retries, a.quiet, a.timeout)
        else:
            failed = run_slurm(runs, out, build, a.chunk_size, a.retries, a.quiet, a.sbatch_arg,
                               a.timeout, a.poll)
        summary = merge(out, runs)
        if failed:
            sys.stderr.write(f"tva_campaign: {failed} runs failed (see {out / 'failed'}); run again "
                             "to retry them\n")
            return 1
        if not a.quiet:
            sys.stderr.write(f"tva_campaign: {summary['results']} of {summary['runs']} runs done in {out}\n")
        return 0
    except CampaignError as e:
        sys.stderr.write(f"tva_campaign: {e}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("tva_campaign: interrupted; run again to resume\n")
        return 130


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    sys.exit(main())
