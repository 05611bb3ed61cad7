#!/usr/bin/python3
"""Growth of the lateral (x) variation in a periodic multi-column layer.

A diagnostic of the last failing case of the hard-case matrix ('4 columns,
step 0.3/0.95 16 deg', rockIceFoamMatrix.py --full). The case is
x-uniform in exact arithmetic: every x-variation comes from round-off. This
script builds a matrix case (rockIceFoamMatrix.write_case) with nx columns,
applies dictionary edits, runs rockIceFoam with a field written every
--every time steps (writeControl timeStep, so the written times do not
change the time steps), and prints per written step the largest over the
rows of the x-range (max - min over the columns) of U_z, U_x and
alpha.granular, the bounds of alpha.granular and the granular volume
change, then the fastest growth of the U_z range over 4 written steps
while it is between 1e-9 and 1e-2 (the linear phase).

    columnsGrowth.py FOLDER [--case NAME] [--nx 4] [--end 0.6] [--every 1]
                     [--set FILE:KEY=VALUE ...] [--quiet]

FILE is relative to the case folder (system/fvSolution, constant/
granularProperties, ...); KEY is a foamDictionary entry path, e.g.
--set system/fvSolution:PIMPLE/consistent=yes
--set 'system/fvSolution:solvers/"alpha.granular.*"/cAlpha=0'.
"""
import argparse
import os
import shutil
import sys

import numpy as np

import rockIceFoamMatrix as M


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder", help="case folder to create (replaced if it exists)")
    ap.add_argument("--case", default="4 columns", help="matrix case name (prefix)")
    ap.add_argument("--nx", type=int, default=4)
    ap.add_argument("--end", type=float, default=0.6)
    ap.add_argument("--every", type=int, default=1, help="write every N time steps")
    ap.add_argument("--set", action="append", default=[], help="FILE:KEY=VALUE")
    ap.add_argument("--quiet", action="store_true", help="summary only")
    a = ap.parse_args()
    found = [kw for name, kw in M.cases(True) if name.startswith(a.case)]
    if not found:
        sys.exit(f"columnsGrowth: no matrix case named '{a.case}...'")
    c = dict(found[0], nx=a.nx, endTime=a.end)
    f = a.folder
    shutil.rmtree(f, ignore_errors=True)
    M.write_case(f, c)
    cd = os.path.join(f, "system", "controlDict")
    M.foam_set(cd, "writeControl", "timeStep")
    M.foam_set(cd, "writeInterval", a.every)
    M.foam_set(cd, "writePrecision", 16)
    for s in a.set:
        if ":" not in s or "=" not in s:
            sys.exit(f"columnsGrowth: --set {s}: expected FILE:KEY=VALUE")
        fn, kv = s.split(":", 1)
        k, v = kv.split("=", 1)
        M.foam_set(os.path.join(f, fn), k, v)
    for app in ("blockMesh", "setFields"):
        if M.sh(f, app, log=f"log.{app}"):
            sys.exit(f"columnsGrowth: {app} failed (see {f}/log.{app})")
    rc = M.sh(f, "rockIceFoam", log="log.rockIceFoam")
    nx, nz = c["nx"], c["nzTotal"]
    ts = M.times(f)
    v0 = M.field(f, ts[0], "alpha.granular").sum()
    rows = []
    for t in ts[1:]:
        U = np.atleast_2d(M.field(f, t, "U"))
        if U.shape[0] != nx*nz:
            continue
        U = U.reshape(nz, nx, 3)
        al = M.field(f, t, "alpha.granular").reshape(nz, nx)

        def xrange(x):
            return float(np.max(x.max(axis=1) - x.min(axis=1)))
        rows.append((float(t), xrange(U[:, :, 2]), xrange(U[:, :, 0]), xrange(al),
                     float(al.min()), float(al.max()) - 1, abs(al.sum() - v0)/v0))
    print(f"rockIceFoam exit {rc}, {len(ts) - 1} written steps")
    if not rows:
        sys.exit("columnsGrowth: no written step with a non-uniform U")
    if not a.quiet:
        for t, dz, dx, da, lo, hi, dv in rows:
            print(f"{t:10.5f} dUz {dz:.2e} dUx {dx:.2e} dalpha {da:.2e} "
                  f"alpha [{lo:.1e}, 1{hi:+.1e}] dV {dv:.1e}")
    R = np.array(rows)
    lr = np.log(np.maximum(R[:, 1], 1e-300))
    best = None
    for k in range(len(R) - 4):
        if 1e-9 < R[k, 1] and R[k + 4, 1] < 1e-2:
            g = (lr[k + 4] - lr[k])/4
            if best is None or g > best[0]:
                best = (g, k)
    if best is not None:
        g, k = best
        rate = 4*g/(R[k + 4, 0] - R[k, 0])
        print(f"fastest growth of the U_z x-range: x{np.exp(g):.2f} per written step "
              f"({rate:.0f} 1/s) over t {R[k, 0]:.3f} .. {R[k + 4, 0]:.3f}")
    else:
        print("the U_z x-range has no 4-step window in (1e-9, 1e-2)")
    print(f"max x-range: U_z {R[:, 1].max():.2e} m/s, alpha {R[:, 3].max():.2e}; "
          f"alpha.granular in [{R[:, 4].min():.2e}, 1{R[:, 5].max():+.2e}]; "
          f"max volume change {R[:, 6].max():.1e}")


if __name__ == "__main__":
    main()
