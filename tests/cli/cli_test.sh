#!/usr/bin/env bash
# cli_test.sh POLYDEM CASE: one command-line test of the polydem executable, run in a scratch
# directory. tests/cli/CMakeLists.txt registers every case below with ctest (label cli).
# JSON output is checked with python3 ($PYTHON): check_json CODE runs CODE with d = the parsed
# stdout (which must be exactly one JSON value) and close(actual, expected) for floats.
set -euo pipefail

polydem=$1
case_name=$2
python=${PYTHON:-/usr/bin/python3}
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() {
  echo "FAIL [$case_name]: $*" >&2
  exit 1
}

# run ARGS...: polydem ARGS, stdout to ./out, stderr to ./err, exit status in $rc.
run() {
  set +e
  "$polydem" "$@" >out 2>err
  rc=$?
  set -e
}

expect_ok() {
  run "$@"
  [[ $rc -eq 0 ]] || fail "polydem $* exited with $rc: $(cat err)"
}

# expect_error TEXT ARGS...: exit status 1, stderr starts with "polydem: error: " and contains TEXT.
expect_error() {
  local text=$1
  shift
  run "$@"
  [[ $rc -eq 1 ]] || fail "polydem $* exited with $rc, expected 1; stderr: $(cat err)"
  grep -q '^polydem: error: ' err || fail "stderr lacks the 'polydem: error: ' prefix: $(cat err)"
  grep -qF -- "$text" err || fail "stderr lacks '$text': $(cat err)"
}

check_json() {
  "$python" - "$1" <<'PY' || fail "JSON check failed; stdout was: $(cat out)"
import json, math, sys
with open("out") as f:
    d = json.load(f)
def close(actual, expected, rel=1e-9, abs_tol=1e-9):
    assert math.isclose(actual, expected, rel_tol=rel, abs_tol=abs_tol), f"expected {expected!r}, got {actual!r}"
exec(sys.argv[1])
PY
}

write_unit_cube() {
  cat >cube.txt <<'XYZ'
# unit cube [0,1]^3

0 0 0
1 0 0
  1 1 0
0 1 0
0	0	1
1 0 1
1 1 1
0 1 1
XYZ
}

case_version() {
  expect_ok --version
  grep -Eq '^polydem [0-9]+\.[0-9]+\.[0-9]+ \(.+\)$' out || fail "unexpected version line: $(cat out)"
  # In a checkout the hash is the commit the binary was built from (stamped at every build).
  local head
  if head=$(git -C "$source_dir" rev-parse --short=12 HEAD 2>/dev/null); then
    grep -Eq "^polydem [0-9.]+ \($head(-modified)?\)$" out ||
      fail "the version line names another commit than HEAD $head (rebuild?): $(cat out)"
  fi
}

case_help() {
  expect_ok --help
  for word in shape voronoi bench --version; do grep -q -- "$word" out || fail "--help lacks $word"; done
}

case_no_subcommand() { expect_error "subcommand"; }
case_unknown_option() {
  write_unit_cube
  expect_error "--bogus" shape --vertices cube.txt --radius 0 --bogus
  expect_error "--vertices is required" shape --radius 0
}

case_shape_unit_cube() {
  write_unit_cube
  expect_ok shape --vertices cube.txt --radius 0 --json
  check_json '
close(d["volume"], 1); close(d["surface_area"], 6); close(d["mass"], 2600)
for c in d["centroid"]: close(c, 0.5)
for p in d["principal_moments"]: close(p, 2600 / 6)
for i in range(3):
    for j in range(3): close(d["inertia"][i][j], 2600 / 6 if i == j else 0)
assert (d["vertices"], d["edges"], d["faces"], d["kind"]) == (8, 12, 6, "polyhedron"), d'
}

case_shape_unit_cube_table() {
  write_unit_cube
  expect_ok shape --vertices cube.txt --radius 0
  grep -Eq '^volume +1 m³$' out || fail "no 'volume 1 m³' line: $(cat out)"
  grep -Eq '^surface area +6 m²$' out || fail "no 'surface area 6 m²' line: $(cat out)"
  grep -Eq '^mass +2600 kg$' out || fail "no 'mass 2600 kg' line: $(cat out)"
  grep -Eq '^kind +polyhedron' out || fail "no kind line: $(cat out)"
  grep -Eq '^principal moments +433.33333' out || fail "no principal moments line: $(cat out)"
}

