#!/usr/bin/env bash
# The ballast box under load, from a checkpoint (docs/performance.md § Ballast box): restarts a
# copy of the run that wrote CKPT for a window of simulated time, REPEATS times, and prints the
# fastest time of each phase. With a second binary (POLYDEM_B) the two alternate, A B A B ..., so
# that both meet the same machine, and their results must agree bit for bit.
#
#   tests/bench/loaded_window.sh CKPT UNTIL [REPEATS] [RANKS] [WORK_DIR]
#
# CKPT: a checkpoint of the full box once it has settled under the sleeper, e.g. (~5 min)
#   polydem run run/ballast_box/ballast_box.toml --packing PACKING.h5 -o out/loaded \
#     --set load.duration=0.03 --set checkpoint.every_time=0.36
# (checkpoints at t = 0.36 s, 55 556 steps; keep in mind checkpoint.keep = 3 drops the oldest);
# UNTIL = 0.372 times 1852 steps of load.
# POLYDEM (default build/src/app/polydem), POLYDEM_B and PYTHON (default /usr/bin/python3) may be set.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
ckpt="$(realpath "${1:?usage: loaded_window.sh CKPT UNTIL [REPEATS] [RANKS] [WORK_DIR]}")"
until="${2:?usage: loaded_window.sh CKPT UNTIL [REPEATS] [RANKS] [WORK_DIR]}"
repeats="${3:-3}"
ranks="${4:-1}"
work="${5:-out/loaded_window}"
python="${PYTHON:-/usr/bin/python3}"
run_dir="$(dirname "$(dirname "$ckpt")")"
binaries=("${POLYDEM:-$root/build/src/app/polydem}")
[[ -n ${POLYDEM_B:-} ]] && binaries+=("$POLYDEM_B")
mkdir -p "$work"

# One restart of binary k into $work/<k>_<i>; prints the phase rows (name, max seconds).
window() {
  local k=$1 i=$2 dir="$work/${1}_$2"
  rm -rf "$dir" && mkdir -p "$dir" && cp -r "$run_dir/." "$dir/" && rm -f "$dir/final.h5"
  mpiexec -n "$ranks" --oversubscribe "${binaries[$k]}" restart "$dir/checkpoints/$(basename "$ckpt")" \
    --ranks-any --until "$until" >"$dir.out" 2>&1 || { tail "$dir.out" >&2; exit 1; }
  # The last phase table (the log holds the original run's too): name and seconds (max over ranks).
  awk '/^phase times/ {n = 0; f = 1; next}
       f && $1 != "phase" {name = ($2 == "phase" || $2 == "laws") ? $1 "_" $2 : $1; row[++n] = name " " $(NF-2)}
       f && $1 == "total" {f = 0}
       END {for (j = 1; j <= n; j++) print row[j]}' "$dir/log.txt"
}

for ((i = 1; i <= repeats; i++)); do
  for k in "${!binaries[@]}"; do window "$k" "$i" >"$work/${k}_$i.phases"; done
done
steps=$(grep -o 'to step [0-9]*' "$work/0_1.out" | head -1 | awk '{print $3}')
first=$(grep -o '(step [0-9]*' "$work/0_1.out" | head -1 | awk '{print $2}')
for k in "${!binaries[@]}"; do
  echo "${binaries[$k]} ($ranks rank(s), $((steps - first)) steps, fastest of $repeats):"
  cat "$work/${k}"_*.phases | awk -v n=$((steps - first)) '{if (!($1 in m) || $2 < m[$1]) m[$1] = $2; if (!($1 in o)) o[$1] = ++c}
    END {for (p in o) r[o[p]] = p; for (j = 1; j <= c; j++) printf "  %-14s %8.3f s %10.1f us/step\n", r[j], m[r[j]], 1e6 * m[r[j]] / n}'
done
if [[ ${#binaries[@]} -eq 2 ]]; then
  "$python" "$root/tests/mpi/same_results.py" "$work/0_1" "$work/1_1" >/dev/null ||
    { echo "the two binaries gave different results" >&2; exit 1; }
  echo "same results bit for bit"
fi
