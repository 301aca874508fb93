#!/usr/bin/env bash
# The main job: set-up, build, both scenarios with every allocator (the RTL top in the loop,
# and the board over the virtual serial link), the allocator-quality evaluation, the solve-time
# and RTL benchmarks, the link fault campaign (TVA_LINK_FAULTS=0 skips it), and the report
# under build/report/ (report.md, report.json, bench_*.json, PNG plots), the Yosys synthesis
# table (about 5 minutes, in the background; TVA_SYNTH=0 leaves it out) and the comparison with
# the paper, then the word-length sweep of the fixed-point allocator (a few minutes; TVA_SWEEP=0
# leaves it out), and the paper's Table 2 as a campaign of 404 closed-loop runs over 50 random
# weight sets (scripts/campaign/table2.toml, about 3 minutes on 2 cores; TVA_TABLE2=0 leaves it
# out), the robustness map, 567 runs (robustness.toml, about 2 minutes; TVA_ROBUSTNESS=0), and
# the campaign runner's throughput, local and on a one-node Slurm cluster (under a minute;
# TVA_CAMPAIGN_BENCH=0).
# TVA_QUARTUS_PROJECT=<dir> adds a compiled Quartus project's figures.
#   scripts/run.sh [--help] [extra arguments passed to tva_report]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
case "${1:-}" in -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
source "$ROOT/scripts/common.sh"

bash "$ROOT/scripts/setup.sh"
mkdir -p "$ROOT/build"
tva_build "$ROOT/build"
OUT="$ROOT/build/report"
GEN="$ROOT/build/rtl/generated"
mkdir -p "$OUT"
# Synthesis of the board top with Yosys (one process, in the background while the closed loops
# run); its table goes into the report at the end.
SYNTH_PID=
if [ "${TVA_SYNTH:-1}" != 0 ]; then
  /usr/bin/python3 "$ROOT/scripts/synth/yosys_synth.py" --sources "$GEN/tva_board_sources.txt" \
    --gen "$GEN" --out "$OUT/synthesis.json" --work "$ROOT/build/synth" 2> "$OUT/synthesis.log" &
  SYNTH_PID=$!
  echo "Yosys synthesis running in the background (log: $OUT/synthesis.log)" >&2
fi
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
# The fault campaign on the board top (1e6 random bytes, 1e5 corrupted frames in two halves), a
# campaign of three runs on the local pool (scripts/campaign/link_faults.toml);
# TVA_LINK_FAULTS=0 leaves it out.
if [ "${TVA_LINK_FAULTS:-1}" != 0 ]; then
  echo "link fault campaign running (three runs, about 6 minutes on 2 cores)" >&2
  FAIL=0
  /usr/bin/python3 "$ROOT/scripts/campaign/tva_campaign.py" run "$ROOT/scripts/campaign/link_faults.toml" \
    --out "$OUT/link_faults" --build "$ROOT/build" --fresh --retries 0 || FAIL=1
  /usr/bin/python3 "$ROOT/scripts/merge_link_faults.py" --report "$OUT" "$OUT"/link_faults/runs/*.json || FAIL=1
  [ "$FAIL" = 0 ] || echo "run.sh: the link fault campaign FAILED (report.json link_faults)" >&2
fi
# The synthesis table, the Quartus figures if a compiled project is given, and the comparison
# with the paper's Table 3.
MERGE_ARGS=(--report "$OUT" --target "$GEN/tva_target.json")
if [ -n "$SYNTH_PID" ]; then
  if wait "$SYNTH_PID"; then
    MERGE_ARGS+=(--synth "$OUT/synthesis.json")
  else
    echo "run.sh: the Yosys synthesis FAILED (see $OUT/synthesis.log)" >&2
  fi
fi
if [ -n "${TVA_QUARTUS_PROJECT:-}" ]; then
  /usr/bin/python3 "$ROOT/scripts/quartus/quartus_report.py" --project "$TVA_QUARTUS_PROJECT" \
    --json "$OUT/quartus.json" && MERGE_ARGS+=(--quartus "$OUT/quartus.json")
fi
/usr/bin/python3 "$ROOT/scripts/synth/merge_synth.py" "${MERGE_ARGS[@]}"
/usr/bin/python3 "$ROOT/scripts/plot_report.py" --report "$OUT"
/usr/bin/python3 "$ROOT/scripts/plot_compare.py" --report "$OUT"
if [ "${TVA_SWEEP:-1}" != 0 ]; then
  "$ROOT/build/hls/alloc/tools/tva_wordlength_sweep" --out "$OUT/sweep"
  /usr/bin/python3 "$ROOT/hls/alloc/tools/plot_sweep.py" --dir "$OUT/sweep"
  /usr/bin/python3 "$ROOT/scripts/merge_sweep.py" --report "$OUT"
fi
if [ "${TVA_TABLE2:-1}" != 0 ]; then
  /usr/bin/python3 "$ROOT/scripts/campaign/tva_campaign.py" run "$ROOT/scripts/campaign/table2.toml" \
    --out "$OUT/table2" --build "$ROOT/build" --fresh
  /usr/bin/python3 "$ROOT/scripts/campaign/table2.py" "$ROOT/scripts/campaign/table2.toml" \
    --out "$OUT/table2" --report "$OUT"
fi
if [ "${TVA_ROBUSTNESS:-1}" != 0 ]; then
  /usr/bin/python3 "$ROOT/scripts/campaign/tva_campaign.py" run "$ROOT/scripts/campaign/robustness.toml" \
    --out "$OUT/robustness" --build "$ROOT/build" --fresh
  /usr/bin/python3 "$ROOT/scripts/campaign/robustness.py" "$ROOT/scripts/campaign/robustness.toml" \
    --out "$OUT/robustness" --report "$OUT"
fi
if [ "${TVA_CAMPAIGN_BENCH:-1}" != 0 ]; then
  /usr/bin/python3 "$ROOT/scripts/campaign/bench_campaign.py" --build "$ROOT/build" \
    --work "$ROOT/build/campaigns/bench" --report "$OUT" > /dev/null
fi
echo "report: $OUT/report.md"
