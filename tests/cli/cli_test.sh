#!/usr/bin/env bash
# cli_test.sh POLYDEM CASE: one command-line test of the polydem executable, run in a scratch
# directory. tests/cli/CMakeLists.txt registers every case below with ctest (label cli).
# JSON output is checked with python3 ($PYTHON): check_json CODE runs CODE with d = the parsed
# stdout (which must be exactly one JSON value) and close(actual, expected) for floats.
set -euo pipefail

polydem=$1
case_name=$2
python=${PYTHON:-/usr/bin/python3}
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

declare -F "case_$case_name" >/dev/null || fail "unknown case"
"case_$case_name"
echo "PASS [$case_name]"
