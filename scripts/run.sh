#!/usr/bin/env bash
# The main job: set-up, build, both scenarios with every allocator (the RTL top in the loop
# too), the allocator-quality evaluation, the solve-time and RTL benchmarks, and the report
# under build/report/ (report.md, report.json, bench_*.json, PNG plots), then the word-length
# sweep of the fixed-point allocator (a few minutes; TVA_SWEEP=0 leaves it out).
#   scripts/run.sh [--help] [extra arguments passed to tva_report]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
case "${1:-}" in -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
source "$ROOT/scripts/common.sh"

bash "$ROOT/scripts/setup.sh"
mkdir -p "$ROOT/build"
tva_build "$ROOT/build"
OUT="$ROOT/build/report"
mkdir -p "$OUT"
"$ROOT/build/tb/tva_report" --out "$OUT" "$@"
# Solve time of every allocator on the requests of the mu = 0.3 closed loop (printed, and kept
# as JSON beside the report; timings are never asserted anywhere).
"$ROOT/build/tb/bench/tva_bench_alloc" \
  --requests="$OUT/requests_dlc_mu0.3_60kmh_mpc_golden.csv" --benchmark_min_time=0.5 \
  --benchmark_out="$OUT/bench_alloc.json" --benchmark_out_format=json
/usr/bin/python3 "$ROOT/scripts/merge_bench.py" --report "$OUT"
# RTL cycles per solve against the model and the paper, and Verilator's speed.
"$ROOT/build/tb/bench/tva_bench_rtl" --json "$OUT/bench_rtl.json"
/usr/bin/python3 "$ROOT/scripts/merge_rtl_bench.py" --report "$OUT"
/usr/bin/python3 "$ROOT/scripts/plot_report.py" --report "$OUT"
if [ "${TVA_SWEEP:-1}" != 0 ]; then
  "$ROOT/build/hls/alloc/tools/tva_wordlength_sweep" --out "$OUT/sweep"
  /usr/bin/python3 "$ROOT/hls/alloc/tools/plot_sweep.py" --dir "$OUT/sweep"
  /usr/bin/python3 "$ROOT/scripts/merge_sweep.py" --report "$OUT"
fi
echo "report: $OUT/report.md"
