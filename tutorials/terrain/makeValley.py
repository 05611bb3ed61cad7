#!/usr/bin/python3
"""Writes the synthetic valley of the terrain tutorial as ESRI ASCII grids
(through GDAL): CASE/constant/terrain.asc, the ground elevation, and
CASE/constant/release.asc, the release mask (1 inside).

    makeValley.py CASE [--cell 0.5] [--length 26] [--width 12]

The valley runs down in +x. Its thalweg falls at 38 deg over the release
slope (x < 6 m), eases to 22 deg in the gully (to x = 12 m) and to 3 deg
on the run-out fan (from x = 17 m), the angle changing linearly in
between. Across it, a gully of depth 1.2 m and half-width 2 m (a Gaussian
trough) is cut into the release slope and the gully reach and fades out
over the fan, where the terrain is a plane tilted down the valley. The
release area: 2 m < x < 5 m, |y| < 2 m, on the 38 deg slope, in the head
of the gully, 2 m below the top of the grid.
"""
import argparse
import math
import os

import numpy as np


def slope_angle(x):
    """thalweg angle [deg] at the down-valley distance x"""
    pts = [(0, 38), (6, 38), (12, 22), (17, 3), (1e9, 3)]
    for (x0, a0), (x1, a1) in zip(pts, pts[1:]):
        if x <= x1:
            return a0 + (a1 - a0)*(x - x0)/(x1 - x0)
    return pts[-1][1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--cell", type=float, default=0.5)
    ap.add_argument("--length", type=float, default=26.0)
    ap.add_argument("--width", type=float, default=12.0)
    args = ap.parse_args()
    from osgeo import gdal
    gdal.UseExceptions()

    nx, ny = round(args.length/args.cell), round(args.width/args.cell)
    x = (np.arange(nx) + 0.5)*args.cell
    y = args.width/2 - (np.arange(ny) + 0.5)*args.cell          # row 0 at the top (north)
    # thalweg elevation: integral of tan(angle) from the end of the valley
    xf = np.linspace(0, args.length, 2001)
    dz = np.array([math.tan(math.radians(slope_angle(v))) for v in xf])
    zf = np.concatenate([[0], np.cumsum(0.5*(dz[1:] + dz[:-1])*np.diff(xf))])
    zf = zf[-1] - zf
    z0 = np.interp(x, xf, zf)
    depth = 1.2*np.clip((19 - x)/6, 0, 1)                        # gully depth, fading on the fan
    X, Y = np.meshgrid(x, y)
    Z = z0[None, :] + depth[None, :]*(1 - np.exp(-(Y/2.0)**2))
    mask = ((X > 2) & (X < 5) & (np.abs(Y) < 2)).astype(float)

    os.makedirs(os.path.join(args.case, "constant"), exist_ok=True)
    for name, data, fmt in (("terrain.asc", Z, "%.4f"), ("release.asc", mask, "%g")):
        mem = gdal.GetDriverByName("MEM").Create("", nx, ny, 1, gdal.GDT_Float64)
        mem.SetGeoTransform((0.0, args.cell, 0.0, args.width/2, 0.0, -args.cell))
        mem.GetRasterBand(1).WriteArray(data)
        path = os.path.join(args.case, "constant", name)
        gdal.GetDriverByName("AAIGrid").CreateCopy(path, mem, options=["DECIMAL_PRECISION=4"])
        print(f"wrote {path}: {nx} x {ny} cells of {args.cell:g} m, values {data.min():.3f}..{data.max():.3f}")


if __name__ == "__main__":
    main()
