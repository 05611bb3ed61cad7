#!/usr/bin/python3
"""Front position of the granular mass against time (chute3D).

    plotFront.py CASE [--png front.png] [--compare CSV[:label] ...]

Reads the cell centres (0/C, from postProcess -func writeCellCentres) and
alpha.granular of every time folder of the (reconstructed) case, and the
bed line from system/chuteGeometry. The front is the largest distance
along the bed, s, of a cell with alpha > 0.5: on the chute
s = (x - xTop)/cos(theta), on the run-out s = L1 + x with L1 the chute
length. Writes CASE/front.csv (t, s_front, x_front, granular volume) and
the PNG; --compare adds other front.csv files to the plot (serial against
parallel). The measures are rockice.front's.
"""
import argparse
import os

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from rockice.front import chute_length, front_history, granular_balance  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--png", default="front.png")
    ap.add_argument("--compare", action="append", default=[])
    ap.add_argument("--label", default="rockIceFoam")
    args = ap.parse_args()

    h = front_history(args.case)
    out = os.path.join(args.case, "front.csv")
    with open(out, "w") as f:
        f.write("t,sFront,xFront,sumAlpha\n")
        for r in h:
            f.write(",".join(f"{v:.8g}" for v in r) + "\n")

    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot(h[:, 0], h[:, 1], "o-", ms=3, label=args.label)
    for spec in args.compare:
        path, _, label = spec.partition(":")
        c = np.genfromtxt(path, delimiter=",", names=True)
        ax.plot(c["t"], c["sFront"], "s--", ms=3, mfc="none", label=label or path)
    L1 = chute_length(os.path.join(args.case, "system", "chuteGeometry"))
    ax.axhline(L1, color="k", lw=0.8, ls=":")
    ax.text(h[0, 0], L1, " foot of the chute", va="bottom", fontsize=8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("front position along the bed s [m]")
    ax.set_title("Rock-ice release: front position", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = args.png if os.path.isabs(args.png) else os.path.join(args.case, args.png)
    fig.savefig(png, dpi=110)
    print(f"front at t = {h[-1, 0]:g} s: s = {h[-1, 1]:.3f} m (x = {h[-1, 2]:.3f} m);"
          f" wrote {out} and {png}")
    b = granular_balance(args.case)
    if b:
        print(f"granular volume balance (change + outflow through the atmosphere):"
              f" {b[0]:.2e} relative; outflow {100*b[1]:.3f} % of the volume")


if __name__ == "__main__":
    main()
