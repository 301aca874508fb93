#!/usr/bin/env bash
# Installs what the project needs from Debian's packages. Idempotent, and quick when everything
# is present (no apt-get call at all then). Run as root or with sudo available.
#   scripts/setup.sh            install what is missing
#   scripts/setup.sh --check    only list what is missing (exit 1 if anything is)
set -euo pipefail

PACKAGES=(
  g++ make cmake                       # toolchain (CMake >= 3.25)
  libeigen3-dev                        # linear algebra in the golden models
  libnlopt-cxx-dev                     # exact optimum of the MPC cost (SLSQP)
  libgtest-dev libgmock-dev            # test suite
  libbenchmark-dev                     # benchmarks
  verilator yosys                      # RTL simulation and synthesis
  python3 python3-matplotlib python3-numpy   # report plots (run with /usr/bin/python3)
  dieharder                            # statistical battery for the RNG (scripts/rng_dieharder.sh)
  clang libclang-rt-14-dev             # libFuzzer target on the host-side frame parser
  python3-serial socat                 # serial clients of the pty bridge (tests, scripts)
  tcl                                  # tclsh: checks of the Quartus and Catapult scripts
  slurmctld slurmd slurm-client munge  # campaigns' Slurm backend; its test's one-node cluster
)

case "${1:-}" in
  -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --check|"") ;;
  *) echo "setup.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
if [ "${1:-}" = "--check" ]; then
  echo "setup: missing: ${missing[*]}"; exit 1
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