# Steiner: V = 1 + 6r + 3πr² + (4/3)πr³, S = 6 + 6πr + 4πr²; cubic symmetry: isotropic inertia.
case_shape_dilated_cube() {
  write_unit_cube
  expect_ok shape --vertices cube.txt --radius 0.1 --density 1000 --json
  check_json '
r = 0.1; V = 1 + 6 * r + 3 * math.pi * r**2 + 4 / 3 * math.pi * r**3
close(d["volume"], V); close(d["surface_area"], 6 + 6 * math.pi * r + 4 * math.pi * r**2)
close(d["mass"], 1000 * V)
for c in d["centroid"]: close(c, 0.5)
p = d["principal_moments"]
assert p[0] > 1000 / 6, p
for q in p: close(q, p[0])
for i in range(3): close(d["inertia"][i][i], p[0])'
}

case_shape_sphere() {
  printf '  1\t2  3\r\n' >point.txt
  expect_ok shape --vertices point.txt --radius 0.5 --json
  check_json '
r = 0.5; V = 4 / 3 * math.pi * r**3
close(d["volume"], V); close(d["surface_area"], 4 * math.pi * r**2)
for c, e in zip(d["centroid"], (1, 2, 3)): close(c, e)
for p in d["principal_moments"]: close(p, 2600 * V * 0.4 * r**2)
assert (d["vertices"], d["edges"], d["faces"], d["kind"]) == (1, 0, 0, "point"), d'
}

# Capsule of radius r, axis length l: I_axis = m_c r²/2 + (2/5) m_s r²,
# I_transverse = m_c (l²/12 + r²/4) + m_s (2r²/5 + l²/4 + 3lr/8); m_c cylinder, m_s sphere mass.
case_shape_capsule() {
  printf '0 0 0\n+2 -0 0e0\n' >segment.txt
  expect_ok shape --vertices segment.txt --radius 0.5 --density 1 --json
  check_json '
r, l = 0.5, 2.0; mc = math.pi * r**2 * l; ms = 4 / 3 * math.pi * r**3
close(d["volume"], mc + ms); close(d["surface_area"], 2 * math.pi * r * l + 4 * math.pi * r**2)
for c, e in zip(d["centroid"], (1, 0, 0)): close(c, e)
p = d["principal_moments"]
close(p[0], mc * r**2 / 2 + 0.4 * ms * r**2)
It = mc * (l**2 / 12 + r**2 / 4) + ms * (0.4 * r**2 + l**2 / 4 + 3 * l * r / 8)
close(p[1], It); close(p[2], It); close(d["inertia"][0][0], p[0])
assert (d["vertices"], d["edges"], d["faces"], d["kind"]) == (2, 1, 0, "segment"), d'
}

# Rounded square plate: V = 2rA + πr²P/2 + (4/3)πr³, S = 2A + πrP + 4πr² (A = 1, P = 4).
case_shape_plate() {
  printf '0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0\n' >square.txt
  expect_ok shape --vertices square.txt --radius 0.1 --json
  check_json '
r = 0.1
close(d["volume"], 2 * r + math.pi * r**2 * 2 + 4 / 3 * math.pi * r**3)
close(d["surface_area"], 2 + 4 * math.pi * r + 4 * math.pi * r**2)
for c, e in zip(d["centroid"], (0.5, 0.5, 0)): close(c, e)
assert (d["vertices"], d["edges"], d["faces"], d["kind"]) == (4, 4, 2, "polygon"), d'
}

case_shape_bad_line() {
  printf '# comment\n0 0 0\n1 2\n1 1 1\n' >bad.txt
  expect_error "bad.txt:3: expected three numbers 'x y z', got '1 2'" shape --vertices bad.txt --radius 0
}

case_shape_malformed_lines() {
  local line
  for line in '1 2' '1 2 3 4' '1 two 3' '1 2 3abc' '1 2 nan' '1 2 inf' '1 2 1e999' '1,2,3' '1 2 3 # note' '- 1 2'; do
    printf '0 0 0\n%s\n' "$line" >bad.txt
    expect_error "bad.txt:2: expected three numbers 'x y z', got '$line'" shape --vertices bad.txt --radius 0
  done
}

case_shape_missing_file() { expect_error "no-such-file.txt" shape --vertices no-such-file.txt --radius 1; }

case_shape_empty_file() {
  printf '# only a comment\n\n   \n' >empty.txt
  expect_error "empty.txt: no vertices" shape --vertices empty.txt --radius 1
}

case_shape_negative_radius() {
  write_unit_cube
  expect_error "--radius" shape --vertices cube.txt --radius -1
  expect_error "--radius" shape --vertices cube.txt --radius=-0.5
}

