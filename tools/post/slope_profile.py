#!/usr/bin/python3
"""Read infinite-slope runs (tools/slope_test.sh): how far each run's stones moved down the slope.

    /usr/bin/python3 tools/post/slope_profile.py PACKING RUN_DIR [RUN_DIR ...] [-o OUT_DIR] [--bands 5]

PACKING is the packing.h5 the runs started from, each RUN_DIR a finished `polydem run` of it with
gravity tilted (its final.h5, and series.h5 for the kinetic energy). The slope angle of a run is
that of its gravity, θ = atan(|g_horizontal| / -g_z), read from the deck stored in final.h5; the
downslope direction is g's horizontal part. Displacements are taken across periodic boundaries
(the shortest image along each periodic axis) and binned by each stone's height in the packing.
Writes OUT_DIR/slope.txt (one row per run, by θ: mean displacement, that of the lowest and of the
highest band, mean rise, the last kinetic energy and whether it was rising over the last third of
the run) and OUT_DIR/slope.png (the profiles; displacement and energy against θ). OUT_DIR defaults
to the first RUN_DIR's parent. docs/ballast.md §9 reads them: a bed that keeps flowing stands
steeper than its friction angle.

Uses Debian's python3-h5py, python3-numpy and python3-matplotlib (run with /usr/bin/python3).
"""
import argparse
import math
import os
import sys
import tomllib

import h5py
import numpy as np


class InputError(Exception):
    pass


def open_h5(path, what):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file ({what})")
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise InputError(f"cannot read {path}: {e}") from None


def dataset(f, path, name):
    if name not in f:
        raise InputError(f"{path} has no {name}")
    return f[name][()]


def read_packing(path):
    with open_h5(path, "the packing the runs started from") as f:
        gid = dataset(f, path, "stones/gid")
        x = dataset(f, path, "stones/position")
    return gid, x


def deck_of(f, path):
    text = f.attrs.get("deck")
    if text is None:
        raise InputError(f"{path} has no deck attribute")
    try:
        return tomllib.loads(text.decode() if isinstance(text, bytes) else str(text))
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{path}: its deck is not valid TOML: {e}") from None


def slope_of(deck, path):
    g = deck.get("physics", {}).get("gravity")
    if not isinstance(g, list) or len(g) != 3:
        raise InputError(f"{path}: its deck has no physics.gravity of 3 numbers")
    gh = math.hypot(g[0], g[1])
    if not (g[2] < 0):
        raise InputError(f"{path}: physics.gravity = {g}: expected a downward z component")
    theta = math.degrees(math.atan2(gh, -g[2]))
    down = np.array([g[0] / gh, g[1] / gh, 0.0]) if gh > 0 else np.array([1.0, 0.0, 0.0])
    return theta, down


def periods(deck):
    dom = deck.get("domain", {})
    lo, hi, per = dom.get("lo", [0, 0, 0]), dom.get("hi", [0, 0, 0]), dom.get("periodic", [False] * 3)
    return [hi[k] - lo[k] if per[k] else 0.0 for k in range(3)]


def kinetic_energy(run_dir):
    path = os.path.join(run_dir, "series.h5")
    with open_h5(path, "the run's series") as f:
        t = dataset(f, path, "time")
        ke = dataset(f, path, "ke_trans") + dataset(f, path, "ke_rot")
    if len(t) == 0:
        raise InputError(f"{path} has no rows")
    earlier = ke[np.searchsorted(t, t[0] + (t[-1] - t[0]) * 2 / 3)]
    return float(ke[-1]), "rising" if ke[-1] > earlier else "falling"


def read_run(run_dir, gid0, x0, bands):
    path = os.path.join(run_dir, "final.h5")
    with open_h5(path, "a finished run writes it") as f:
        deck = deck_of(f, path)
        gid = dataset(f, path, "particles/gid")
        x = dataset(f, path, "particles/position")
    theta, down = slope_of(deck, path)
    where = {int(g): i for i, g in enumerate(gid)}
    missing = [int(g) for g in gid0 if int(g) not in where]
    if missing:
        raise InputError(f"{path} lacks {len(missing)} of the packing's stones (gid {missing[0]}, ...)")
    d = x[[where[int(g)] for g in gid0]] - x0
    for k, length in enumerate(periods(deck)):
        if length > 0:
            d[:, k] -= length * np.round(d[:, k] / length)
    along = d @ down
    z0 = x0[:, 2]
    edges = np.linspace(z0.min(), z0.max(), bands + 1)
    band = np.clip(np.searchsorted(edges, z0, side="right") - 1, 0, bands - 1)
    profile = np.array([along[band == b].mean() if np.any(band == b) else np.nan for b in range(bands)])
    ke, trend = kinetic_energy(run_dir)
    return {
        "dir": run_dir,
        "theta": theta,
        "mean": along.mean(),
        "rise": d[:, 2].mean(),
        "profile": profile,
        "heights": 0.5 * (edges[:-1] + edges[1:]),
        "ke": ke,
        "trend": trend,
    }


def table(runs):
    lines = [
        f"{'theta_deg':>9} {'mean_mm':>9} {'bottom_mm':>9} {'top_mm':>9} {'rise_mm':>9} {'ke_end_J':>11} trend   run"
    ]
    for r in runs:
        lines.append(
            f"{r['theta']:9.2f} {1e3 * r['mean']:9.2f} {1e3 * r['profile'][0]:9.2f} {1e3 * r['profile'][-1]:9.2f} "
            f"{1e3 * r['rise']:9.2f} {r['ke']:11.3e} {r['trend']:<8}{r['dir']}"
        )
    return "\n".join(lines) + "\n"


def plot(runs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    for r in runs:
        a.plot(1e3 * r["profile"], 1e3 * r["heights"], "o-", label=f"θ = {r['theta']:.1f}°")
    a.set_xlabel("displacement down the slope (mm)")
    a.set_ylabel("height in the packing (mm)")
    a.legend()
    theta = [r["theta"] for r in runs]
    b.plot(theta, [1e3 * r["mean"] for r in runs], "o-", color="C0")
    b.set_xlabel("slope angle θ (°)")
    b.set_ylabel("mean displacement (mm)", color="C0")
    c = b.twinx()
    c.semilogy(theta, [max(r["ke"], 1e-12) for r in runs], "s--", color="C3")
    c.set_ylabel("kinetic energy at the end (J)", color="C3")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("packing", help="the packing.h5 the runs started from")
    parser.add_argument("runs", nargs="+", help="run directories (final.h5, series.h5)")
    parser.add_argument("-o", "--out", help="output directory (default: the first run's parent)")
    parser.add_argument("--bands", type=int, default=5, help="height bands of the profile (default 5)")
    args = parser.parse_args(argv)
    if args.bands < 1:
        parser.error(f"--bands must be at least 1, got {args.bands}")
    try:
        gid0, x0 = read_packing(args.packing)
        runs = sorted((read_run(r, gid0, x0, args.bands) for r in args.runs), key=lambda r: r["theta"])
    except InputError as e:
        print(f"slope_profile.py: {e}", file=sys.stderr)
        return 1
    out = args.out or os.path.dirname(os.path.abspath(args.runs[0]))
    os.makedirs(out, exist_ok=True)
    text = table(runs)
    with open(os.path.join(out, "slope.txt"), "w") as f:
        f.write(text)
    plot(runs, os.path.join(out, "slope.png"))
    sys.stdout.write(text)
    print(f"wrote {os.path.join(out, 'slope.txt')} and {os.path.join(out, 'slope.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
