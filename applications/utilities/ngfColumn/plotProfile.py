#!/usr/bin/python3
"""Plot steady column profiles written by ngfColumn (profile.csv).

    plotProfile.py OUT.png CSV[:label] [CSV[:label] ...] [--title T]

Three panels in the style of Cui et al. Fig. 6: u/sqrt(gH) against z/H on
linear and logarithmic velocity axes, and C_i and mu1bar against z/H.
"""
import argparse
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_profile(path):
    meta = {}
    with open(path) as f:
        lines = f.readlines()
    for r in lines:
        if r.startswith("# ") and ": " in r:
            k, _, v = r[2:].partition(": ")
            meta[k] = v.strip()
    rows = [r for r in lines if not r.startswith("#")]
    reader = csv.DictReader(rows)
    cols = {}
    for row in reader:
        for k, v in row.items():
            cols.setdefault(k, []).append(float(v))
    if "zOverH" not in cols:
        sys.exit(f"plotProfile: {path} is not an ngfColumn profile (no zOverH column)")
    return cols, meta


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("png")
    ap.add_argument("profiles", nargs="+", help="CSV file, optionally CSV:label")
    ap.add_argument("--title", default="")
    args = ap.parse_args()

    tanTheta = None
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(11, 4.2), sharey=True)
    for spec in args.profiles:
        path, _, label = spec.partition(":")
        p, meta = read_profile(path)
        if "theta_deg" in meta:
            tanTheta = math.tan(math.radians(float(meta["theta_deg"])))
        label = label or path
        z, u = p["zOverH"], p["uOverSqrtGH"]
        ax1.plot(u, z, label=label)
        pos = [(ui, zi) for ui, zi in zip(u, z) if ui > 0]
        if pos:
            ax2.semilogx([a for a, _ in pos], [b for _, b in pos], label=label)
        ax3.plot(p["Ci"], z, label=f"C_i {label}")
        ax3.plot(p["mu1bar"], z, "--", label=f"mu1bar {label}")

    if tanTheta is not None:
        ax3.axvline(tanTheta, color="k", lw=0.8, ls=":", label="tan(theta)")
    ax1.set_xlabel("u / sqrt(gH)")
    ax1.set_ylabel("z / H")
    ax2.set_xlabel("u / sqrt(gH) (log)")
    ax3.set_xlabel("C_i, mu1bar")
    for ax in (ax1, ax2, ax3):
        ax.grid(alpha=0.3)
        ax.set_ylim(0, 1)
    ax1.legend(fontsize=8)
    ax3.legend(fontsize=7)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"Wrote {args.png}")


if __name__ == "__main__":
    main()
