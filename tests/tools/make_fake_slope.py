#!/usr/bin/python3
"""Write a synthetic packing and synthetic infinite-slope runs (the formats of docs/output.md) for
testing tools/post/slope_profile.py and tools/slope_test.sh.

    /usr/bin/python3 tests/tools/make_fake_slope.py packing PACKING.h5
    /usr/bin/python3 tests/tools/make_fake_slope.py run RUN_DIR --packing PACKING.h5
        [--gravity "[gx, gy, gz]"] [--shear 0.1] [--rise 0.0] [--ke-rising] [--drop GID]

The packing holds 50 stones in a 0.7 x 0.3 m box periodic in x and y, ten at each of the heights
0, 0.1, 0.2, 0.3 and 0.4 m, gids 100, 103, ... in a shuffled order. A run moves every stone by
shear * z along gravity's horizontal direction and by rise up, wraps it into the box (stones near
x = 0.7 cross the boundary), and lists the stones in another order with a sleeper (gid 1) after
them: final.h5 with the run's deck (its gravity and domain) and series.h5 with a kinetic energy
that falls over the run, or rises with --ke-rising. --drop leaves one stone out.

Uses Debian's python3-h5py and python3-numpy (run with /usr/bin/python3).
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np

LENGTH = np.array([0.7, 0.3])
HEIGHTS = [0.0, 0.1, 0.2, 0.3, 0.4]


def write_packing(path):
    rng = np.random.default_rng(7)
    n = 10 * len(HEIGHTS)
    x = np.column_stack([rng.uniform(0, 0.7, n), rng.uniform(0, 0.3, n), np.repeat(HEIGHTS, 10)])
    x[:10, 0] = np.linspace(0.66, 0.699, 10)  # the lowest: at the far x end ...
    x[40:, 0] = np.linspace(0.60, 0.699, 10)  # ... and the highest, which cross it
    gid = 100 + 3 * rng.permutation(n)
    with h5py.File(path, "w") as f:
        f["stones/gid"] = gid
        f["stones/position"] = x


def write_run(args):
    gravity = json.loads(args.gravity)
    with h5py.File(args.packing, "r") as f:
        gid, x = f["stones/gid"][()], f["stones/position"][()]
    down = np.array(gravity[:2], dtype=float)
    down = down / np.linalg.norm(down) if np.linalg.norm(down) > 0 else np.array([1.0, 0.0])
    moved = x.copy()
    moved[:, :2] += args.shear * x[:, 2:3] * down
    moved[:, :2] = np.mod(moved[:, :2], LENGTH)
    moved[:, 2] += args.rise
    order = np.random.default_rng(11).permutation(len(gid))
    keep = [i for i in order if gid[i] != args.drop]
    os.makedirs(args.run_dir, exist_ok=True)
    deck = (
        "[domain]\nlo = [0.0, 0.0, 0.0]\nhi = [0.7, 0.3, 2.0]\nperiodic = [true, true, false]\n\n"
        f"[physics]\ngravity = [{gravity[0]!r}, {gravity[1]!r}, {gravity[2]!r}]\n"
    )
    with h5py.File(os.path.join(args.run_dir, "final.h5"), "w") as f:
        f.attrs["deck"] = deck
        f["particles/gid"] = np.append(gid[keep], 1)
        f["particles/position"] = np.vstack([moved[keep], [[0.35, 0.15, 0.6]]])
    t = np.linspace(0, 0.35, 36)
    ke = 1e-3 * (1 + t) if args.ke_rising else 1e-3 * np.exp(-10 * t)
    with h5py.File(os.path.join(args.run_dir, "series.h5"), "w") as f:
        f["time"] = t
        f["ke_trans"] = 0.9 * ke
        f["ke_rot"] = 0.1 * ke


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    p = sub.add_parser("packing")
    p.add_argument("path")
    r = sub.add_parser("run")
    r.add_argument("run_dir")
    r.add_argument("--packing", required=True)
    r.add_argument("--gravity", default="[4.905, 0.0, -8.495709211705]")
    r.add_argument("--shear", type=float, default=0.1)
    r.add_argument("--rise", type=float, default=0.0)
    r.add_argument("--ke-rising", action="store_true")
    r.add_argument("--drop", type=int, default=-1)
    args = parser.parse_args(argv)
    if args.what == "packing":
        write_packing(args.path)
    else:
        write_run(args)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
