#!/usr/bin/env bash
# test_tools.sh CASE: one test of the ballast-box post-processing tools (tools/post/ballast_plots.py,
# tools/post/friction_sweep.py, tools/friction_sweep.sh, tools/post/slope_profile.py,
# tools/slope_test.sh) on synthetic runs written by make_fake_run.py and make_fake_slope.py, in a
# scratch directory. tests/tools/CMakeLists.txt registers every case below
# with ctest (tools.<case>, label cli). Needs no polydem binary: friction_sweep.sh and slope_test.sh
# are run with a stand-in. Python is $PYTHON (default /usr/bin/python3, with h5py, numpy and matplotlib).
set -euo pipefail

case_name=$1
python=${PYTHON:-/usr/bin/python3}
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
fake="$source_dir/tests/tools/make_fake_run.py"
plots="$source_dir/tools/post/ballast_plots.py"
sweep="$source_dir/tools/post/friction_sweep.py"
sweep_sh="$source_dir/tools/friction_sweep.sh"
fake_slope="$source_dir/tests/tools/make_fake_slope.py"
slope="$source_dir/tools/post/slope_profile.py"
slope_sh="$source_dir/tools/slope_test.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() {
  echo "FAIL [$case_name]: $*" >&2
  exit 1
}

# run CMD...: stdout to ./out, stderr to ./err, exit status in $rc.
run() {
  set +e
  "$@" >out 2>err
  rc=$?
  set -e
}

expect_ok() {
  run "$@"
  [[ $rc -eq 0 ]] || fail "$* exited with $rc: $(cat err)"
}

# expect_fail TEXT CMD...: a non-zero exit and TEXT in stderr.
expect_fail() {
  local text=$1
  shift
  run "$@"
  [[ $rc -ne 0 ]] || fail "$* succeeded; expected a failure mentioning '$text'"
  grep -qF -- "$text" err || fail "stderr lacks '$text': $(cat err)"
}

fake_run() { "$python" "$fake" "$@" >/dev/null || fail "make_fake_run.py $* failed"; }

expect_png() {
  [[ -f $1 ]] || fail "$1 was not written"
  head -c 8 "$1" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "$1 is not a PNG"
}

# expect_text FILE TEXT...: every TEXT occurs in FILE.
expect_text() {
  local file=$1
  shift
  for t in "$@"; do grep -qF -- "$t" "$file" || fail "$file lacks '$t':"$'\n'"$(cat "$file")"; done
}

# the summary row of the run at frequency $2 in file $1
row_of() { grep -E "^ *$2 " "$1" || fail "$1 has no row for $2 Hz:"$'\n'"$(cat "$1")"; }

# k_c = stiffness + 0.05 c (make_fake_run.py's default slope); u(c) = drift log(c)
case_ballast_plots_three_runs() {
  fake_run r3 --frequency 3 --stiffness 70
  fake_run r6 --frequency 6 --stiffness 72 --drift 1.5
  fake_run r10 --frequency 10 --stiffness 65 --cycles 40
  expect_ok "$python" "$plots" r3 r6 r10 -o figs
  for png in settlement load_displacement loops cycles; do expect_png "figs/$png.png"; done
  expect_text figs/summary.txt "75.4" "76.9" "69.9" "4.97" "7.04" "6.62" "N = 90"
  row_of figs/summary.txt 3 | grep -qE " 90 +74\.50 +75\.4 +4\.50 +4\.97 " ||
    fail "3 Hz row: expected N 90, M_e 74.50, u 4.50: $(row_of figs/summary.txt 3)"
  row_of figs/summary.txt 6 | grep -qE " 90 +76\.50 +76\.9 +6\.75 +7\.04 " ||
    fail "6 Hz row: expected N 90, M_e 76.50, u 6.75: $(row_of figs/summary.txt 6)"
  # 40 cycles only: its last cycle, said so
  row_of figs/summary.txt 10 | grep -qE " 40 +67\.00 +69\.9 +3\.69 +6\.62 +last cycle" ||
    fail "10 Hz row: expected its last cycle 40, M_e 67.00: $(row_of figs/summary.txt 10)"
  diff <(sed '$d' out) figs/summary.txt >/dev/null || fail "stdout does not show summary.txt: $(cat out)"
  [[ ! -e r3/summary.txt ]] || fail "-o was ignored"
}

