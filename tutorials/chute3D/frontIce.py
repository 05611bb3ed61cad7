#!/usr/bin/python3
"""Ice fraction at the front of the granular mass against time (chute3D).

    frontIce.py CASE [--front 0.1] [--png frontIce.png]

The front is the leading fraction (default 10 %) of the granular volume
(alpha V) along the bed: cells sorted by their bed distance s (as in
plotFront.py: s = (x - xTop)/cos(theta) on the chute, L1 + x on the run-out;
rockice.front),
from the largest s down until the cumulative alpha V reaches that fraction
of the total (the last cell counted in part). Its ice fraction is
sum(alpha V C_i)/sum(alpha V) over those cells; the mean ice fraction the
same over every cell. Cells with alpha below 1e-3 (the mist of alpha that the
displaced air carries) are left out of both. Reads 0/C and 0/V
(postProcess -func writeCellCentres, -func writeCellVolumes) and
alpha.granular and Ci of every time folder; writes CASE/frontIce.csv
(t, C_front, C_mean, C_front/C_mean, s_front, granular volume) and the PNG.

    frontIce.py CASE --writeNormal NAME

instead writes CASE/0/NAME, the bed normal of every cell, (sin theta, 0,
cos theta) on the chute (x < xKink) and (0, 0, 1) on the run-out: the
segregation direction (sizeDensityCoeffs directionField) of
rockIceReleaseSegregating. With a filletRadius R in system/chuteGeometry
(the body-fitted bed of chuteMesh.py) the cells above the fillet get the
normal of the fillet, from the cell towards the fillet's centre.
"""
import argparse
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rockice.foam import internal_field  # noqa: E402
from rockice.front import entry, ice_history  # noqa: E402

def write_normal(case, name, kinked=False):
    geo = os.path.join(case, "system", "chuteGeometry")
    th = math.radians(entry(geo, "theta"))
    xKink = entry(geo, "xKink")
    C = internal_field(os.path.join(case, "0", "C"))
    x = C[:, 0]
    n = np.where((x < xKink)[:, None], [math.sin(th), 0.0, math.cos(th)], [0.0, 0.0, 1.0])
    if "filletRadius" in open(geo).read() and not kinked:
        # tangent points xKink -/+ R tan(theta/2) cos/1, centre above the second
        R = entry(geo, "filletRadius")
        Lt = R*math.tan(th/2)
        xA, xB = xKink - Lt*math.cos(th), xKink + Lt
        on = (x > xA) & (x < xB)
        d = np.stack([xB - x, np.zeros_like(x), R - C[:, 2]], axis=1)
        d /= np.linalg.norm(d, axis=1)[:, None]
        n[on] = d[on]
    path = os.path.join(case, "0", name)
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class volVectorField;\n"
                f"    location \"0\";\n    object {name};\n}}\n"
                "// Bed normal (frontIce.py --writeNormal): the segregation direction\n"
                "dimensions [0 0 0 0 0 0 0];\n\n"
                f"internalField nonuniform List<vector>\n{len(n)}\n(\n")
        for v in n:
            f.write(f"({v[0]:.10g} {v[1]:.10g} {v[2]:.10g})\n")
        f.write(")\n;\n\nboundaryField\n{\n    \".*\"\n    {\n        type zeroGradient;\n    }\n}\n")
    print(f"wrote {path}: {int(np.sum(x < xKink))} chute cells, {int(np.sum(x >= xKink))} run-out cells")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--front", type=float, default=0.1)
    ap.add_argument("--png", default="frontIce.png")
    ap.add_argument("--writeNormal", metavar="NAME")
    ap.add_argument("--kinked", action="store_true",
                    help="with --writeNormal: the normals of the kinked bed even if "
                         "chuteGeometry has a filletRadius (a stair-stepped mesh)")
    args = ap.parse_args()
    if args.writeNormal:
        write_normal(args.case, args.writeNormal, args.kinked)
        return
    if not 0 < args.front <= 1:
        sys.exit("frontIce.py: --front must be in (0, 1]")
    h = ice_history(args.case, args.front)
    if len(h) == 0:
        sys.exit(f"frontIce.py: no time folder with alpha.granular and Ci in {args.case}")
    out = os.path.join(args.case, "frontIce.csv")
    with open(out, "w") as f:
        f.write("t,C_front,C_mean,ratio,s_frontRear,granularVolume\n")
        for r in h:
            f.write(",".join(f"{v:.12g}" for v in r) + "\n")
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(h[:, 0], h[:, 1], "r.-", label=f"front {100*args.front:g} % of the mass")
    ax[0].plot(h[:, 0], h[:, 2], "k.-", label="whole mass")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("ice fraction C_i")
    ax[0].legend(fontsize=8)
    ax[1].plot(h[:, 0], h[:, 3], "b.-")
    ax[1].axhline(1, color="k", lw=0.8, ls=":")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("C_front / C_mean")
    fig.suptitle("Rock-ice release with segregation: ice at the front", fontsize=10)
    fig.tight_layout()
    png = args.png if os.path.isabs(args.png) else os.path.join(args.case, args.png)
    fig.savefig(png, dpi=110)
    last = h[-1]
    print(f"t = {last[0]:g} s: ice fraction in the front {100*args.front:g} % {last[1]:.4f}, "
          f"mean {last[2]:.4f}, ratio {last[3]:.4f}; max ratio {np.nanmax(h[:, 3]):.4f} at "
          f"t = {h[np.nanargmax(h[:, 3]), 0]:g} s; wrote {out} and {png}")


if __name__ == "__main__":
    main()
