#!/usr/bin/env bash
# The main job: set-up, build, every scenario with every allocator (the RTL top in the loop, and
# the board over the virtual serial link), the allocator-quality evaluation, the solve-time and
# RTL benchmarks, and the report under build/report/ (report.md, report.json, PNG plots). Then
# the long runs, as campaigns on the local pool (scripts/campaign, build/report/<campaign>/):
#   main_job.toml     the Yosys synthesis of the board, the design space (four other swarms
#                     synthesised, five swarms' PSO gap), the link fault campaign (three runs)
#                     and the word-length sweep (13 runs); TVA_SYNTH=0 (synthesis and design
#                     space), TVA_LINK_FAULTS=0, TVA_SWEEP=0 leave a part out
#   table2.toml       the paper's Table 2 over 50 random weight sets, on dlc_mu0.3_60kmh and the
#                     critical traction scenario (202 closed-loop runs); TVA_TABLE2=0 leaves it out
#   robustness.toml   the robustness map, 567 runs; TVA_ROBUSTNESS=0
#   bench.toml        the runner's throughput, local and on a one-node Slurm cluster;
#                     TVA_CAMPAIGN_BENCH=0
# --full (or TVA_FULL=1) runs the campaigns' full profiles: Table 2 on all four double lane
# changes (404 runs) and the synthesis of four word-length variants (about 1.5 minutes each).
# TVA_QUARTUS_PROJECT=<dir> adds a compiled Quartus project's figures. TVA_AC_TYPES_DIR=<ac_types
# include folder> also builds the fixed-point C++ against the real ac_types (build/ac_types) and
# adds report.json "ac_types": both implementations' results compared, and their C-simulation
# speed side by side. A complete default or --full run rewrites README.md's results block from
# the report (scripts/readme_results.py); a run that leaves a part out does not touch it.
# --quick: a first look in about 1.5 minutes after the build: every scenario with none, sca,
# mpc_golden and mpc_csim, the RTL top in the loop, a 600-request sample of the PSO's gap, the
# report and its plots; no exact optimum, serial link, benchmarks, synthesis or campaigns.
#   scripts/run.sh [--help] [--full | --quick] [extra arguments passed to tva_report]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
case "${1:-}" in -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
PROFILE=default
QUICK=0
if [ "${1:-}" = --full ]; then PROFILE=full; shift; fi
if [ "${1:-}" = --quick ]; then QUICK=1; shift; fi
[ "${TVA_FULL:-0}" = 0 ] || PROFILE=full
source "$ROOT/scripts/common.sh"

bash "$ROOT/scripts/setup.sh"
mkdir -p "$ROOT/build"
tva_build "$ROOT/build"
OUT="$ROOT/build/report"
GEN="$ROOT/build/rtl/generated"
mkdir -p "$OUT"
plots() {
  /usr/bin/python3 "$ROOT/scripts/plot_report.py" --report "$OUT"
  /usr/bin/python3 "$ROOT/scripts/plot_compare.py" --report "$OUT"
}
if [ "$QUICK" = 1 ]; then
  "$ROOT/build/tb/tva_report" --out "$OUT" --no-exact --no-link --quality-instances 600 "$@"
  plots
  echo "report (quick: README.md's results block left as it is): $OUT/report.md"
  exit 0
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
CAMPAIGN=(/usr/bin/python3 "$ROOT/scripts/campaign/tva_campaign.py")
# The long runs on one pool: the synthesis, the link fault campaign, the sweep.
MAIN_JOB=("$ROOT/scripts/campaign/main_job.toml" --out "$OUT/main_job" --profile "$PROFILE")
EXCLUDE=()
[ "${TVA_SYNTH:-1}" != 0 ] || EXCLUDE+=(--exclude program=scripts/synth/yosys_synth.py
                                         --exclude program=scripts/synth/synth_variant.py
                                         --exclude program=bench/tva_alloc_quality)
[ "${TVA_LINK_FAULTS:-1}" != 0 ] || EXCLUDE+=(--exclude program=bench/tva_link_faults)
[ "${TVA_SWEEP:-1}" != 0 ] || EXCLUDE+=(--exclude program=bench/tva_wordlength_sweep)
if [ "${TVA_SYNTH:-1}${TVA_LINK_FAULTS:-1}${TVA_SWEEP:-1}" != 000 ]; then
  echo "the main job's long runs (synthesis, link faults, sweep) on the local pool" >&2
  "${CAMPAIGN[@]}" run "${MAIN_JOB[@]}" "${EXCLUDE[@]}" --build "$ROOT/build" --fresh --retries 0 \
    || echo "run.sh: some of the main job's long runs FAILED (see $OUT/main_job/failed)" >&2
fi
results() { "${CAMPAIGN[@]}" files "${MAIN_JOB[@]}" --where "program=$1"; }
if [ "${TVA_LINK_FAULTS:-1}" != 0 ]; then
  mapfile -t FILES < <(results bench/tva_link_faults)
  /usr/bin/python3 "$ROOT/scripts/merge_link_faults.py" --report "$OUT" "${FILES[@]}" \
    || echo "run.sh: the link fault campaign FAILED (report.json link_faults)" >&2
