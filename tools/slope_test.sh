#!/usr/bin/env bash
# slope_test.sh DECK PACKING OUT_DIR ANGLE [ANGLE ...] [-- RUN_ARGS ...]: the bed's friction angle as an infinite
# slope (docs/ballast.md §9). For each ANGLE θ (degrees) one `polydem run DECK --packing PACKING`
# with gravity tilted by θ in x — the box is periodic in x and y, so the bed is an endless slope on
# the floor — and the sleeper made a frictionless 1 kg lid that carries nothing; then
# tools/post/slope_profile.py on all the runs writes OUT_DIR/slope.txt and OUT_DIR/slope.png.
# RUN_ARGS after `--` go to every `polydem run` (e.g. --set materials.ballast.friction=0.8).
#
#   bash tools/slope_test.sh run/ballast_box/ballast_box.toml out/ballast_box/packing.h5 out/slope 30 35 40
#
# A bed that keeps flowing (its kinetic energy rising) stands steeper than its friction angle.
# Environment: POLYDEM (default build/src/app/polydem), PYTHON (default /usr/bin/python3, which
# has h5py, numpy, matplotlib), SLOPE_TIME (s of simulated time after the 0.05 s ramp, default
# 0.3), GRAVITY (m/s², default 9.81), RUN_PREFIX (e.g. "mpiexec -n 2" to run each on 2 ranks).
set -euo pipefail

usage() {
  echo "usage: bash tools/slope_test.sh DECK PACKING OUT_DIR ANGLE [ANGLE ...] [-- RUN_ARGS ...]" >&2
  echo "  runs \${POLYDEM:-build/src/app/polydem} run DECK --packing PACKING -o OUT_DIR/theta_ANGLE" \
    "with gravity tilted by ANGLE degrees in x (0 <= ANGLE < 90) and RUN_ARGS," >&2
  echo "  then writes OUT_DIR/slope.txt and OUT_DIR/slope.png" >&2
}

if [[ $# -ge 1 && ($1 == -h || $1 == --help) ]]; then
  usage 2>&1
  exit 0
fi
if [[ $# -lt 4 ]]; then
  echo "slope_test.sh: expected DECK PACKING OUT_DIR and at least one ANGLE, got $# argument(s)" >&2
  usage
  exit 2
fi

deck=$1
packing=$2
out_dir=$3
shift 3
angles=()
while [[ $# -gt 0 && $1 != -- ]]; do
  angles+=("$1")
  shift
done
[[ $# -gt 0 ]] && shift # the --
run_args=("$@")
if [[ ${#angles[@]} -eq 0 ]]; then
  echo "slope_test.sh: expected at least one ANGLE before --" >&2
  usage
  exit 2
fi
polydem=${POLYDEM:-build/src/app/polydem}
python=${PYTHON:-/usr/bin/python3}
slope_time=${SLOPE_TIME:-0.3}
gravity=${GRAVITY:-9.81}
read -r -a prefix <<<"${RUN_PREFIX:-}"
reader="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/post/slope_profile.py"

number='^([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$'
for angle in "${angles[@]}"; do
  if ! [[ $angle =~ $number ]] || ! "$python" -c "import sys; sys.exit(not 0 <= float(sys.argv[1]) < 90)" "$angle"; then
    echo "slope_test.sh: ANGLE must be a number of degrees in [0, 90), got '$angle'" >&2
    usage
    exit 2
  fi
done
for v in SLOPE_TIME:$slope_time GRAVITY:$gravity; do
  if ! [[ ${v#*:} =~ $number ]] || ! "$python" -c "import sys; sys.exit(not float(sys.argv[1]) > 0)" "${v#*:}"; then
    echo "slope_test.sh: ${v%%:*} must be a number > 0, got '${v#*:}'" >&2
    exit 2
  fi
done
[[ -f $deck ]] || { echo "slope_test.sh: $deck: no such deck file" >&2; exit 1; }
[[ -e $packing ]] || { echo "slope_test.sh: $packing: no such packing" >&2; exit 1; }
[[ -x $polydem ]] || {
  echo "slope_test.sh: $polydem is not an executable polydem (set POLYDEM or build it)" >&2
  exit 1
}
# The load runs at 10 Hz (a 1 N ripple): its length as the deck gives it, by cycles or duration.
length_key=$("$python" -c "import sys, tomllib; load = tomllib.load(open(sys.argv[1], 'rb')).get('load', {})
print('cycles' if 'cycles' in load else 'duration')" "$deck") ||
  { echo "slope_test.sh: $deck: cannot read it as TOML" >&2; exit 1; }
if [[ $length_key == cycles ]]; then
  length="load.cycles=$("$python" -c "import math, sys; print(max(1, math.ceil(10 * float(sys.argv[1]) - 1e-9)))" "$slope_time")"
else
  length="load.duration=$slope_time"
fi

mkdir -p "$out_dir"
runs=()
for angle in "${angles[@]}"; do
  run_dir="$out_dir/theta_$angle"
  g=$("$python" -c "import math, sys; a = math.radians(float(sys.argv[1])); g = float(sys.argv[2])
print(f'[{g * math.sin(a)!r}, 0.0, {-g * math.cos(a)!r}]')" "$angle" "$gravity")
  echo "slope_test.sh: theta = $angle deg (gravity $g) -> $run_dir"
  "${prefix[@]}" "$polydem" run "$deck" --packing "$packing" -o "$run_dir" --set "physics.gravity=$g" \
    --set materials.slope_lid.density=2600.0 --set materials.slope_lid.shear_modulus=2.0e10 \
    --set materials.slope_lid.poisson=0.3 --set materials.slope_lid.friction=0.0 \
    --set materials.slope_lid.restitution=0.5 --set 'sleeper.material="slope_lid"' --set sleeper.mass=1.0 \
    --set load.min=0.0 --set load.max=1.0 --set load.ramp=0.05 --set load.settle=0.0 \
    --set load.frequency=10.0 --set "$length" "${run_args[@]}"
  runs+=("$run_dir")
done
"$python" "$reader" "$packing" "${runs[@]}" -o "$out_dir"
