#!/usr/bin/env python3
"""rockIceFoam (2D periodic chute, segregation sizeDensity) against
segregatingColumn (1D, the same closures, quasi-steady NGF shear) from the
same well-mixed start: Delta COM / Delta COM_fin against t/sqrt(H/g), and
the final C_i(z) and u(z). Prints both final Delta COM / Delta COM_fin,
t_seg and the velocity at the surface; writes segregation.png.

    plotSegregating.py CASE
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from rockice.foam import internal_field as field, read_csv, species_centres_of_mass, time_folders  # noqa: E402

H, G = 0.1, 9.81


def t_seg(t, ci, cr):
    d = ci[-1] - cr[-1]
    com = ci if d >= 0 else cr
    rise = com - com[0]
    return float(t[np.argmax(rise >= 0.9*rise[-1])]) if rise[-1] > 0 else float("nan")


def main(case):
    z = field(os.path.join(case, "0", "Cz"))
    n = len(z)
    t, ci, cr = species_centres_of_mass(case, z)
    dcom = (ci - cr)/(0.5*H)
    last = time_folders(case, "U")[-1][1]
    U = field(os.path.join(case, last, "U"))
    a = field(os.path.join(case, last, "alpha.granular"))*np.ones(n)
    c = field(os.path.join(case, last, "Ci"))*np.ones(n)
    g = a > 0.5
    col = read_csv(os.path.join(case, "postProcessing", "segregatingColumn", "timeseries.csv"))
    pr = read_csv(os.path.join(case, "postProcessing", "segregatingColumn", "profile.csv"))
    tH = np.sqrt(H/G)
    ts2 = t_seg(t, ci, cr)/tH
    ts1 = t_seg(col["t"], col["com_ice"], col["com_rock"])/tH
    u2 = U[g, 0].max()/np.sqrt(G*H)
    print(f"rockIceFoam 2D: dCOM/dCOM_fin {dcom[-1]:.3f} at t = {t[-1]:g} s, t_seg {ts2:.0f} sqrt(H/g), "
          f"u(H)/sqrt(gH) {u2:.3f}")
    print(f"segregatingColumn 1D: dCOM/dCOM_fin {col['dCOM_over_fin'][-1]:.3f}, t_seg {ts1:.0f} sqrt(H/g), "
          f"u(H)/sqrt(gH) {pr['uOverSqrtGH'][-1]:.3f}")

    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].plot(t/tH, dcom, "ko-", ms=3, label="rockIceFoam 2D")
    ax[0].plot(col["t"]/tH, col["dCOM_over_fin"], "r-", label="segregatingColumn 1D")
    ax[0].set_xlabel("t / sqrt(H/g)")
    ax[0].set_ylabel("Delta COM / Delta COM_fin")
    ax[0].legend()
    ax[1].plot(c[g], z[g]/H, "ko", ms=3, label="2D")
    ax[1].plot(pr["Ci"], pr["zOverH"], "r-", label="1D")
    ax[1].set_xlabel("C_i (final)")
    ax[1].set_ylabel("z / H")
    ax[1].set_xlim(0, 1)
    ax[2].semilogx(np.maximum(U[g, 0]/np.sqrt(G*H), 1e-6), z[g]/H, "ko", ms=3, label="2D")
    ax[2].semilogx(np.maximum(pr["uOverSqrtGH"], 1e-6), pr["zOverH"], "r-", label="1D")
    ax[2].set_xlabel("u / sqrt(gH) (final)")
    fig.suptitle("Well-mixed rock-ice (R 0.7, C_i 0.5), NGF, 16 deg, segregation sizeDensity")
    fig.tight_layout()
    png = os.path.join(case, "segregation.png")
    fig.savefig(png, dpi=100)
    print(f"Wrote {png}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
