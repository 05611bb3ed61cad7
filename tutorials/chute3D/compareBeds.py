#!/usr/bin/python3
"""Table and plot of ./compareBeds: the same release on the body-fitted and
the stair-stepped mesh.

    compareBeds.py DIR OUT.md OUT.png

DIR holds one finished case per mesh (compareBeds.bodyFitted,
compareBeds.stairStepped), each with
front.csv (plotFront.py), frontIce.csv (frontIce.py), postProcessing and
wallTime (start and end, written by compareBeds). Per mesh: cells, time
steps, wall time; the time the front passes the foot of the chute (s =
L1); the front speed on the incline (least squares of s_front(t) between
s = 0.5 and 1.0 m); the front at the end (s and x: the run-out); the travel
angle H/L (Fahrboschung: H the drop from the top of the released mass to
the front, L the horizontal distance between them); the ice fraction of
the front 10 % of the mass over the mean, largest and at the end; the
granular volume balance and the share that left through the atmosphere.
"""
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rockice.foam import internal_field  # noqa: E402
from rockice.front import bed_distance, chute_length, entry, front_fraction, granular_balance  # noqa: E402

MESHES = (("bodyFitted", "body-fitted bed (cell lines along the bed, 0.5 m fillet)"),
          ("stairStepped", "stair-stepped bed (2 cm cubes aligned with gravity)"))


def csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def log_steps(case):
    n = 0
    for line in open(os.path.join(case, "log.rockIceFoam")):
        if line.startswith("Time = "):
            n += 1
    return n


def n_cells(case):
    for line in open(os.path.join(case, "log.checkMesh")):
        if line.strip().startswith("cells:"):
            return int(line.split()[1])
    return -1


def summary(case):
    geo = os.path.join(case, "system", "chuteGeometry")
    th = math.radians(entry(geo, "theta"))
    xTop, zTop = entry(geo, "xTop"), entry(geo, "zTop")
    L1 = chute_length(geo)
    f = csv(os.path.join(case, "front.csv"))
    fi = csv(os.path.join(case, "frontIce.csv"))
    t, s, x = f["t"], f["sFront"], f["xFront"]
    past = np.nonzero(s >= L1)[0]
    tFoot = t[past[0]] if len(past) else float("nan")
    on = (s >= 0.5) & (s <= 1.0)
    speed = np.polyfit(t[on], s[on], 1)[0] if on.sum() >= 2 else float("nan")
    # top of the released mass: the back wall, 0.08 m normal to the bed
    xr, zr = xTop + 0.08*math.sin(th), zTop + 0.08*math.cos(th)
    xf = x[-1]
    zf = 0.0 if xf >= 0 else -xf*math.tan(th)
    HL = (zr - zf)/(xf - xr)
    # at the end: the front 10 % of the dense mass only (alpha > 0.5), and
    # how much of the granular volume sits in diluted cells
    _, sb = bed_distance(case)
    V = internal_field(os.path.join(case, "0", "V"))
    last = "%g" % t[-1]
    a = internal_field(os.path.join(case, last, "alpha.granular"))
    ci = internal_field(os.path.join(case, last, "Ci"))
    dense = a > 0.5
    cf, cm, _ = front_fraction(sb[dense], (a*V)[dense], ci[dense], 0.1)
    aV = a*V
    diluted = float(aV[a < 0.5].sum()/aV.sum())
    mist = float(aV[a < 0.01].sum()/aV.sum())
    bal = granular_balance(case)
    start, end = (float(v) for v in open(os.path.join(case, "wallTime")).read().split())
    return dict(cells=n_cells(case), steps=log_steps(case), wall=end - start,
                tFoot=tFoot, speed=speed, sEnd=s[-1], xEnd=xf, HL=HL,
                angle=math.degrees(math.atan(HL)),
                ratioMax=np.nanmax(fi["ratio"]), ratioEnd=fi["ratio"][-1],
                Cfront=fi["C_front"][-1], Cmean=fi["C_mean"][-1],
                denseRatio=cf/cm, denseCfront=cf, diluted=100*diluted, mist=100*mist,
                balance=bal[0] if bal else float("nan"),
                outflow=bal[1] if bal else float("nan"),
                t=t, s=s, ti=fi["t"], ratio=fi["ratio"], L1=L1)


def main():
    work, md, png = sys.argv[1:4]
    rows = {m: summary(os.path.join(work, "compareBeds." + m)) for m, _ in MESHES}
    lines = ["| quantity | " + " | ".join(m for m, _ in MESHES) + " |",
             "|---|" + "---|"*len(MESHES)]
    def row(label, key, fmt):
        lines.append(f"| {label} | " + " | ".join(fmt.format(rows[m][key]) for m, _ in MESHES) + " |")
    row("cells", "cells", "{:d}")
    row("time steps (2.5 s)", "steps", "{:d}")
    row("wall time of Allrun [s]", "wall", "{:.0f}")
    row("front passes the foot of the chute [s]", "tFoot", "{:.2f}")
    row("front speed on the incline (s 0.5-1.0 m) [m/s]", "speed", "{:.3f}")
    row("front at 2.5 s, along the bed s [m]", "sEnd", "{:.3f}")
    row("front at 2.5 s, x (run-out from x = 0) [m]", "xEnd", "{:.3f}")
    row("travel angle H/L", "HL", "{:.3f}")
    row("travel angle [deg]", "angle", "{:.1f}")
    row("ice at the front 10 %: C_front/C_mean, largest", "ratioMax", "{:.3f}")
    row("ice at the front 10 %: C_front/C_mean at 2.5 s", "ratioEnd", "{:.3f}")
    row("C_front at 2.5 s (mean)", "Cfront", "{:.4f}")
    row("dense mass only (alpha > 0.5): C_front/C_mean at 2.5 s", "denseRatio", "{:.3f}")
    row("dense mass only: C_front at 2.5 s", "denseCfront", "{:.4f}")
    row("granular volume in cells with alpha < 0.5 at 2.5 s [%]", "diluted", "{:.1f}")
    row("granular volume in cells with alpha < 0.01 (mist) at 2.5 s [%]", "mist", "{:.3f}")
    row("granular volume balance (with the outflow) [relative]", "balance", "{:.1e}")
    row("granular volume out through the atmosphere [%]", "outflow", "{:.3f}")
    lines[-1] = "| granular volume out through the atmosphere [%] | " + " | ".join(
        f"{100*rows[m]['outflow']:.3f}" for m, _ in MESHES) + " |"
    open(md, "w").write("\n".join(lines) + "\n")

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for m, label in MESHES:
        r = rows[m]
        ax[0].plot(r["t"], r["s"], ".-", label=label)
        ax[1].plot(r["ti"], r["ratio"], ".-", label=label)
    ax[0].axhline(rows[MESHES[0][0]]["L1"], color="k", lw=0.8, ls=":")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("front position along the bed s [m]")
    ax[0].legend(fontsize=8)
    ax[1].axhline(1, color="k", lw=0.8, ls=":")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("ice at the front 10 %: C_front / C_mean")
    fig.suptitle("Rock-ice release (NGF, segregation sizeDensity): body-fitted against stair-stepped bed",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {md} and {png}")


if __name__ == "__main__":
    main()