case_shape_nan_radius() {
  write_unit_cube
  expect_error "--radius" shape --vertices cube.txt --radius nan
  expect_error "--radius" shape --vertices cube.txt --radius inf
}

case_shape_bad_density() {
  write_unit_cube
  expect_error "--density" shape --vertices cube.txt --radius 0 --density 0
  expect_error "--density" shape --vertices cube.txt --radius 0 --density -5
}

case_voronoi_json() {
  expect_ok voronoi --count 3 --json
  check_json '
keys = ["vertices", "edges", "faces", "volume", "L", "I", "S", "elongation", "flatness"]
s = d["shapes"]
assert len(s) == 3, s
for k, x in enumerate(s):
    assert x["k"] == k and all(key in x for key in keys), x
    assert x["vertices"] >= 4 and x["faces"] >= 4 and x["vertices"] - x["edges"] + x["faces"] == 2, x
    assert x["L"] >= x["I"] >= x["S"] > 0 and x["volume"] > 0, x
    assert 0 < x["elongation"] <= 1 and 0 < x["flatness"] <= 1, x
for key in keys: close(d["mean"][key], sum(x[key] for x in s) / 3)'
}

case_voronoi_table() {
  expect_ok voronoi --count 2 --seed 5
  grep -Eq '^ +k +vertices +edges +faces +volume +L +I +S +elongation +flatness$' out || fail "no header: $(cat out)"
  grep -Eq '^ +1 ' out || fail "no row k = 1: $(cat out)"
  grep -Eq '^mean ' out || fail "no mean row: $(cat out)"
}

case_voronoi_bad_count() {
  expect_error "--count" voronoi --count 0
  expect_error "--radius-fraction" voronoi --radius-fraction -0.1
  expect_error "--seed" voronoi --seed -1
}

case_bench_needs_subcommand() { expect_error "subcommand" bench; }

case_bench_bad_pairs() {
  expect_error "--pairs" bench narrowphase --pairs 0
  expect_error "--revisits" bench narrowphase --revisits 0
}

case_bench_json() {
  expect_ok bench narrowphase --pairs 30 --revisits 3 --json
  check_json '
for k in ("reference_apart_ns", "fast_apart_ns", "reference_touching_ns", "fast_touching_ns", "vertices"):
    assert d[k] > 0, k
assert 15 <= d["vertices"] <= 30, d["vertices"]
assert d["fast_apart_ns"] < d["reference_apart_ns"]
assert d["contacts_per_touching_pair"] >= 1'
}

# write_deck FILE: a small valid `polydem run` deck (one granite sphere above a steel floor in a
# 0.1 m box). $density, $particles (the [[particles]] tables) and $time (the [time] body) replace
# its parts when set.
write_deck() {
  local p t
  p=${particles:-$'[[particles]]\nshape = "ball"\nmaterial = "granite"\nposition = [0.05, 0.05, 0.03]'}
  t=${time:-$'dt = 1.0e-6\nsteps = 20'}
  cat >"$1" <<TOML
# cli test deck
[materials.granite]
density = ${density:-2600.0}
shear_modulus = 2.0e10
poisson = 0.25
friction = 0.5
restitution = 1.0

[shapes.ball]
kind = "sphere"
radius = 0.01

$p

[walls.floor]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "granite"

[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.1, 0.1, 0.1]

[physics]
gravity = [0.0, 0.0, -9.81]

[time]
$t

[output]
every_steps = 5
TOML
}

# check_h5 CODE: runs CODE in python with h5py imported.
check_h5() {
  "$python" - "$1" <<'PY' || fail "HDF5 check failed"
import sys
import h5py
import numpy as np
exec(sys.argv[1])
PY
}

# expect_nothing_written DIR: a rejected run leaves no output directory behind.
expect_nothing_written() { [[ ! -e $1 ]] || fail "the rejected run wrote $1: $(ls -R "$1")"; }

