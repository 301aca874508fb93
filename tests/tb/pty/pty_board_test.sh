#!/usr/bin/env bash
# pty_board_test.sh - the Verilated board served on a pty (tva_pty_serve) driven by real serial
# clients: pyserial (pty_client.py, written from the protocol's README) and the plant program
# itself (tva_sim --allocator mpc_serial:<pty>), whose torques must equal mpc_csim's at every step.
#   pty_board_test.sh <build-dir> <source-dir>
set -euo pipefail
BUILD=$1
SRC=$2
WORK=$(mktemp -d)
trap 'kill $SERVE_PID 2>/dev/null || true; rm -rf "$WORK"' EXIT
if ! /usr/bin/python3 -c 'import serial' 2>/dev/null; then
  echo "pty_board_test: /usr/bin/python3 has no serial module (scripts/setup.sh installs python3-serial)" >&2
  exit 1
fi
# Each board writes its pty's name to a file of its own: a second board reusing the first one's
# file could be read before its shell truncates it (the old name, or nothing at all).
SERVES=0
serve() {
  SERVES=$((SERVES + 1))
  local out="$WORK/pty.$SERVES.out" err="$WORK/pty.$SERVES.err"
  "$BUILD/tb/tva_pty_serve" > "$out" 2> "$err" &
  SERVE_PID=$!
  # Up to 60 s: under a loaded ctest -j the Verilated board can take seconds to start.
  for _ in $(seq 1200); do
    grep -q . "$out" 2>/dev/null && break
    kill -0 $SERVE_PID 2>/dev/null || break
    sleep 0.05
  done
  PTY=$(head -1 "$out")
  [ -n "$PTY" ] || { echo "tva_pty_serve printed no pty" >&2; cat "$err" >&2; exit 1; }
}
serve
/usr/bin/python3 "$SRC/tests/tb/pty/pty_client.py" "$PTY"
kill $SERVE_PID; wait $SERVE_PID 2>/dev/null || true
# A fresh board for the plant program (the pty carries no break, so start from reset).
serve
"$BUILD/tb/tva_sim" --scenario dlc_mu0.3_60kmh --duration 0.3 --allocator "mpc_serial:$PTY" \
  --quiet --trace "$WORK/serial.csv" > /dev/null
"$BUILD/tb/tva_sim" --scenario dlc_mu0.3_60kmh --duration 0.3 --allocator mpc_csim \
  --quiet --trace "$WORK/csim.csv" > /dev/null
if ! cmp -s "$WORK/serial.csv" "$WORK/csim.csv"; then
  echo "pty_board_test: the plant over the pty differs from mpc_csim" >&2
  diff <(cut -d, -f24-27 "$WORK/serial.csv") <(cut -d, -f24-27 "$WORK/csim.csv") | head -5 >&2
  exit 1
fi
echo "pty_board_test: pyserial and the plant program over $PTY agree with mpc_csim"