fi
# The synthesis table, the Quartus figures if a compiled project is given, and the comparison
# with the paper's Table 3; then the design space (the variants' synthesis and PSO gap).
MERGE_ARGS=(--report "$OUT" --target "$GEN/tva_target.json")
SPACE_ARGS=(--report "$OUT" --target "$GEN/tva_target.json")
if [ "${TVA_SYNTH:-1}" != 0 ]; then
  mapfile -t FILES < <(results scripts/synth/yosys_synth.py)
  if [ ${#FILES[@]} = 1 ]; then
    MERGE_ARGS+=(--synth "${FILES[0]}")
    SPACE_ARGS+=(--synth "${FILES[0]}")
  else
    echo "run.sh: the Yosys synthesis FAILED (see $OUT/main_job/failed)" >&2
  fi
  mapfile -t FILES < <(results scripts/synth/synth_variant.py)
  for f in "${FILES[@]}"; do SPACE_ARGS+=(--variant "$f"); done
  mapfile -t FILES < <(results bench/tva_alloc_quality)
  for f in "${FILES[@]}"; do SPACE_ARGS+=(--quality "$f"); done
fi
if [ -n "${TVA_QUARTUS_PROJECT:-}" ]; then
  /usr/bin/python3 "$ROOT/scripts/quartus/quartus_report.py" --project "$TVA_QUARTUS_PROJECT" \
    --json "$OUT/quartus.json" && MERGE_ARGS+=(--quartus "$OUT/quartus.json")
fi
/usr/bin/python3 "$ROOT/scripts/synth/merge_synth.py" "${MERGE_ARGS[@]}"
[ "${TVA_SYNTH:-1}" = 0 ] || /usr/bin/python3 "$ROOT/scripts/synth/merge_design_space.py" "${SPACE_ARGS[@]}"
plots
if [ "${TVA_SWEEP:-1}" != 0 ]; then
  mapfile -t FILES < <(results bench/tva_wordlength_sweep)
  /usr/bin/python3 "$ROOT/tb/bench/merge_sweep_runs.py" --program "$ROOT/build/tb/bench/tva_wordlength_sweep" \
    --out "$OUT/sweep" "${FILES[@]}"
  /usr/bin/python3 "$ROOT/tb/bench/plot_sweep.py" --dir "$OUT/sweep"
  /usr/bin/python3 "$ROOT/scripts/merge_sweep.py" --report "$OUT"
fi
if [ "${TVA_TABLE2:-1}" != 0 ]; then
  "${CAMPAIGN[@]}" run "$ROOT/scripts/campaign/table2.toml" --profile "$PROFILE" \
    --out "$OUT/table2" --build "$ROOT/build" --fresh
  /usr/bin/python3 "$ROOT/scripts/campaign/table2.py" "$ROOT/scripts/campaign/table2.toml" \
    --profile "$PROFILE" --out "$OUT/table2" --report "$OUT"
fi
if [ "${TVA_ROBUSTNESS:-1}" != 0 ]; then
  "${CAMPAIGN[@]}" run "$ROOT/scripts/campaign/robustness.toml" \
    --out "$OUT/robustness" --build "$ROOT/build" --fresh
  /usr/bin/python3 "$ROOT/scripts/campaign/robustness.py" "$ROOT/scripts/campaign/robustness.toml" \
    --out "$OUT/robustness" --report "$OUT"
fi
if [ "${TVA_CAMPAIGN_BENCH:-1}" != 0 ]; then
  /usr/bin/python3 "$ROOT/scripts/campaign/bench_campaign.py" --build "$ROOT/build" \
    --work "$ROOT/build/campaigns/bench" --report "$OUT" > /dev/null
fi
if [ -n "${TVA_AC_TYPES_DIR:-}" ]; then
  # The same C++ against the real ac_types: the comparison dumps run one after the other (-j 1),
  # so that their times per solve are measured side by side on an otherwise idle pool.
  tva_build_ac_types || exit 2
  (cd "$ROOT/build/ac_types" && ctest -j 1 -R '^ac_compare' --output-on-failure) \
    || echo "run.sh: the two ac type implementations DIFFER (build/ac_types, ctest -R ac_compare)" >&2
  /usr/bin/python3 "$ROOT/scripts/merge_ac_types.py" --report "$OUT" \
    --dumps "$ROOT/build/ac_types/tests/ac_compare" || true
fi
# README.md's results block, from a complete run only (a partial one would drop its rows).
if [ "${TVA_SYNTH:-1}${TVA_LINK_FAULTS:-1}${TVA_SWEEP:-1}${TVA_TABLE2:-1}${TVA_ROBUSTNESS:-1}" = 11111 ] && [ $# = 0 ]; then
  /usr/bin/python3 "$ROOT/scripts/readme_results.py" --report "$OUT" --target "$GEN/tva_target.json" \
    --readme "$ROOT/README.md" --write
else
  echo "run.sh: a part was left out or tva_report was given arguments: README.md's results block left as it is" >&2
fi
echo "report: $OUT/report.md"
