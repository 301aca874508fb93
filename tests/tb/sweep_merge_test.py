#!/usr/bin/env python3
"""tva_wordlength_sweep one configuration at a time and the merge of the runs, end to end:

- 150 requests recorded with tva_sim (dlc_mu0.3_60kmh_traction, sca, 1.5 s);
- slip_frac 18 / coef_width 18 and 16 / 18 each in a process of its own (--slip-frac
  --coef-width --json): one row each, the --json rows equal to the CSV row;
- their --json outputs as result files of the campaign runner ({"id", "params", "result"} less
  wall_s), in a folder with another program's run, merged by tb/bench/merge_sweep_runs.py: the
  merged sweep.csv holds the two rows in the sweep's order (16 before 18), each equal to its
  single run's row, the missing configurations are named on stderr and in sweep.md;
- --list names the sweep's 13 pairs; a pair outside the sweep and a malformed result file are
  errors naming the pairs / the file.

Usage: sweep_merge_test.py --build DIR --src DIR
"""
import argparse
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path


class Fail(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Fail(what)


def run(cmd, expect_ok=True):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=120)
    if expect_ok and p.returncode != 0:
        raise Fail(f"{' '.join(map(str, cmd))} exited with {p.returncode}:\n{p.stderr}")
    return p


def csv_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", required=True, type=Path)
    ap.add_argument("--src", required=True, type=Path)
    a = ap.parse_args()
    sweep = a.build / "tb" / "bench" / "tva_wordlength_sweep"
    merge = a.src / "tb" / "bench" / "merge_sweep_runs.py"
    with tempfile.TemporaryDirectory() as tmp:
        w = Path(tmp)
        req = w / "requests.csv"
        run([a.build / "tb" / "tva_sim", "--scenario", "dlc_mu0.3_60kmh_traction",
             "--allocator", "sca", "--duration", "1.5", "--requests", req, "--quiet"])
        n_req = len(req.read_text().splitlines()) - 1
        check(n_req >= 100, f"tva_sim recorded {n_req} requests, expected >= 100")

        listed = run([sweep, "--list"]).stdout.split("\n")
        check(listed[0] == "10 18" and "18 18" in listed and len([x for x in listed if x]) == 13,
              f"--list: {listed}")

        runs = w / "runs"
        runs.mkdir()
        single = {}
        for s, c in [(18, 18), (16, 18)]:
            out, js = w / f"out_{s}_{c}", w / f"run_{s}_{c}.json"
            run([sweep, "--requests", req, "--slip-frac", s, "--coef-width", c, "--json", js,
                 "--out", out, "--quiet"])
            rows = csv_rows(out / "sweep.csv")
            check(len(rows) == 1, f"{out}/sweep.csv: {len(rows)} rows, expected 1")
            r = rows[0]
            check((int(r["slip_frac_bits"]), int(r["coef_width"])) == (s, c),
                  f"{out}/sweep.csv: row of {r['slip_frac_bits']}/{r['coef_width']}, "
                  f"expected {s}/{c}")
            check(r["chosen"] == ("1" if (s, c) == (18, 18) else "0"),
                  f"{out}: chosen {r['chosen']}")
            check(int(r["requests"]) == n_req, f"{out}: {r['requests']} requests, expected {n_req}")
            result = json.loads(js.read_text())
            check("wall_s" in result, f"{js}: no wall_s")
            del result["wall_s"]
            check(result["requests"] == n_req and len(result["rows"]) == 1, f"{js}: {result}")
            jr = result["rows"][0]
            check(f"{jr['gap_p99_pct']:.6g}" == r["gap_p99_pct"] and
                  f"{jr['gap_median_pct']:.6g}" == r["gap_median_pct"],
                  f"{js}: gaps {jr['gap_median_pct']}, {jr['gap_p99_pct']} against the CSV's "
                  f"{r['gap_median_pct']}, {r['gap_p99_pct']}")
            single[(s, c)] = r
            (runs / f"id{s}_{c}.json").write_text(json.dumps({
                "id": f"id{s}_{c}",
                "params": {"program": "bench/tva_wordlength_sweep", "requests": str(req),
                           "slip_frac": s, "coef_width": c},
                "result": result}))
        (runs / "other.json").write_text(json.dumps(
            {"id": "other", "params": {"program": "bench/tva_link_faults"},
             "result": {"passed": True}}))

        merged = w / "merged"
        p = run([sys.executable, merge, "--program", sweep, "--out", merged, runs])
        rows = csv_rows(merged / "sweep.csv")
        pairs = [(int(r["slip_frac_bits"]), int(r["coef_width"])) for r in rows]
        check(pairs == [(16, 18), (18, 18)],
              f"merged sweep.csv rows {pairs}, expected [(16, 18), (18, 18)]")
        for r in rows:
            key = (int(r["slip_frac_bits"]), int(r["coef_width"]))
            check(r == single[key], f"merged row {r} differs from the single run's {single[key]}")
        check("missing" in p.stderr and "10/18" in p.stderr and "20/10" in p.stderr
              and "16/18," not in p.stderr,
              f"merge stderr does not name the missing pairs:\n{p.stderr}")
        md = (merged / "sweep.md").read_text()
        check(f"Requests: {n_req} ({req})" in md, "merged sweep.md: no requests line")
        check("| 18 (chosen) | 18 |" in md and "| 16 | 18 |" in md,
              "merged sweep.md: rows missing")
        check("Not measured (slip_frac/coef_width): 10/18" in md,
              "merged sweep.md: no missing note")
        check("Chosen configuration (FxConfig): slip_frac 18, coef_width 18" in md,
              "merged sweep.md: no chosen configuration sentence")

        p = run([sweep, "--requests", req, "--slip-frac", 15, "--coef-width", 18, "--quiet"],
                expect_ok=False)
        check(p.returncode != 0 and "10/18" in p.stderr and "20/10" in p.stderr,
              f"a pair outside the sweep: exit {p.returncode}, stderr:\n{p.stderr}")
        bad = runs / "bad.json"
        bad.write_text('{"id": "bad", "params": {}, "result": {"rows": [')
        p = run([sys.executable, merge, "--program", sweep, "--out", w / "bad", runs],
                expect_ok=False)
        check(p.returncode != 0 and str(bad) in p.stderr,
              f"a malformed result file: exit {p.returncode}, stderr:\n{p.stderr}")
    print("sweep_merge_test: one configuration per process, the merge and its errors as expected")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (Fail, subprocess.TimeoutExpired, OSError, KeyError, ValueError) as e:
        print(f"sweep_merge_test: FAILED: {e}", file=sys.stderr)
        sys.exit(1)