case_run_settle_short() {
  expect_ok run "$source_dir/run/examples/settle.toml" --set time.end=0.01 -o "$work/settle"
  [[ ! -s err ]] || fail "stderr not empty: $(cat err)"
  for f in out settle/log.txt; do
    grep -Eq '^polydem [0-9]+\.[0-9]+\.[0-9]+ \(.+\) — run .*settle\.toml$' "$f" || fail "$f: no version banner"
    grep -Eq '^time step  dt = [0-9.e+-]+ s = [0-9.]+ x critical [0-9.e+-]+ s \(Rayleigh' "$f" || fail "$f: no time step line"
    grep -q -- '^---- resolved deck ----$' "$f" || fail "$f: no resolved deck"
    grep -Eq '^end = 0\.01$' "$f" || fail "$f: the resolved deck lacks the override end = 0.01"
    grep -Eq '^\[shapes\.stone\]$' "$f" || fail "$f: the resolved deck lacks [shapes.stone]"
    grep -Eq '^ +step +t \(s\) +done +steps/s +ETA +contacts' "$f" || fail "$f: no thermo header"
    grep -q '^phase times' "$f" || fail "$f: no phase-time table"
    for phase in integrate neighbour 'narrow phase' 'contact laws' assembly output total; do
      grep -Eq "^  $phase +[0-9]" "$f" || fail "$f: phase table lacks '$phase'"
    done
  done
  # The last thermo line is at the last step, t = 0.01 s.
  grep -Eq '^ +[0-9]+ +0\.0100[0-9]* +100\.0%' out || fail "no final thermo line at t = 0.01: $(cat out)"
  check_h5 '
s = h5py.File("settle/series.h5", "r")
assert s.attrs["format"] == "polydem-series-1", s.attrs["format"]
assert "end = 0.01" in s.attrs["deck"]
t = s["time"][:]
n = len(t)
assert n >= 3 and np.all(np.diff(t) > 0), t
assert abs(t[-1] - 0.01) < 1e-5 and t[0] == 0, t
assert np.all(np.diff(s["step"][:]) > 0)
assert list(s["probes/gid"][:]) == [0, 1]
for k, w in (("position", 3), ("quaternion", 4), ("velocity", 3), ("force", 3)):
    assert s["probes/" + k].shape == (n, 2, w), (k, s["probes/" + k].shape)
z = s["probes/position"][:, :, 2]
assert np.all(z[-1] < z[0]), z  # falling under gravity
f = h5py.File("settle/final.h5", "r")
assert f.attrs["format"] == "polydem-final-1"
assert list(f["particles/gid"][:]) == list(range(8)), f["particles/gid"][:]
assert f["particles/position"].shape == (8, 3)
assert abs(f.attrs["time"] - t[-1]) < 1e-12'
}

