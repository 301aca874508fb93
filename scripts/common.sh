# Shared by run.sh and test.sh: configure and build one CMake tree.
#   tva_build <build-dir> [extra cmake args...]
tva_build() {
  local dir=$1; shift
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  mkdir -p "$dir"
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >"$dir/configure.log" 2>&1 \
    || { cat "$dir/configure.log" >&2; echo "cmake configure failed ($dir)" >&2; return 1; }
  cmake --build "$dir" -j "$jobs"
}

# The fixed-point C++ against the real ac_types headers of $TVA_AC_TYPES_DIR, in build/ac_types
# (no RTL, no programs); its ac_compare tests compare with the Release tree's tva_ac_dump.
#   tva_build_ac_types
tva_build_ac_types() {
  if [ ! -f "$TVA_AC_TYPES_DIR/ac_fixed.h" ]; then
    echo "$(basename "$0"): TVA_AC_TYPES_DIR=$TVA_AC_TYPES_DIR holds no ac_fixed.h" >&2
    return 2
  fi
  tva_build "$ROOT/build/ac_types" -DTVA_AC_TYPES_DIR="$TVA_AC_TYPES_DIR" -DTVA_BUILD_RTL=OFF \
    -DTVA_BUILD_TOOLS=OFF -DTVA_AC_COMPARE_WITH="$ROOT/build/tests/ac_compare/tva_ac_dump"
}
