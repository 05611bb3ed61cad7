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
parallel).
"""
import argparse
import math
import os
import re

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from rockice.foam import internal_field  # noqa: E402


def entry(path, key):
    text = re.sub(r"//.*", "", open(path).read())
    return float(re.search(r"(?<![\w.])" + key + r"\s+([-\d.eE+]+)\s*;", text).group(1))


def bed_distance(case):
    """(x, s) of every cell: s the distance along the bed, (x - xTop)/cos(theta)
    on the chute, L1 + x on the run-out"""
    geo = os.path.join(case, "system", "chuteGeometry")
    th = math.radians(entry(geo, "theta"))
    xTop = entry(geo, "xTop")
    L1 = -xTop/math.cos(th)
    x = internal_field(os.path.join(case, "0", "C"))[:, 0]
    return x, np.where(x < 0, (x - xTop)/math.cos(th), L1 + x)


def time_folders(case):
    """(t, folder) of the case's time folders, in time order"""
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), os.path.join(case, d)))
        except ValueError:
            continue
    return sorted(out)


def front_history(case):
    x, s = bed_distance(case)
    rows = []
    for t, d in time_folders(case):
        f = os.path.join(d, "alpha.granular")
        if not os.path.isfile(f):
            continue
        a = internal_field(f)
        if a.ndim == 0:
            a = np.full(len(x), float(a))
        m = a > 0.5
        i = np.argmax(np.where(m, s, -np.inf))
        rows.append((t, s[i], x[i], a.sum()))
    rows.sort()
    return np.array(rows)


def read_dat(path):
    rows = []
    for line in open(path):
        if line.startswith("#"):
            continue
        parts = line.split()
        rows.append((float(parts[0]), float(parts[1])))
    return np.array(rows)


def granular_balance(case):
    """(relative balance error, outflow fraction): the granular volume at the
    last step against the first step's less the outflow through the
    atmosphere in between (both function objects write every step)"""
    pp = os.path.join(case, "postProcessing")
    try:
        V = read_dat(os.path.join(pp, "granularVolume", "0", "volFieldValue.dat"))
        F = read_dat(os.path.join(pp, "granularOutflow", "0", "surfaceFieldValue.dat"))
    except OSError:
        return None
    n = min(len(V), len(F))
    V, F = V[:n], F[:n]
    out = np.sum(F[1:, 1]*np.diff(F[:, 0]))
    return (V[-1, 1] - V[0, 1] + out)/V[0, 1], out/V[0, 1]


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
    geo = os.path.join(args.case, "system", "chuteGeometry")
    L1 = -entry(geo, "xTop")/math.cos(math.radians(entry(geo, "theta")))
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
