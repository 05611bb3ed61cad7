#!/usr/bin/python3
"""Plot a steady chute2D layer against the expected profile.

    plotChute2D.py CASE [--expected Bagnold|ngfColumn] [--title T]
                        [--png profile.png] [--time T]

Reads, from the case folder:
  - postProcessing/column/<time>/column_*.csv  rockIceFoam's cell values
    along the column (sets function object), latest time unless --time;
  - postProcessing/ngfColumn/profile.csv       ngfColumn on the same
    dictionaries (the expected steady profile);
  - postProcessing/history/0/volFieldValue.dat the granular-mean velocity
    against time (time to steady state);
  - constant/g, constant/granularProperties (theta, coefficients; Bagnold).

Prints one line per measure (L2 relative error of u over the granular
cells, time to steady state) and writes the PNG: u/sqrt(gH), G and C_i
against z/H, and the mean velocity against time.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from rockice.reference import bagnold_velocity  # noqa: E402


def foam_entry(path, key):
    """First 'key value;' of an OpenFOAM dictionary file (plain values)."""
    text = re.sub(r"//.*", "", open(path).read())
    m = re.search(r"(?<![\w.])" + re.escape(key) + r"\s+([^;{}]+);", text)
    if not m:
        raise KeyError(f"{key} not found in {path}")
    return m.group(1).strip()


def sub_dict(path, key):
    text = re.sub(r"//.*", "", open(path).read())
    m = re.search(r"(?<![\w.])" + re.escape(key) + r"\s*\{([^{}]*)\}", text)
    return m.group(1) if m else ""


def read_csv_columns(path):
    with open(path) as f:
        rows = [r for r in f if not r.startswith("#")]
    reader = csv.DictReader(rows)
    cols = {}
    for row in reader:
        for k, v in row.items():
            cols.setdefault(k, []).append(float(v))
    return {k: np.array(v) for k, v in cols.items()}


def latest_time(folder):
    times = []
    for d in os.listdir(folder):
        try:
            times.append((float(d), d))
        except ValueError:
            pass
    if not times:
        sys.exit(f"plotChute2D: no time folders in {folder}")
    return max(times)[1]


def read_column(case, time):
    folder = os.path.join(case, "postProcessing", "column")
    t = time or latest_time(folder)
    cols = {}
    for f in glob.glob(os.path.join(folder, t, "column_*.csv")):
        for k, v in read_csv_columns(f).items():
            cols[k] = v
    return t, cols


def read_history(case):
    path = os.path.join(case, "postProcessing", "history", "0", "volFieldValue.dat")
    if not os.path.isfile(path):
        return None, None
    t, u = [], []
    for line in open(path):
        if line.startswith("#"):
            continue
        parts = line.replace("(", " ").replace(")", " ").split()
        t.append(float(parts[0]))
        u.append(float(parts[1]))
    return np.array(t), np.array(u)


def time_to_steady(t, u, tol=1e-3):
    """First time after which the mean velocity stays within tol of its
    final value, and the relative rate of change over the last 10 %."""
    if t is None or len(t) < 3:
        return float("nan"), float("nan")
    uEnd = u[-1]
    off = np.abs(u - uEnd) > tol*abs(uEnd)
    idx = np.nonzero(off)[0]
    tSteady = t[idx[-1] + 1] if len(idx) else t[0]
    k = int(0.9*len(t))
    rate = abs(u[-1] - u[k])/max(abs(uEnd), 1e-300)/max(t[-1] - t[k], 1e-300)
    return tSteady, rate


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--expected", default="ngfColumn", choices=["Bagnold", "ngfColumn"])
    ap.add_argument("--title", default="")
    ap.add_argument("--png", default="profile.png")
    ap.add_argument("--time", default=None)
    args = ap.parse_args()
    case = args.case

    gvec = [float(x) for x in foam_entry(os.path.join(case, "constant", "g"), "value")
            .strip("()").split()]
    g = math.sqrt(sum(x*x for x in gvec))
    theta = math.acos(-gvec[2]/g)
    H = float(foam_entry(os.path.join(case, "system", "ngfColumnDict"), "H"))
    sqrtGH = math.sqrt(g*H)

    tcol, col = read_column(case, args.time)
    z = col["z"]
    layer = z < H
    u = col["U_0"]

    ngf = os.path.join(case, "postProcessing", "ngfColumn", "profile.csv")
    ref = read_csv_columns(ngf) if os.path.isfile(ngf) else None

    # Expected u at the cell centres
    if args.expected == "Bagnold":
        props = os.path.join(case, "constant", "granularProperties")
        species = foam_entry(props, "species")
        law = sub_dict(props, "rockRock" if species == "rock" else "iceIce")
        mu1, mu2, I0 = (float(re.search(k + r"\s+([-\d.eE+]+)", law).group(1))
                        for k in ("mu1", "mu2", "I0"))
        grain = sub_dict(props, species)
        d = float(re.search(r"\bd\s+([-\d.eE+]+)", grain).group(1))
        phi = float(foam_entry(props, "phi"))
        def bagnold(zz):
            return bagnold_velocity(zz, H, theta, d, phi, g, mu1, mu2, I0)
        uExp = bagnold(z[layer])
        zFine = np.linspace(0, H, 401)
        expCurve = (zFine/H, bagnold(zFine)/sqrtGH)
        expLabel = "Bagnold (exact)"
    else:
        if ref is None:
            sys.exit(f"plotChute2D: {ngf} missing (run ngfColumn first)")
        uExp = np.interp(z[layer], ref["z"], ref["u"])
        expCurve = (ref["zOverH"], ref["uOverSqrtGH"])
        expLabel = "ngfColumn (same dictionaries)"

    err = math.sqrt(np.sum((u[layer] - uExp)**2)/np.sum(uExp**2))

    th, uh = read_history(case)
    tSteady, rate = time_to_steady(th, uh)

    fig, axes = plt.subplots(1, 4, figsize=(15, 4.4))
    ax = axes[0]
    ax.plot(expCurve[1], expCurve[0], "k-", label=expLabel)
    if ref is not None and args.expected == "Bagnold":
        ax.plot(ref["uOverSqrtGH"], ref["zOverH"], "k:", label="ngfColumn")
    ax.plot(u[layer]/sqrtGH, z[layer]/H, "o", ms=3.5, mfc="none",
            label=f"rockIceFoam, t = {tcol} s")
    ax.set_xlabel(r"$u/\sqrt{gH}$")
    ax.set_ylabel("z/H")
    ax.set_title(f"L2 relative error {100*err:.2f} %")
    ax.legend(fontsize=8)

    ax = axes[1]
    pos = u[layer] > 0
    epos = np.asarray(expCurve[1]) > 0
    ax.semilogx(np.asarray(expCurve[1])[epos], np.asarray(expCurve[0])[epos], "k-")
    ax.semilogx(u[layer][pos]/sqrtGH, z[layer][pos]/H, "o", ms=3.5, mfc="none")
    ax.set_xlabel(r"$u/\sqrt{gH}$ (log)")

    ax = axes[2]
    if "G" in col:
        if ref is not None:
            ax.plot(ref["G"], ref["zOverH"], "k-", label="G ngfColumn")
        ax.plot(col["G"][layer], z[layer]/H, "o", ms=3.5, mfc="none", label="G rockIceFoam")
        ax.set_xlabel("G [1/s]")
    else:
        if ref is not None:
            ax.plot(ref["gammaDot"]/np.tan(theta), ref["zOverH"], "k-",
                    label=r"$\dot\gamma/\mu$ ngfColumn")
        # local model: G = gammaDot/mu = du/dz / tan(theta) in the steady layer
        zc = z[layer]
        dudz = np.gradient(u[layer], zc)
        ax.plot(dudz/np.tan(theta), zc/H, "o", ms=3.5, mfc="none",
                label=r"$(du/dz)/\tan\theta$ rockIceFoam")
        ax.set_xlabel(r"G = $\dot\gamma/\mu$ [1/s]")
    if "Ci" in col:
        axc = ax.twiny()
        axc.plot(col["Ci"][layer], z[layer]/H, "s", ms=3, color="tab:red", mfc="none",
                 label="C_i rockIceFoam")
        if ref is not None:
            axc.plot(ref["Ci"], ref["zOverH"], "-", color="tab:red", lw=0.8,
                     label="C_i ngfColumn")
        axc.set_xlabel("C_i", color="tab:red")
        axc.set_xlim(-0.02, 1.02)
        axc.legend(fontsize=8, loc="upper left")
        ax.legend(fontsize=8, loc="lower center")
    else:
        ax.legend(fontsize=8, loc="upper right")

    ax = axes[3]
    if th is not None:
        ax.plot(th, uh/sqrtGH)
        if math.isfinite(tSteady):
            ax.axvline(tSteady, color="k", ls=":", lw=0.8)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(r"granular-mean $u/\sqrt{gH}$")
        ax.set_title(f"steady (0.1 %) at t = {tSteady:.2f} s", fontsize=10)

    fig.suptitle(args.title or case)
    fig.tight_layout()
    png = args.png if os.path.isabs(args.png) else os.path.join(case, args.png)
    fig.savefig(png, dpi=110)

    print(f"L2 relative error of u against {args.expected}: {100*err:.3f} %"
          f" ({int(layer.sum())} cells, t = {tcol} s)")
    print(f"Time to steady state (granular-mean u within 0.1 % of its final value):"
          f" {tSteady:.3g} s; final relative rate of change {rate:.2e} 1/s")
    print(f"Plot: {png}")


if __name__ == "__main__":
    main()
