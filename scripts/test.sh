#!/usr/bin/env bash
# Set-up, build, and the whole test suite through ctest: a Release build runs every test, then
# an AddressSanitizer + UndefinedBehaviorSanitizer build runs the C++ again (without the RTL's
# Verilator models, and without the long 10,000-request fixed-point comparison). With
# TVA_AC_TYPES_DIR=<ac_types include folder> (Catapult's, or the hlslibs release) the fixed-point
# C++ is also built against the real ac_types and its suites run (ctest label ac_types).
#   scripts/test.sh [--help] [--no-sanitize] [extra ctest arguments]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SANITIZE=1
ARGS=()
for a in "$@"; do
  case "$a" in
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --no-sanitize) SANITIZE=0 ;;
    *) ARGS+=("$a") ;;
  esac
done
source "$ROOT/scripts/common.sh"
JOBS=$(nproc 2>/dev/null || echo 2)

bash "$ROOT/scripts/setup.sh"
mkdir -p "$ROOT/build"
tva_build "$ROOT/build"
(cd "$ROOT/build" && ctest --output-on-failure -j "$JOBS" "${ARGS[@]}")

# The fixed-point C++ against the real ac_types headers, in a tree of its own (no RTL, no
# programs): the suites labelled ac_types, and the comparison of both type implementations
# (tests/ac_compare: 40,000 responses, three closed loops, random operations).
if [ -n "${TVA_AC_TYPES_DIR:-}" ]; then
  tva_build_ac_types || exit 2
  (cd "$ROOT/build/ac_types" && ctest --output-on-failure -j "$JOBS" -L ac_types "${ARGS[@]}")
else
  echo "test.sh: the ac_types leg is not run: TVA_AC_TYPES_DIR is not set (the include folder of" \
       "the real ac_types headers, e.g. Catapult's \$MGC_HOME/shared/include)" >&2
fi

if [ "$SANITIZE" = 1 ]; then
  # The Verilator models (generated C++ of the RTL, checked bit for bit in the Release pass) are
  # left out of this configuration: under the sanitizers they would double the suite's time
  # without covering project code. The 10,000-request fixed-point comparison runs in the Release
  # pass only: under the sanitizers it alone takes minutes, and the same code paths run in the
  # other hls_alloc tests. The programs are not built here (TVA_BUILD_TOOLS=OFF): no test of this
  # pass runs them; the libFuzzer target has its own sanitizers (clang) and runs in the Release
  # pass. The ac types' own suites (tests/hls) and the checks of the vendor scripts, the synthesis
  # table and the plots are Release-only too (tests/CMakeLists.txt).
  tva_build "$ROOT/build/sanitize" -DTVA_SANITIZE=ON -DTVA_BUILD_RTL=OFF -DTVA_BUILD_TOOLS=OFF
  (cd "$ROOT/build/sanitize" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$JOBS" -LE slow -E '^(FxPso\.CostGapToGoldenPso|fuzz_frame_parser)$' "${ARGS[@]}")
fi
