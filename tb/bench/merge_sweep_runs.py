#!/usr/bin/env python3
"""Writes sweep.csv and sweep.md of word-length sweep runs measured apart (one configuration per
run: tva_wordlength_sweep --slip-frac N --coef-width M --json FILE).

A RUN is a result file of the campaign runner (scripts/campaign/tva_campaign.py: {"id", "params",
"result"}, the result being the program's --json output less its wall time), the program's --json
output itself, or a folder: its *.json files, where runs of other programs (params.program naming
another program) are left out. Every run must measure the same requests (same "source" and
"requests").

This script only reads and checks the files: it collects their rows into one CSV of full-precision
numbers and hands it to `tva_wordlength_sweep --merge-csv`, which orders the rows as the sweep,
names the missing configurations on stderr and writes the table with the code of a full run.

Usage: merge_sweep_runs.py [--program PATH] --out DIR RUN [RUN ...]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts" / "campaign"))
from tva_campaign import result_wall_s  # noqa: E402
PROGRAM = "tva_wordlength_sweep"
# The columns of sweep.csv, as the rows of --json name them.
INT_KEYS = ["slip_frac_bits", "coef_width", "requests"]
BOOL_KEYS = ["chosen", "meets_targets", "meets_with_margin"]
NUM_KEYS = ["gap_median_pct", "gap_p99_pct", "gap_max_pct", "gap_min_pct", "max_sum_error_nm",
            "target_median_pct", "target_p99_pct", "margin"]
# The seconds column: a row's "wall_s" (the program's --json output); the campaign runner keeps
# times out of its result files, so there it is the run's wall time from timing/<id>.json beside
# runs/ (the whole process, when the run has one row), else empty.
COLUMNS = ["slip_frac_bits", "coef_width", "chosen", "requests", "gap_median_pct", "gap_p99_pct",
           "gap_max_pct", "gap_min_pct", "max_sum_error_nm", "meets_targets", "meets_with_margin",
           "seconds", "target_median_pct", "target_p99_pct", "margin"]


class MergeError(Exception):
    pass


def run_files(paths):
    """(file, explicit) for every RUN; explicit is False for the files found in a folder."""
    out = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.glob("*.json"))
            if not found:
                raise MergeError(f"{p}: no *.json files")
            out += [(f, False) for f in found]
        else:
            out.append((p, True))
    return out


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def read_run(path, explicit):
    """The result of one file ({"rows", "source", "requests"}); None for another program's run."""
    try:
        data = json.loads(path.read_text())
    except OSError as e:
        raise MergeError(f"{path}: {e.strerror}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise MergeError(f"{path}: not JSON ({e})") from None
    if not isinstance(data, dict):
        raise MergeError(f"{path}: not a JSON object")
    if "result" in data or "params" in data:
        params, result = data.get("params"), data.get("result")
        if not isinstance(params, dict) or not isinstance(result, dict):
            raise MergeError(f"{path}: a runner's result file needs the objects 'params' and "
                             f"'result'")
        program = params.get("program")
        if isinstance(program, str) and Path(program).name != PROGRAM and not explicit:
            return None
    else:
        result = data
    rows = result.get("rows")
    if not isinstance(rows, list) or not rows:
        raise MergeError(f"{path}: no 'rows' (a list of sweep rows) in the result")
    if not isinstance(result.get("source"), str):
        raise MergeError(f"{path}: no 'source' (a string) in the result")
    if not is_number(result.get("requests")):
        raise MergeError(f"{path}: no 'requests' (a number) in the result")
    for i, r in enumerate(rows):
        where = f"{path}: rows[{i}]"
        if not isinstance(r, dict):
            raise MergeError(f"{where}: not an object")
        for k in INT_KEYS:
            if not is_number(r.get(k)) or r[k] != int(r[k]):
                raise MergeError(f"{where}: '{k}' missing or not an integer")
        for k in BOOL_KEYS:
            if not isinstance(r.get(k), bool):
                raise MergeError(f"{where}: '{k}' missing or not true/false")
        for k in NUM_KEYS:
            if not is_number(r.get(k)):
                raise MergeError(f"{where}: '{k}' missing or not a number")
        if "wall_s" in r and not is_number(r["wall_s"]):
            raise MergeError(f"{where}: 'wall_s' is not a number")
    if "params" in data and len(rows) == 1 and "wall_s" not in rows[0]:
        w = result_wall_s(path)
        if w is not None:
            rows[0]["wall_s"] = w
    return result


def cell(v):
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v)  # the shortest text that reads back to the same double
    return str(v)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="RUN",
                    help="a runner's result file, a --json output, or a folder of them (*.json)")
    ap.add_argument("--out", required=True, metavar="DIR",
                    help="folder of sweep.csv and sweep.md (created if missing)")
    ap.add_argument("--program", metavar="PATH",
                    default=str(ROOT / "build" / "tb" / "bench" / PROGRAM),
                    help="tva_wordlength_sweep (default: build/tb/bench/tva_wordlength_sweep of "
                         "the source tree)")
    ap.add_argument("--quiet", action="store_true", help="no summary line on stderr")
    a = ap.parse_args(argv)
    try:
        rows, source, first = [], None, None
        seen = {}
        for path, explicit in run_files(a.runs):
            result = read_run(path, explicit)
            if result is None:
                continue
            if source is None:
                source, first = (result["source"], result["requests"]), path
            elif (result["source"], result["requests"]) != source:
                raise MergeError(f"{path}: requests {result['requests']} ({result['source']}), "
                                 f"but {first} has {source[1]} ({source[0]}); one table is of "
                                 f"one request set")
            for r in result["rows"]:
                pair = (int(r["slip_frac_bits"]), int(r["coef_width"]))
                if pair in seen:
                    raise MergeError(f"{path}: slip_frac {pair[0]} coef_width {pair[1]} is also "
                                     f"in {seen[pair]}")
                seen[pair] = path
                rows.append(r)
        if not rows:
            raise MergeError("no runs of " + PROGRAM + " among " + ", ".join(a.runs))
        if not os.access(a.program, os.X_OK):
            raise MergeError(f"{a.program}: no such program (build the target {PROGRAM} or give "
                             f"--program)")
        with tempfile.TemporaryDirectory() as tmp:
            csv_path = Path(tmp) / "rows.csv"
            for r in rows:
                r["seconds"] = r.get("wall_s", "")
            lines = [",".join(COLUMNS)] + [",".join(cell(r[k]) for k in COLUMNS) for r in rows]
            csv_path.write_text("\n".join(lines) + "\n")
            cmd = [a.program, "--merge-csv", str(csv_path), "--source", source[0], "--out", a.out]
            if a.quiet:
                cmd.append("--quiet")
            return subprocess.run(cmd).returncode
    except MergeError as e:
        print(f"merge_sweep_runs.py: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