case_run_unknown_key() {
  time=$'dt = 1.0e-6\nsteps = 20\ndtt = 1.0e-6' write_deck deck.toml
  local line
  line=$(grep -n '^dtt = ' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:1: time.dtt: unknown key; valid keys here: dt, dt_fraction, end, steps" \
    run deck.toml -o "$work/o"
  expect_nothing_written "$work/o"
}

case_run_bad_type() {
  density='"heavy"' write_deck deck.toml
  local line
  line=$(grep -n '^density = ' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:" run deck.toml -o "$work/o"
  grep -q "materials.granite.density: expected a number" err || fail "no expected type: $(cat err)"
  expect_nothing_written "$work/o"
}

case_run_overlap() {
  particles=$'[[particles]]\nshape = "ball"\nmaterial = "granite"\nposition = [0.05, 0.05, 0.03]\n\n[[particles]]\nshape = "ball"\nmaterial = "granite"\nposition = [0.05, 0.06, 0.03]' \
    write_deck deck.toml
  local first second
  first=$(grep -n '^\[\[particles\]\]' deck.toml | sed -n 1p | cut -d: -f1)
  second=$(grep -n '^\[\[particles\]\]' deck.toml | sed -n 2p | cut -d: -f1)
  expect_error "deck.toml:$first:1: particles[0] and deck.toml:$second:1: particles[1]: the two particles overlap" \
    run deck.toml -o "$work/o"
  expect_nothing_written "$work/o"
}

case_run_outside_domain() {
  particles=$'[[particles]]\nshape = "ball"\nmaterial = "granite"\nposition = [0.05, 0.12, 0.03]' write_deck deck.toml
  local line
  line=$(grep -n '^\[\[particles\]\]' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:1: particles[0]: the particle at (0.05, 0.12, 0.03) lies outside the domain" \
    run deck.toml -o "$work/o"
  expect_nothing_written "$work/o"
}

case_run_set_override() {
  write_deck deck.toml
  expect_ok run deck.toml -o "$work/a"
  grep -Eq '^time step  dt = 1e-06 s = ' out || fail "banner lacks dt = 1e-06: $(grep 'time step' out)"
  expect_ok run deck.toml --set time.dt=2.5e-7 --set time.steps=8 -o "$work/b"
  grep -Eq '^time step  dt = 2\.5e-07 s = ' out || fail "banner lacks dt = 2.5e-07: $(grep 'time step' out)"
  grep -Eq '^run +8 steps to t = 2e-06 s' out || fail "banner lacks 8 steps: $(grep '^run' out)"
  grep -Eq '^dt = 2\.5e-07$' b/log.txt || fail "resolved deck lacks the overridden dt (shortest form)"
  expect_error "--set time.dt=-1" run deck.toml --set time.dt=-1 -o "$work/c"
  expect_nothing_written "$work/c"
  # A key (and table) the deck leaves out is added; a misspelt one is named with the valid ones.
  expect_ok run deck.toml --set parallel.rebalance_every=100 -o "$work/d"
  grep -Pzq '\[parallel\]\nrebalance_every = 100\n' d/log.txt || fail "resolved deck lacks the added [parallel] key"
  expect_error "--set time.dtt=1e-6: time.dtt: unknown key; valid keys here: " run deck.toml --set time.dtt=1e-6 -o "$work/e"
  expect_nothing_written "$work/e"
}

case_run_unstable() {
  time=$'dt = 1.0e-3\nsteps = 500' write_deck deck.toml
  run run deck.toml -o "$work/u"
  [[ $rc -eq 2 ]] || fail "an unstable run exited with $rc, expected 2; stdout: $(tail -5 out) stderr: $(cat err)"
  grep -Eq '^WARNING: the explicit time step 0\.001 s exceeds the critical step [0-9.e+-]+ s' out ||
    fail "no warning about the critical step: $(head -8 out)"
  for f in out u/log.txt; do
    grep -Eq '^polydem: error: .*gid [0-9]+.* step [0-9]+|^polydem: error: .*step [0-9]+.*gid [0-9]+' "$f" ||
      fail "$f: the diagnostic names no gid and step: $(cat "$f")"
    grep -q 'no final.h5 was written' "$f" || fail "$f: no note on the kept series"
    grep -q '^phase times' "$f" || fail "$f: no phase-time table"
  done
  [[ ! -e u/final.h5 ]] || fail "final.h5 written by an unstable run"
  check_h5 '
s = h5py.File("u/series.h5", "r")
t = s["time"][:]
assert len(t) >= 2 and np.all(np.diff(t) > 0), t
assert len(s["step"][:]) == len(t) == len(s["ke_trans"][:])'
}

case_run_missing_deck() {
  expect_error "no-such-deck.toml" run no-such-deck.toml -o "$work/o"
  expect_nothing_written "$work/o"
}

case_plot_series() {
  write_deck "$work/deck.toml"
  expect_ok run "$work/deck.toml" -o "$work/o"
  "$python" "$source_dir/tools/post/plot_series.py" "$work/o/series.h5" -o "$work/o/plot.png" >out 2>err ||
    fail "plot_series failed: $(cat err)"
  head -c 8 "$work/o/plot.png" | od -An -tx1 | grep -q "89 50 4e 47" || fail "plot.png is not a PNG"
  rc=0
  "$python" "$source_dir/tools/post/plot_series.py" "$work/deck.toml" >out 2>err || rc=$?
  [[ $rc -ne 0 ]] || fail "a non-HDF5 input was accepted"
  grep -q "plot_series: cannot read" err || fail "no clear error for a bad input: $(cat err)"
}

# write_ballast_deck FILE: a tiny ballast deck after tests/regression/small_bed.toml (40 stones of
# 5 templates, a 2 cm bed on a periodic 0.3 x 0.3 m floor, packs in a few seconds), with
# [sleeper] and [load] for `polydem run`. $bed_hi (domain.hi), $bed_gradation (the gradation
# line), $bed_count, $bed_thickness replace its parts when set; bed_sleeper=no leaves out
# [sleeper] and [load].
write_ballast_deck() {
  cat >"$1" <<TOML
# cli test ballast deck
[materials.ballast]
density = 2600.0
shear_modulus = 2.0e10
poisson = 0.3
friction = 0.5
restitution = 0.5

[walls.floor]
material = "ballast"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[domain]
lo = [0.0, 0.0, 0.0]
hi = ${bed_hi:-[0.3, 0.3, 1.0]}
periodic = [true, true, false]

[physics]
gravity = [0.0, 0.0, -9.81]

[time]
dt_fraction = 0.5

[ballast]
material = "ballast"
${bed_gradation:-gradation = \"TBT2140-special\"}
count = ${bed_count:-40}
shapes = 5
seed = 2

[packing]
thickness = ${bed_thickness:-0.02}

[output]
every_time = 0.001
thermo_seconds = 5
TOML
  [[ ${bed_sleeper:-yes} == no ]] || cat >>"$1" <<'TOML'

[sleeper]
size = [0.1, 0.3, 0.1]
mass = 10.0
material = "ballast"

[load]
min = 300.0
max = 3000.0
frequency = 10.0
ramp = 0.02
settle = 0.03
cycles = 2
TOML
}

case_pack_not_ballast() {
  write_deck deck.toml
  expect_error "deck.toml: \`polydem pack\` needs a [ballast] deck" pack deck.toml -o "$work/o"
  expect_nothing_written "$work/o"
}

# 40 stones do not fit in a column under z = 0.1 m: the error names domain.hi[2] and a height.
case_pack_column_too_tall() {
  bed_hi='[0.3, 0.3, 0.1]' write_ballast_deck deck.toml
  local line
  line=$(grep -n '^\[ballast\]' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:1: ballast: the 40 stones stand in a column" pack deck.toml -o "$work/o"
  grep -qF "above the domain's top domain.hi[2] = 0.1 m" err || fail "no domain.hi[2]: $(cat err)"
  grep -Eq 'raise it to at least [0-9]+\.[0-9]{2} m' err || fail "no suggested height: $(cat err)"
  local h
  h=$(sed -nE 's/.*raise it to at least ([0-9.]+) m.*/\1/p' err)
  "$python" -c "import sys; sys.exit(not 0.1 < float('$h') < 10)" || fail "implausible suggested height $h m"
  [[ ! -e o/packing.h5 ]] || fail "packing.h5 written by a rejected pack"
}

# 40 stones cannot make a 0.3 m bed: after deposition, the error names packing.thickness and a count.
case_pack_bed_too_thin() {
  bed_thickness=0.3 write_ballast_deck deck.toml
  local line
  line=$(grep -n '^\[packing\]' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:1: packing: the deposited bed is" pack deck.toml -o "$work/o"
  grep -qF "below packing.thickness = 0.3 m" err || fail "no packing.thickness: $(cat err)"
  grep -Eq 'raise ballast\.count \(about [0-9]+ stones would do\)' err || fail "no suggested count: $(cat err)"
  local n
  n=$(sed -nE 's/.*\(about ([0-9]+) stones would do\).*/\1/p' err)
  [[ $n -gt 40 ]] || fail "suggested count $n is not above the deck's 40"
  [[ ! -e o/packing.h5 ]] || fail "packing.h5 written by a rejected pack"
}

case_pack_bad_gradation() {
  bed_gradation='gradation = "EN13450"' write_ballast_deck deck.toml
  local line
  line=$(grep -n '^\[ballast\]' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:1: ballast.gradation: no gradation \"EN13450\"; the shipped gradations are: " \
    pack deck.toml -o "$work/o"
  for name in EN13450-31.5/63-A TBT2140-special TBT2140-first TBT2140-first-existing; do
    grep -qF -- "$name" err || fail "the shipped $name is not listed: $(cat err)"
  done
  expect_nothing_written "$work/o"
}

case_pack_tiny_ok() {
  write_ballast_deck deck.toml
  expect_ok pack deck.toml -o "$work/o"
  [[ -s o/packing.h5 ]] || fail "no packing.h5"
  grep -Eq '^packing: [0-9]+ stones, [0-9.]+ kg, thickness [0-9.]+ m \(target 0\.02 m\), porosity 0\.[0-9]{3}$' o/log.txt ||
    fail "no porosity line in log.txt: $(cat o/log.txt)"
  grep -Eq '^packing: quasi-static after ' o/log.txt || fail "no quasi-static line in log.txt"
  grep -Eq '^pack: stone shapes: mean elongation I/L 0\.[5-9][0-9]{2}, flatness S/I 0\.[5-9][0-9]{2} \(Zingg; ballast\.stretch \[1, 1, 1\]\)$' \
    o/log.txt || fail "no stone shapes line in log.txt: $(grep '^pack:' o/log.txt)"
  # Each stage (deposit, settle, three stiffening steps from G x 0.01, relax) ends with its own phase
  # table and its neighbour-list builds.
  [[ $(grep -Ec '^pack: stiffening to G x (0\.03162|0\.1|0\.3162), dt = ' o/log.txt) -eq 3 ]] ||
    fail "not three stiffening steps in log.txt: $(grep -E '^pack' o/log.txt)"
  [[ $(grep -c '^phase times' o/log.txt) -eq 6 && $(grep -Ec '^  total +[0-9]' o/log.txt) -eq 6 ]] ||
    fail "not one phase table per packing stage in log.txt: $(grep -E '^(pack |phase|  total)' o/log.txt)"
  grep -Eq '^  [0-9.e+]+ particle-steps/s, [0-9]+ neighbour-list builds$' o/log.txt || fail "no neighbour-list builds line"
  grep -Eq '^packing: gradation +sieve \(mm\) +target passing \(%\) +achieved \(%\)$' o/log.txt ||
    fail "no achieved-gradation header in log.txt"
  [[ $(grep -Ec '^packing: +[0-9]+\.[0-9] +[0-9]+\.[0-9] +[0-9]+\.[0-9]$' o/log.txt) -ge 2 ]] ||
    fail "fewer than two sieve rows in log.txt: $(grep '^packing:' o/log.txt)"
  grep -q "^packing in $work/o/packing.h5$" o/log.txt || fail "log.txt does not name packing.h5"
  local n
  n=$(sed -nE 's/^packing: ([0-9]+) stones, .*/\1/p' o/log.txt)
  check_h5 "
p = h5py.File('o/packing.h5', 'r')
assert p.attrs['format'] == 'polydem-packing-1', p.attrs['format']
assert p['report'].attrs['count'] == $n == len(p['stones/gid']), ($n, len(p['stones/gid']))
assert 0 < $n <= 40
z = p['stones/position'][:, 2]
assert np.all(z > 0) and np.all(z <= 0.02), z"
}

case_pack_not_quasi_static() {
  # A deposit cut short: the error names the key to raise, the thresholds and the fastest stone.
  write_ballast_deck deck.toml
  expect_error "packing: the deposit stage did not become quasi-static within packing.max_time = 0.01 s" \
    pack deck.toml -o "$work/o" --set packing.max_time=0.01
  grep -Eq 'threshold max_speed = [0-9.e+-]+; KE/stone [0-9.e+-]+ J, threshold max_ke = [0-9.e+-]+; [1-9][0-9]* stone\(s\) at or above max_speed, the fastest gid [0-9]+ at \([0-9.-]+, [0-9.-]+, [0-9.-]+\) m\): raise max_time or the thresholds' err ||
    fail "the error lacks the thresholds or the fastest stone: $(cat err)"
  [[ ! -e o/packing.h5 ]] || fail "a failed packing wrote packing.h5"
}

case_run_packing_not_ballast() {
  write_deck deck.toml
  printf 'not a packing\n' >x.h5
  expect_error "--packing x.h5: deck.toml is not a ballast deck (it has no [ballast] table)" \
    run deck.toml --packing x.h5 -o "$work/o"
  expect_nothing_written "$work/o"
}

case_run_packing_wrong_box() {
  write_ballast_deck deck.toml
  expect_ok pack deck.toml -o "$work/p"
  bed_hi='[0.25, 0.3, 1.0]' write_ballast_deck narrow.toml
  expect_error "--packing $work/p/packing.h5: packed in a box [0, 0.3] along x (periodic: true), but the deck's domain is [0, 0.25]" \
    run narrow.toml --packing "$work/p/packing.h5" -o "$work/o"
  [[ ! -e o/series.h5 ]] || fail "series.h5 written by a rejected run"
}

case_run_packing_missing_file() {
  write_ballast_deck deck.toml
  expect_error "no-such-packing.h5" run deck.toml --packing no-such-packing.h5 -o "$work/o"
  grep -qF -- "--packing" err || fail "the error does not name --packing: $(cat err)"
  expect_nothing_written "$work/o"
}

case_run_packing_corrupt() {
  write_ballast_deck deck.toml
  printf 'this is not an HDF5 file\n' >corrupt.h5
  expect_error "corrupt.h5" run deck.toml --packing corrupt.h5 -o "$work/o"
  expect_nothing_written "$work/o"
}

case_run_ballast_needs_sleeper() {
  bed_sleeper=no write_ballast_deck deck.toml
  local line
  line=$(grep -n '^\[ballast\]' deck.toml | cut -d: -f1)
  expect_error "deck.toml:$line:1: ballast: \`polydem run\` loads a bed: it needs [sleeper] and [load] (\`polydem pack\` packs a deck without them)" \
    run deck.toml -o "$work/o"
  expect_nothing_written "$work/o"
}

# polydem info on the final.h5 and series.h5 of a short run: aligned key: value lines, the deck
# only with --deck, exit status 0.
case_info_run_outputs() {
  write_deck deck.toml
  expect_ok run deck.toml -o "$work/o"
  expect_ok info o/final.h5
  [[ ! -s err ]] || fail "stderr not empty: $(cat err)"
  grep -Eq '^file: +o/final\.h5$' out || fail "no file line: $(cat out)"
  grep -Eq '^format: +polydem-final-1 \(final state\)$' out || fail "no format line: $(cat out)"
  grep -Eq '^step: +20$' out || fail "no step line: $(cat out)"
  grep -Eq '^time: +2e-05 s$' out || fail "no time line: $(cat out)"
  grep -Eq '^particles: +1$' out || fail "no particles line: $(cat out)"
  grep -Eq '^deck: +[0-9]+ lines \(--deck prints the resolved deck\)$' out || fail "no deck hint: $(cat out)"
  grep -Eq '^usable: +yes$' out || fail "no usable line: $(cat out)"
  grep -q '^\[time\]$' out && fail "the deck is printed without --deck: $(cat out)"
  local col
  col=$(sed -nE 's/^(format: +).*/\1/p' out | wc -c)
  [[ $(sed -nE 's/^(particles: +).*/\1/p' out | wc -c) -eq $col ]] || fail "values not aligned: $(cat out)"
  expect_ok info o/final.h5 --deck
  grep -q '^---- resolved deck ----$' out || fail "no deck header: $(cat out)"
  grep -Eq '^steps = 20$' out || fail "the deck lacks steps = 20: $(cat out)"
  grep -q '^---- end of deck ----$' out || fail "no end of deck: $(cat out)"
  expect_ok info o/series.h5
  grep -Eq '^format: +polydem-series-1 \(series\)$' out || fail "no series format line: $(cat out)"
  grep -Eq '^rows: +[0-9]+$' out || fail "no rows line: $(cat out)"
  grep -Eq '^time range: +0 to 2e-05 s$' out || fail "no time range line: $(cat out)"
  grep -Eq '^probes: +[0-9]+( \(gids [0-9, .]+\))?$' out || fail "no probes line: $(cat out)"
  grep -Eq '^sleeper: +no$' out || fail "no sleeper line: $(cat out)"
}

# polydem info on what is not a polydem file: exit status 1 and a message naming the file.
case_info_bad_files() {
  printf 'not an HDF5 file\n' >notes.txt
  expect_error "notes.txt: is not an HDF5 file" info notes.txt
  expect_error "no-such.h5: does not exist" info no-such.h5
  check_h5 'h5py.File("foreign.h5", "w").attrs["format"] = "netcdf-4"'
  expect_error "foreign.h5: not a polydem file (format attribute 'netcdf-4'" info foreign.h5
  [[ ! -s out ]] || fail "stdout not empty for a foreign file: $(cat out)"
  write_deck deck.toml
  expect_ok run deck.toml -o "$work/o"
  head -c 2000 o/final.h5 >short.h5
  expect_error "short.h5: is an HDF5 file that HDF5 cannot open (truncated or damaged?)" info short.h5
}

# polydem restart: bad input is a clear error naming what is wrong, writing nothing.
case_restart_bad_input() {
  expect_error "restart no-such-dir: no such run directory or checkpoint file" restart no-such-dir
  mkdir empty
  expect_error "no checkpoint in empty/checkpoints" restart empty
  [[ ! -e empty/log.txt ]] || fail "a failed restart wrote a log"
  expect_ok run "$source_dir/run/examples/settle.toml" --set time.end=0.002 -o "$work/s"
  compgen -G "s/checkpoints/ckpt_*.h5" >/dev/null || fail "no checkpoint at the end of the run: $(ls s/checkpoints)"
  expect_error "--until 0.001: the checkpoint s/checkpoints/ckpt_" restart s --until 0.001
  # --walltime: HH:MM:SS, named when malformed (CLI11: exit status 105 for a validation error).
  run run "$source_dir/run/examples/settle.toml" --walltime 1:xx -o "$work/w"
  [[ $rc -ne 0 ]] && grep -qF -- "--walltime" err && grep -qF "is not HH:MM:SS" err || fail "bad --walltime: rc $rc, $(cat err)"
  # A finished run extended with --until: it continues from its last checkpoint to the new end.
  expect_ok restart s --until 0.004
  grep -q "^restart    from s/checkpoints/ckpt_" out || fail "no restart line: $(cat out)"
  grep -Eq '^ +[0-9]+ +0\.004[0-9]* +100\.0%' out || fail "the extended run did not reach t = 0.004: $(tail -20 out)"
}

declare -F "case_$case_name" >/dev/null || fail "unknown case"
"case_$case_name"
echo "PASS [$case_name]"