case_ballast_plots_options() {
  fake_run r4 --frequency 4 --stiffness 60 --cycles 60
  fake_run r3 --frequency 3 --stiffness 70 --cycles 60
  expect_ok "$python" "$plots" r4 r3 --cycle 50 --window 1
  for png in settlement load_displacement loops cycles; do expect_png "r4/$png.png"; done
  expect_text r4/summary.txt "N = 50"
  # 4 Hz is not one of the seed frequencies: dashes
  row_of r4/summary.txt 4 | grep -qE " 50 +62\.50 +— +3\.91 +— " ||
    fail "4 Hz row: expected N 50, M_e 62.50, no seed values: $(row_of r4/summary.txt 4)"
  row_of r4/summary.txt 3 | grep -qE " 50 +72\.50 +75\.4 +3\.91 +4\.97 " ||
    fail "3 Hz row: expected N 50, M_e 72.50: $(row_of r4/summary.txt 3)"
  expect_fail "--cycle" "$python" "$plots" r4 --cycle 0
  expect_fail "--window" "$python" "$plots" r4 --window -1
}

case_ballast_plots_zero_cycles() {
  fake_run r0 --frequency 6 --cycles 0
  expect_ok "$python" "$plots" r0
  for png in settlement load_displacement loops cycles; do expect_png "r0/$png.png"; done
  expect_text r0/summary.txt "no completed cycles"
}

case_ballast_plots_no_series() {
  mkdir empty
  expect_fail "empty/series.h5" "$python" "$plots" empty
  echo "not hdf5" >empty/series.h5
  expect_fail "cannot read empty/series.h5" "$python" "$plots" empty
}

case_ballast_plots_no_sleeper() {
  fake_run bare --no-sleeper
  expect_fail "bare/series.h5 has no /sleeper" "$python" "$plots" bare
}

case_ballast_plots_no_cycles_csv() {
  fake_run r3 --no-cycles-csv
  expect_fail "r3/cycles.csv" "$python" "$plots" r3
  fake_run r6 --frequency 6
  echo "cycle,oops" >r6/cycles.csv
  expect_fail "r6/cycles.csv: expected the header" "$python" "$plots" r6
  printf 'cycle,t_start_s,t_end_s,stiffness_kN_per_mm,permanent_mm,peak_mm,trough_mm\n1,0,1,x,0,0,0\n' \
    >r6/cycles.csv
  expect_fail "r6/cycles.csv:2" "$python" "$plots" r6
}

case_friction_sweep_labels() {
  fake_run a --friction 0.8 --stiffness 82
  fake_run b --friction 0.4 --stiffness 66
  fake_run c --friction 0.6 --material granite --cycles 50
  expect_ok "$python" "$sweep" a b c -o sweep/fs.png
  expect_png sweep/fs.png
  expect_text out "a: mu = 0.8" "b: mu = 0.4" "c: mu = 0.6" "wrote sweep/fs.png"
  # in increasing friction
  [[ $(grep -o 'mu = [0-9.]*' out | tr '\n' ' ') == "mu = 0.4 mu = 0.6 mu = 0.8 " ]] ||
    fail "runs not in increasing friction: $(cat out)"
  expect_ok "$python" "$sweep" a
  expect_png friction_sweep.png
}

case_friction_sweep_bad_inputs() {
  fake_run nofric --no-friction
  expect_fail "nofric/series.h5: the deck has no number materials.ballast.friction" "$python" "$sweep" nofric
  mkdir empty
  expect_fail "empty/series.h5" "$python" "$sweep" empty
  fake_run nocsv --no-cycles-csv
  expect_fail "nocsv/cycles.csv" "$python" "$sweep" nocsv
}

case_friction_sweep_sh_usage() {
  for args in "" "deck.toml" "deck.toml pack.h5 sweepdir"; do
    # shellcheck disable=SC2086
    run env POLYDEM=/nonexistent bash "$sweep_sh" $args
    [[ $rc -ne 0 ]] || fail "friction_sweep.sh $args succeeded"
    grep -q "usage: " err || fail "friction_sweep.sh $args printed no usage: $(cat err)"
  done
  run env POLYDEM=/nonexistent bash "$sweep_sh" deck.toml pack.h5 sweepdir 0.5 abc
  [[ $rc -ne 0 ]] || fail "a bad MU was accepted"
  grep -q "MU must be a non-negative number, got 'abc'" err || fail "bad MU: $(cat err)"
  expect_ok bash "$sweep_sh" --help
  expect_text out "usage: "
  [[ ! -e sweepdir ]] || fail "an output directory was made"
}

