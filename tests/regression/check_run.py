#!/usr/bin/python3
"""Checks a regression run of tests/regression/small_bed.toml (tests/regression/CMakeLists.txt):

    check_run.py RUN_DIR PACKING_DIR

cycles.csv has the deck's two cycles with a positive permanent settlement (below 50 mm) that does
not fall back in the second cycle by more than the sleeper's vibration at F_min (0.1 mm: the thin
bed locks under the sleeper once seated, and its second cycle adds -0.05 to +0.12 mm, small_bed.toml)
and a finite, positive stiffness of a sane size; series.h5 holds the sleeper and the contact census; the packing
met its thresholds and its achieved gradation is near the target. Exit 1 with the reason otherwise.
"""
import csv
import math
import sys

import h5py
import numpy as np


def fail(msg):
    sys.exit(f"check_run: {msg}")


def main(run, packing):
    with open(f"{run}/cycles.csv") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 2:
        fail(f"expected 2 cycles in {run}/cycles.csv, got {len(rows)}")
    u = [float(r["permanent_mm"]) for r in rows]
    k = [float(r["stiffness_kN_per_mm"]) for r in rows]
    if not (0 < u[0] < 50 and 0 < u[1] < 50 and u[1] >= u[0] - 0.1):
        fail(f"permanent settlement not positive, or falling back by more than 0.1 mm: {u} mm")
    if not all(math.isfinite(x) and 0.05 < x < 1000 for x in k):
        fail(f"stiffness outside (0.05, 1000) kN/mm: {k}")
    if [int(r["cycle"]) for r in rows] != [1, 2]:
        fail("cycles are not numbered 1, 2")
    with h5py.File(f"{run}/series.h5", "r", locking=False) as s:
        z = s["sleeper/z"][:]
        load = s["sleeper/load"][:]
        settlement = s["sleeper/settlement"][:]
        if not (load.max() > 2900 and load[-1] < 400):
            fail(f"load does not reach F_max or end at F_min: max {load.max()}, last {load[-1]}")
        if not np.all(np.isfinite(z)) or z[-1] >= z[0]:
            fail("the sleeper did not settle")
        if not math.isclose(settlement[-1], u[1], rel_tol=0.05, abs_tol=0.05):
            fail(f"last settlement {settlement[-1]} mm vs the last cycle's permanent {u[1]} mm")
        census = s["contacts"]
        total = sum(census[k][-1] for k in ("vertex_edge", "edge_edge", "vertex_face", "face_face"))
        if not (total > 0 and census["coordination"][-1] > 1):
            fail(f"contact census empty or coordination {census['coordination'][-1]} <= 1")
        cyc = s["cycles/permanent"][:]
        if not np.allclose(cyc, u):
            fail(f"/cycles/permanent {cyc} differs from cycles.csv {u}")
    with h5py.File(f"{packing}/packing.h5", "r", locking=False) as p:
        r = p["report"]
        if not (r.attrs["max_speed"] < r.attrs["speed_threshold"] and r.attrs["ke_per_particle"] < r.attrs["ke_threshold"]):
            fail("the packing did not meet its quasi-static thresholds")
        if not (0.2 < r.attrs["porosity"] < 0.6):
            fail(f"porosity {r.attrs['porosity']}")
        err = np.abs(r["achieved_passing"][:] - r["target_passing"][:]).max()
        if err > 0.15:
            fail(f"achieved gradation {err:.3f} from the target at some sieve")
    print(f"check_run: ok: u = {u} mm, M_e = {k} kN/mm")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: check_run.py RUN_DIR PACKING_DIR")
    main(sys.argv[1], sys.argv[2])
