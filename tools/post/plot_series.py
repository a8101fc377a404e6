#!/usr/bin/python3
"""Plot a polydem run's series.h5 (docs/output.md) as PNG: kinetic energies, contacts and the
largest overlap against time, and the probes' heights.

    /usr/bin/python3 tools/post/plot_series.py out/settle/series.h5 [-o out/settle/series.png]

Uses Debian's python3-h5py, python3-numpy and python3-matplotlib (run with /usr/bin/python3).
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("series", help="a series.h5 written by polydem run")
    parser.add_argument("-o", "--output", help="PNG file (default: next to the series, series.png)")
    args = parser.parse_args(argv)
    stem = args.series[: -len(".h5")] if args.series.endswith(".h5") else args.series
    out = args.output or stem + ".png"
    try:
        f = h5py.File(args.series, "r", locking=False)
    except OSError as e:
        sys.exit(f"plot_series: cannot read {args.series}: {e}")
    with f:
        if f.attrs.get("format") != "polydem-series-1":
            sys.exit(f"plot_series: {args.series} is not a polydem series (format attribute {f.attrs.get('format')!r})")
        t = f["time"][:]
        fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
        ax = axes[0, 0]
        ax.semilogy(t, f["ke_trans"][:] + 1e-30, label="translational")
        ax.semilogy(t, f["ke_rot"][:] + 1e-30, label="rotational")
        ax.set_ylabel("kinetic energy (J)")
        ax.legend()
        axes[0, 1].plot(t, f["n_contacts"][:])
        axes[0, 1].set_ylabel("contacts")
        axes[1, 0].plot(t, 1e6 * f["max_overlap"][:])
        axes[1, 0].set_ylabel("largest overlap (µm)")
        ax = axes[1, 1]
        gids = f["probes/gid"][:]
        if len(gids) > 0:
            z = f["probes/position"][:, :, 2]
            for k, g in enumerate(gids):
                ax.plot(t, 1e3 * z[:, k], label=f"gid {g}")
            ax.legend()
        ax.set_ylabel("probe height z (mm)")
        for a in axes[1]:
            a.set_xlabel("time (s)")
        fig.suptitle(args.series)
        fig.tight_layout()
        fig.savefig(out, dpi=110)
    print(f"plot_series: wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