# friction_sweep.sh end to end with a stand-in polydem that writes a fake run for the friction it
# is given and logs its arguments.
case_friction_sweep_sh_fake_polydem() {
  cat >polydem <<SH
#!/usr/bin/env bash
set -euo pipefail
echo "\$*" >>"$work/calls"
out= mu=
while [[ \$# -gt 0 ]]; do
  case \$1 in
    -o) out=\$2; shift ;;
    --set) mu=\${2#materials.*.friction=}; shift ;;
  esac
  shift
done
exec "$python" "$fake" "\$out" --friction "\$mu" --material "\${MATERIAL:-ballast}" --cycles 20
SH
  chmod +x polydem
  touch deck.toml pack.h5
  expect_ok env POLYDEM=./polydem bash "$sweep_sh" deck.toml pack.h5 sweep 0.3 0.7
  expect_png sweep/friction_sweep.png
  expect_text out "sweep/mu_0.3: mu = 0.3" "sweep/mu_0.7: mu = 0.7"
  expect_text calls "run deck.toml --packing pack.h5 --set materials.ballast.friction=0.3 -o sweep/mu_0.3" \
    "run deck.toml --packing pack.h5 --set materials.ballast.friction=0.7 -o sweep/mu_0.7"
  rm calls
  expect_ok env POLYDEM=./polydem MATERIAL=granite bash "$sweep_sh" deck.toml pack.h5 sweep2 0.5
  expect_text calls "--set materials.granite.friction=0.5 -o sweep2/mu_0.5"
  expect_text out "sweep2/mu_0.5: mu = 0.5"
  expect_fail "is not an executable polydem" env POLYDEM=./missing bash "$sweep_sh" deck.toml pack.h5 s 0.5
  expect_fail "nodeck.toml: no such deck" env POLYDEM=./polydem bash "$sweep_sh" nodeck.toml pack.h5 s 0.5
}

fake_slope() { "$python" "$fake_slope" "$@" >/dev/null || fail "make_fake_slope.py $* failed"; }

# row_at FILE THETA: slope.txt's row of the run at that angle
row_at() { grep -E "^ *$2 " "$1" || fail "$1 has no row for theta $2:"$'\n'"$(cat "$1")"; }

# Stones at heights 0, 0.1, ..., 0.4 m moved by shear * z down the slope (some across the periodic
# boundary): mean, lowest band and highest band are shear * 0.2, 0 and shear * 0.4.
case_slope_profile_known_shift() {
  fake_slope packing pack.h5
  fake_slope run a --packing pack.h5 --shear 0.1 --rise 0.001 --ke-rising
  fake_slope run b --packing pack.h5 --gravity "[0.0, 3.3552, -9.2184]" --shear 0.05
  expect_ok "$python" "$slope" pack.h5 a b -o res
  expect_png res/slope.png
  diff <(sed '$d' out) res/slope.txt >/dev/null || fail "stdout does not show slope.txt: $(cat out)"
  # by angle: b (20 degrees, down the slope along y) first
  [[ $(awk 'NR > 1 {print $1}' res/slope.txt | tr '\n' ' ') == "20.00 30.00 " ]] ||
    fail "rows not by angle: $(cat res/slope.txt)"
  row_at res/slope.txt 20.00 | grep -qE "^ +20\.00 +10\.00 +0\.00 +20\.00 +0\.00 .* falling +b$" ||
    fail "20 degrees: expected mean 10, bottom 0, top 20 mm, no rise, falling: $(row_at res/slope.txt 20.00)"
  row_at res/slope.txt 30.00 | grep -qE "^ +30\.00 +20\.00 +0\.00 +40\.00 +1\.00 +1\.[0-9]+e-03 rising +a$" ||
    fail "30 degrees: expected mean 20, bottom 0, top 40 mm, rise 1 mm, rising: $(row_at res/slope.txt 30.00)"
  expect_ok "$python" "$slope" pack.h5 a --bands 1
  expect_text slope.txt "20.00     20.00     20.00"
}

case_slope_profile_bad_inputs() {
  fake_slope packing pack.h5
  expect_fail "nopack.h5: no such file" "$python" "$slope" nopack.h5 a
  mkdir empty
  expect_fail "empty/final.h5: no such file" "$python" "$slope" pack.h5 empty
  fake_slope run short --packing pack.h5 --drop 100
  expect_fail "short/final.h5 lacks 1 of the packing's stones (gid 100" "$python" "$slope" pack.h5 short
  fake_slope run up --packing pack.h5 --gravity "[1.0, 0.0, 9.0]"
  expect_fail "up/final.h5: physics.gravity = [1.0, 0.0, 9.0]: expected a downward z component" \
    "$python" "$slope" pack.h5 up
  fake_slope run ok --packing pack.h5
  rm ok/series.h5
  expect_fail "ok/series.h5: no such file" "$python" "$slope" pack.h5 ok
  expect_fail "--bands must be at least 1" "$python" "$slope" pack.h5 ok --bands 0
}

case_slope_test_sh_usage() {
  for args in "" "deck.toml" "deck.toml pack.h5 slopedir"; do
    # shellcheck disable=SC2086
    run env POLYDEM=/nonexistent bash "$slope_sh" $args
    [[ $rc -ne 0 ]] || fail "slope_test.sh $args succeeded"
    grep -q "usage: " err || fail "slope_test.sh $args printed no usage: $(cat err)"
  done
  for bad in abc 90 -5; do
    run env POLYDEM=/nonexistent bash "$slope_sh" deck.toml pack.h5 slopedir 30 "$bad"
    [[ $rc -ne 0 ]] || fail "the angle $bad was accepted"
    grep -q "ANGLE must be a number of degrees in \[0, 90), got '$bad'" err || fail "bad angle $bad: $(cat err)"
  done
  expect_fail "at least one ANGLE before --" env POLYDEM=/nonexistent bash "$slope_sh" d p s -- --set a=1
  expect_fail "SLOPE_TIME must be a number > 0, got '0.0'" env SLOPE_TIME=0.0 bash "$slope_sh" d p s 30
  expect_fail "GRAVITY must be a number > 0, got 'g'" env GRAVITY=g bash "$slope_sh" d p s 30
  expect_ok bash "$slope_sh" --help
  expect_text out "usage: "
  [[ ! -e slopedir ]] || fail "an output directory was made"
}

# slope_test.sh end to end with a stand-in polydem that writes a fake run for the gravity it is
# given and logs its arguments.
case_slope_test_sh_fake_polydem() {
  cat >polydem <<SH
#!/usr/bin/env bash
set -euo pipefail
echo "\$*" >>"$work/calls"
out= g=
while [[ \$# -gt 0 ]]; do
  case \$1 in
    -o) out=\$2; shift ;;
    --set) [[ \$2 == physics.gravity=* ]] && g=\${2#physics.gravity=}; shift ;;
  esac
  shift
done
exec "$python" "$fake_slope" run "\$out" --packing "$work/pack.h5" --gravity "\$g"
SH
  chmod +x polydem
  fake_slope packing pack.h5
  printf '[load]\nmin = 3.0e3\nduration = 30.0\n' >deck.toml
  printf '[load]\nmin = 3.0e3\ncycles = 3\n' >cycles.toml
  expect_ok env POLYDEM=./polydem bash "$slope_sh" deck.toml pack.h5 slope 40 30
  expect_png slope/slope.png
  [[ $(awk 'NR > 1 {print $1, $NF}' slope/slope.txt | tr '\n' ' ') == "30.00 slope/theta_30 40.00 slope/theta_40 " ]] ||
    fail "expected rows for 30 and 40 degrees: $(cat slope/slope.txt)"
  expect_text calls "run deck.toml --packing pack.h5 -o slope/theta_40 --set physics.gravity=[6.3057" \
    '--set sleeper.material="slope_lid"' "--set materials.slope_lid.friction=0.0" "--set sleeper.mass=1.0" \
    "--set load.min=0.0 --set load.max=1.0" "--set load.settle=0.0" "--set load.duration=0.3"
  rm calls
  expect_ok env POLYDEM=./polydem SLOPE_TIME=0.25 RUN_PREFIX="env X=1" bash "$slope_sh" cycles.toml pack.h5 s2 20 \
    -- --set materials.ballast.friction=0.8
  expect_text calls "--set load.cycles=3 --set materials.ballast.friction=0.8"
  expect_text s2/slope.txt "20.00"
  expect_fail "is not an executable polydem" env POLYDEM=./missing bash "$slope_sh" deck.toml pack.h5 s 30
  expect_fail "nodeck.toml: no such deck" env POLYDEM=./polydem bash "$slope_sh" nodeck.toml pack.h5 s 30
}

declare -F "case_$case_name" >/dev/null || fail "unknown case"
"case_$case_name"
echo "PASS [$case_name]"
