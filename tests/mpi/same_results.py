#!/usr/bin/python3
"""Exits 0 when two run directories hold the same results bit for bit: every dataset and attribute
of final.h5 and series.h5 (and packing.h5 when present), and cycles.csv byte for byte. Used by the
mpi tests to compare runs on different numbers of ranks (DESIGN.md §4).

    same_results.py [--except-deck] DIR_A DIR_B

--except-deck: the resolved deck attributes may differ (runs with other [parallel] settings).
"""
import sys
from pathlib import Path

import h5py
import numpy as np


def items(f):
    out = {}

    def visit(name, obj):
        out[name] = obj

    f.visititems(visit)
    return out


EXCEPT_DECK = False


def same_attrs(a, b, where, errors):
    if set(a.attrs) != set(b.attrs):
        errors.append(f"{where}: attributes {sorted(a.attrs)} vs {sorted(b.attrs)}")
        return
    for k in a.attrs:
        if EXCEPT_DECK and k == "deck":
            continue
        x, y = a.attrs[k], b.attrs[k]
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            x, y = np.asarray(x), np.asarray(y)
            if x.shape != y.shape or x.tobytes() != y.tobytes():
                errors.append(f"{where}: attribute {k} differs")
        elif x != y and not (isinstance(x, float) and np.isnan(x) and np.isnan(y)):
            errors.append(f"{where}: attribute {k}: {str(x)[:80]!r}... vs {str(y)[:80]!r}...")


def compare_h5(pa, pb, errors):
    with h5py.File(pa, "r") as fa, h5py.File(pb, "r") as fb:
        same_attrs(fa, fb, f"{pa.name}:/", errors)
        ia, ib = items(fa), items(fb)
        if set(ia) != set(ib):
            errors.append(f"{pa.name}: objects differ: {sorted(set(ia) ^ set(ib))}")
        for name in sorted(set(ia) & set(ib)):
            a, b = ia[name], ib[name]
            same_attrs(a, b, f"{pa.name}:/{name}", errors)
            if isinstance(a, h5py.Dataset):
                x, y = a[()], b[()]
                if a.shape != b.shape or a.dtype != b.dtype:
                    errors.append(f"{pa.name}:/{name}: shape/type {a.shape} {a.dtype} vs {b.shape} {b.dtype}")
                elif np.asarray(x).dtype == object:  # variable-length strings: compare the values
                    if np.asarray(x).tolist() != np.asarray(y).tolist():
                        errors.append(f"{pa.name}:/{name}: values differ")
                elif np.asarray(x).tobytes() != np.asarray(y).tobytes():
                    xa, ya = np.asarray(x), np.asarray(y)
                    where = np.argwhere(xa != ya) if xa.dtype.kind in "fiu" else []
                    first = f" first at {tuple(where[0])}: {xa[tuple(where[0])]!r} vs {ya[tuple(where[0])]!r}" if len(where) else ""
                    errors.append(f"{pa.name}:/{name}: values differ{first}")


def compare_dirs(a, b):
    """The differences between run directories a and b (empty: the same results)."""
    errors = []
    names = ["final.h5", "series.h5", "packing.h5", "cycles.csv"]
    compared = 0
    for n in names:
        pa, pb = a / n, b / n
        if not pa.exists() and not pb.exists():
            continue
        if pa.exists() != pb.exists():
            errors.append(f"{n}: only in {a if pa.exists() else b}")
            continue
        compared += 1
        if n.endswith(".csv"):
            if pa.read_bytes() != pb.read_bytes():
                errors.append(f"{n}: differs")
        else:
            compare_h5(pa, pb, errors)
    if compared < 2:
        errors.append(f"expected at least final.h5 and series.h5 in {a} and {b}")
    return errors, compared


def main():
    global EXCEPT_DECK
    args = sys.argv[1:]
    if args and args[0] == "--except-deck":
        EXCEPT_DECK = True
        args = args[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    a, b = Path(args[0]), Path(args[1])
    errors, compared = compare_dirs(a, b)
    for e in errors:
        print(e)
    print(f"{'DIFFERENT' if errors else 'same'}: {a} vs {b} ({compared} files)")
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
