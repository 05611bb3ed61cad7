#!/usr/bin/env python3
"""Run-out, deposit and cost of a column-collapse case (tutorials/columnCollapse).

    collapse.py CASE [--json OUT.json] [--png OUT.png] [--tip 1e-3]

Reads system/columnDict (L0, H0, Lx, Ly, nx, ny), the cell centres 0/C, the
alpha.granular of every time folder, log.rockIceFoam and the granularVolume and
topFlux function objects. Per written time: the depth profile
h(x) = sum over the column of alpha dy (a bulk depth: multiply by phi for the
solid depth), the tip x_tip where h falls below --tip (linear between column
centres, from the deepest column down-stream, so a thin film of diluted
grains beyond the deposit is not counted but reported as the volume fraction
beyond the tip), the 0.95 and 0.99 volume quantiles x_95 and x_99 (x_99 is
the DEM releases' front),
and the largest depth. At the last time: the normalised run-out (x_tip - L0)/L0, the
final height H_inf/L0 and H_inf/H0, the granular volume change, the volume
that left through the top, the number of time steps and the solver's
execution time. Needs postProcess -func writeCellCentres -time 0 first.
"""
import argparse
import json
import os
import sys

import numpy as np
from rockice import foam
from rockice.runout import quantile, tip_from_deepest


def column_dict(case):
    path = os.path.join(case, "system", "columnDict")
    return {key: foam.dictionary_entry(path, key, tool="collapse.py") for key in ("L0", "H0", "Lx", "Ly", "nx", "ny")}


def function_object(case, name):
    """(t, value) columns of postProcessing/NAME/<start>/*.dat, all restarts."""
    root = os.path.join(case, "postProcessing", name)
    rows = []
    if os.path.isdir(root):
        for start in os.listdir(root):
            for f in os.listdir(os.path.join(root, start)):
                for line in open(os.path.join(root, start, f)):
                    if line.startswith("#") or not line.strip():
                        continue
                    p = line.split()
                    rows.append((float(p[0]), float(p[1])))
    rows.sort()
    return np.array(rows) if rows else np.zeros((0, 2))


def profile(case, geo, C, t_name):
    """h(x) of one time folder: sum of alpha dy per column of cells."""
    a = np.clip(np.asarray(foam.internal_field(os.path.join(case, t_name, "alpha.granular"))), 0, 1)
    nx = int(geo["nx"])
    dx, dy = geo["Lx"] / nx, geo["Ly"] / geo["ny"]
    col = np.clip((C[:, 0] / dx).astype(int), 0, nx - 1)
    h = np.zeros(nx)
    np.add.at(h, col, a * dy)
    return (np.arange(nx) + 0.5) * dx, h


def measure(case, h_tip=1e-3):
    geo = column_dict(case)
    C = np.asarray(foam.internal_field(os.path.join(case, "0", "C")))
    if C.ndim != 2:
        sys.exit("collapse.py: %s/0/C missing or uniform: run postProcess -func writeCellCentres -time 0" % case)
    frames = []
    for t, name in foam.time_folders(case, "alpha.granular"):
        x, h = profile(case, geo, C, name)
        xt = tip_from_deepest(x, h, h_tip)
        beyond = float(h[x > xt].sum() / h.sum()) if np.isfinite(xt) else float("nan")
        frames.append({"t": t, "x_tip": xt, "x_95": quantile(x, h, 0.95), "x_99": quantile(x, h, 0.99), "h_max": float(h.max()),
                       "beyond_tip": beyond, "h": h.tolist()})
    if not frames:
        sys.exit("collapse.py: no time folder with alpha.granular in %s" % case)
    last = frames[-1]
    vol = function_object(case, "granularVolume")
    flux = function_object(case, "topFlux")
    out_top = float(np.sum(flux[1:, 1] * np.diff(flux[:, 0]))) if len(flux) > 1 else 0.0
    steps, exec_s = foam.solver_cost(os.path.join(case, "log.rockIceFoam"))
    v0 = vol[0, 1] if len(vol) else float("nan")
    L0, H0 = geo["L0"], geo["H0"]
    return {
        "case": os.path.abspath(case), "geometry": geo, "aspect_ratio": H0 / L0, "tip_threshold_m": h_tip,
        "x": [float(v) for v in (np.arange(int(geo["nx"])) + 0.5) * geo["Lx"] / geo["nx"]],
        "frames": frames,
        "runout_tip": (last["x_tip"] - L0) / L0, "runout_99": (last["x_99"] - L0) / L0,
        "volume_beyond_tip": last["beyond_tip"],
        "H_inf_over_L0": last["h_max"] / L0, "H_inf_over_H0": last["h_max"] / H0,
        "volume_change": float((vol[-1, 1] - v0) / v0) if len(vol) else None,
        "volume_out_top": out_top / v0 if len(vol) else None,
        "steps": steps, "execution_s": exec_s,
    }


def plot(m, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.2))
    x = np.array(m["x"])
    n = len(m["frames"])
    for k, f in enumerate(m["frames"]):
        if k % max(1, n // 6) and k != n - 1:
            continue
        ax.plot(x, f["h"], color=plt.cm.viridis(k / max(1, n - 1)), label="t = %.2f s" % f["t"])
    ax.set_xlabel("x [m]")
    ax.set_ylabel("h = sum of alpha dy [m]")
    ax.set_title("column collapse a = %.2f: run-out (x_tip - L0)/L0 = %.2f" % (m["aspect_ratio"], m["runout_tip"]))
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--json", default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--tip", type=float, default=1e-3, help="depth that defines the tip [m]")
    a = ap.parse_args()
    m = measure(a.case, a.tip)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(m, f, indent=1)
    if a.png:
        plot(m, a.png)
    print("a = %.2f: run-out (x_tip - L0)/L0 = %.3f (x_99: %.3f; %.1f %% of the volume beyond the tip), "
          "H_inf/L0 = %.3f, volume change %.2e, out through the top %.2e, %s steps, %s s"
          % (m["aspect_ratio"], m["runout_tip"], m["runout_99"], 100 * m["volume_beyond_tip"], m["H_inf_over_L0"],
             m["volume_change"] or 0, m["volume_out_top"] or 0, m["steps"], m["execution_s"]))


if __name__ == "__main__":
    main()
