#!/usr/bin/env bash
# Strong scaling of the ballast box loading on 1..P ranks (docs/performance.md § Parallel): the full
# box from a packing, and the same bed tiled 4 x 2 (about 16k stones); a short loading window each.
# Prints wall time per step (the phase table's total, max over ranks), the speed-up against 1 rank,
# the halo per step, and checks that every rank count gave the 1-rank run's results bit for bit.
#
#   tests/bench/strong_scaling.sh PACKING.h5 [WORK_DIR] [MAX_RANKS]
#
# PACKING.h5: `polydem pack run/ballast_box/ballast_box.toml -o out/ballast_box` (about 5 min on 2 ranks).
# POLYDEM (default build/src/app/polydem) and PYTHON (default /usr/bin/python3) may be set.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
packing="${1:?usage: strong_scaling.sh PACKING.h5 [WORK_DIR] [MAX_RANKS]}"
work="${2:-out/strong_scaling}"
max_ranks="${3:-2}"
polydem="${POLYDEM:-$root/build/src/app/polydem}"
python="${PYTHON:-/usr/bin/python3}"
deck="$root/run/ballast_box/ballast_box.toml"
mkdir -p "$work"
"$python" "$here/tile_packing.py" "$packing" "$work/tiled.h5" --nx 4 --ny 2 >/dev/null

# name, packing, steps of loading (after a 1 ms ramp and settle), extra --set options
run_case() {
  local name=$1 pack=$2 window=$3
  shift 3
  local base=""
  for ((p = 1; p <= max_ranks; p++)); do
    local dir="$work/$name/np$p"
    rm -rf "$dir"
    mpiexec -n "$p" --oversubscribe "$polydem" run "$deck" --packing "$pack" -o "$dir" \
      --set load.ramp=0.0005 --set load.settle=0.0005 --set load.duration="$window" "$@" >/dev/null
    local per_step
    per_step=$(awk '/^  total /{print $NF}' "$dir/log.txt" | tail -1)
    [[ -z $base ]] && base=$per_step
    local halo
    halo=$(grep -o 'per step .*' "$dir/log.txt" || echo "-")
    printf '%-6s %2d rank(s): %10.1f us/step  speed-up %5.2f  %s\n' "$name" "$p" "$per_step" \
      "$(awk -v a="$base" -v b="$per_step" 'BEGIN{print a/b}')" "$halo"
    [[ $p -eq 1 ]] || "$python" "$root/tests/mpi/same_results.py" "$work/$name/np1" "$dir" >/dev/null ||
      { echo "$name: $p ranks differ from 1 rank" >&2; exit 1; }
  done
}
run_case box "$packing" 0.019
run_case tiled "$work/tiled.h5" 0.0022 --set 'domain.hi=[2.8,0.6,9.0]' --set 'sleeper.size=[0.3,0.6,0.2]'
