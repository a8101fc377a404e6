#!/usr/bin/env bash
# The ballast box demo (README's first command; docs/ballast.md): the seed study's box — 700 x 300
# mm, periodic in x and y, rigid floor — with a thinner bed of graded Voronoi stones, packed under
# gravity, then a 34 kg sleeper loaded between 3 and 40 kN at 10 Hz for three cycles; per-cycle
# stiffness and settlement, and the plots. Results in out/demo/ballast/.
set -euo pipefail
cd "$(dirname "$0")/../.."
polydem=build/src/app/polydem
out=out/demo/ballast
# On up to 4 cores (POLYDEM_RANKS to choose): the results are the same bit for bit on any number
# of ranks, only sooner. One rank when mpiexec cannot start them here.
if [[ $(id -u) -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
ranks=${POLYDEM_RANKS:-$(($(nproc) < 4 ? $(nproc) : 4))}
if ! [[ $ranks =~ ^[1-9][0-9]*$ ]]; then
  echo "demo.sh: POLYDEM_RANKS = '$ranks': expected a whole number of ranks, 1 or more" >&2
  exit 1
fi
launch=("$polydem")
if ((ranks > 1)); then
  if mpiexec -n "$ranks" true >/dev/null 2>&1; then
    launch=(mpiexec -n "$ranks" "$polydem")
  else
    echo "(mpiexec cannot start $ranks ranks here: running on one)"
    ranks=1
  fi
fi
echo "== polydem run run/ballast_box/demo.toml on $ranks rank(s): pack the bed (packing.h5), then load it"
"${launch[@]}" run run/ballast_box/demo.toml -o "$out"
echo
echo "== per-cycle results ($out/cycles.csv)"
cat "$out/cycles.csv"
echo
echo "== plots (tools/post/ballast_plots.py)"
/usr/bin/python3 tools/post/ballast_plots.py "$out" -o "$out"
echo
echo "demo: results in $out/ (packing.h5, series.h5, cycles.csv, final.h5, log.txt, *.png, summary.txt)"
