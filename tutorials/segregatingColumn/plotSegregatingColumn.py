#!/usr/bin/env python3
"""Plot a segregatingColumn run: Delta COM / Delta COM_fin against
t/sqrt(H/g), and the final C_i(z) and u(z)/sqrt(gH). Writes segregation.png
in the case folder.

    plotSegregatingColumn.py CASE [--output DIR]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def read(path):
    head = {}
    with open(path) as f:
        lines = f.readlines()
    for line in lines:
        if line.startswith("# t_seg_s"):
            w = line[1:].split()
            head = dict(zip(w[0::2], w[1::2]))
    names = [l for l in lines if not l.startswith("#")][0].strip().split(",")
    rows = [l for l in lines if not l.startswith("#")][1:]
    data = np.array([[float(x) for x in r.split(",")] for r in rows if r.strip()])
    return {n: data[:, k] for k, n in enumerate(names)}, head


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--output", default="postProcessing/segregatingColumn")
    a = ap.parse_args()
    out = os.path.join(a.case, a.output)
    ts, head = read(os.path.join(out, "timeseries.csv"))
    pr, _ = read(os.path.join(out, "profile.csv"))

    fig, ax = plt.subplots(1, 3, figsize=(12, 4))
    ax[0].plot(ts["t_scaled"], ts["dCOM_over_fin"], "k-")
    tseg = float(head.get("t_seg_scaled", "nan"))
    ax[0].axvline(tseg, color="r", lw=0.8, label=f"t_seg = {tseg:.0f}")
    ax[0].set_xlabel("t / sqrt(H/g)")
    ax[0].set_ylabel("Delta COM / Delta COM_fin")
    ax[0].legend()
    ax[1].plot(pr["Ci"], pr["zOverH"], "b-")
    ax[1].set_xlabel("C_i (final)")
    ax[1].set_ylabel("z / H")
    ax[1].set_xlim(0, 1)
    ax[2].plot(pr["uOverSqrtGH"], pr["zOverH"], "k-")
    ax[2].set_xlabel("u / sqrt(gH) (final)")
    fig.tight_layout()
    png = os.path.join(a.case, "segregation.png")
    fig.savefig(png, dpi=110)
    print(f"dCOM/dCOM_fin = {ts['dCOM_over_fin'][-1]:.3f}, t_seg = {tseg:.1f} sqrt(H/g); wrote {png}")


if __name__ == "__main__":
    sys.exit(main())
