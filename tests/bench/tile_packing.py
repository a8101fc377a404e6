#!/usr/bin/python3
"""Tiles a packing.h5 periodically in x and y: NX x NY copies of the bed side by side, gids
renumbered copy by copy, the box and the report's count and mass scaled (porosity and thickness
are unchanged). A large bed for the strong-scaling benchmark (docs/performance.md § Parallel):

    tile_packing.py IN.h5 OUT.h5 --nx 4 --ny 2

The tiled bed needs a deck whose domain is the tiled box, e.g.
    --set 'domain.hi=[2.8, 0.6, 9.0]' --set 'sleeper.size=[0.3, 0.6, 0.2]'
"""
import argparse
import shutil

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inp")
    ap.add_argument("out")
    ap.add_argument("--nx", type=int, default=2)
    ap.add_argument("--ny", type=int, default=1)
    a = ap.parse_args()
    if a.nx < 1 or a.ny < 1:
        ap.error("--nx and --ny must be >= 1")
    shutil.copyfile(a.inp, a.out)
    with h5py.File(a.out, "r+") as f:
        lo, hi = np.array(f["box"].attrs["lo"]), np.array(f["box"].attrs["hi"])
        if not (f["box"].attrs["periodic"][0] and f["box"].attrs["periodic"][1]):
            raise SystemExit(f"{a.inp}: the box must be periodic in x and y to tile it")
        length = hi - lo
        s = f["stones"]
        cols = {k: s[k][()] for k in s}
        n = len(cols["gid"])
        order = np.argsort(cols["gid"], kind="stable")
        tiled = {k: [] for k in cols}
        for j in range(a.ny):
            for i in range(a.nx):
                copy = len(tiled["gid"])
                shift = np.array([i * length[0], j * length[1], 0.0])
                tiled["gid"].append(np.arange(n, dtype=cols["gid"].dtype) + copy * n)
                tiled["position"].append(cols["position"][order] + shift)
                for k in ("quaternion", "scale", "shape"):
                    tiled[k].append(cols[k][order])
        for k in cols:
            units = s[k].attrs.get("units")
            del s[k]
            d = s.create_dataset(k, data=np.concatenate(tiled[k]))
            if units is not None:
                d.attrs["units"] = units
        f["box"].attrs["hi"] = lo + length * np.array([a.nx, a.ny, 1.0])
        r = f["report"]
        copies = a.nx * a.ny
        r.attrs["count"] = r.attrs["count"] * copies
        r.attrs["mass"] = r.attrs["mass"] * copies
    print(f"{a.out}: {n * a.nx * a.ny} stones ({a.nx} x {a.ny} copies of {a.inp}), box hi = {lo + length * [a.nx, a.ny, 1]}")


main()
