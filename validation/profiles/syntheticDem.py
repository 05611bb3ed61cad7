#!/usr/bin/python3
"""Synthetic 'DEM' cases with known answers, in the layout of
validation/dem/data/<case>.h5, for the end-to-end check of the validation
pipeline (applications/test/cases/validationProfilesTest.sh):

- syn_mix_creep: R = 0.7, theta = 16 deg, a rock-rich base below an
  ice-rich top (C_i 0.3 -> 0.95 over one slab), Table 1 laws; u from the
  paper's method (scipy solve_bvp of NGF at tol 1e-6, validation/rockice/reference.py,
  an implementation independent of ngfColumn), slab-averaged. The pipeline's
  NGF must reproduce it (T ~ 0) and its local model must be exactly zero in
  the creeping base.
- syn_rock_t24, _t27, _t30: pure rock with a mu(I) law that is not Table 1's
  (LAW_X); u from the exact Bagnold profile (rockice.reference), mu =
  tan(theta), I = I(tan theta) in every layer. The pipeline's own fit must recover LAW_X and then match.
- syn_rock_t19: pure rock at rest at 19 deg (tan 19 = 0.344 below mu1 of
  LAW_X and of Table 1): u = 0, no I, `static` True, as a DEM case below
  the flowing range. The pipeline must keep it out of the fit and every
  model must predict no flow (the flowing-range check).

Contact fractions are Eqs. 3-5 exactly; phi = 0.6 in every layer (so the
DEM-phi pressure model must equal the paper's).

    syntheticDem.py OUTDIR
"""
import math
import os
import sys
import warnings

import h5py
import numpy as np
from rockice.reference import ICE_ICE, ROCK_ROCK, Column, bagnold_velocity, contact_probs, inertial_number

LAW_X = (0.40, 0.70, 0.35)          # synthetic rock law, not Table 1's
DS, SLAB, Z_BED, H, NSLAB = 0.005, 0.01, 0.0085, 0.1, 13
G = 9.81


def slab_mean(f, lo, hi, n=2001):
    a, b = max(lo - Z_BED, 0), min(hi - Z_BED, H)
    if b <= a:
        return 0.0
    zz = np.linspace(a, b, n)
    return float(np.trapz(f(zz), zz)/(b - a))


def write(path, params, prof, static=False):
    with h5py.File(path, "w") as f:
        for k, v in params.items():
            f.attrs["params." + k] = v
        f.attrs["demProfiles.z_bed_m"] = Z_BED
        f.attrs["demProfiles.z_surface_m"] = Z_BED + H
        f.attrs["demProfiles.H_m"] = H
        f.attrs["demProfiles.slab_thickness_m"] = SLAB
        f.attrs["wall_total_s"] = 1000.0
        f.attrs["cores"] = 1
        f.attrs["steady"] = "True"
        f.attrs["static"] = "True" if static else "False"
        f.attrs["synthetic"] = "validation/profiles/syntheticDem.py"
        g = f.create_group("profiles")
        for k, v in prof.items():
            g[k] = np.asarray(v, dtype=float)


def base_profiles(theta, Ci_slab, d_r, d_i):
    z_lo = SLAB*np.arange(NSLAB)
    z_hi = z_lo + SLAB
    z = z_lo + 0.5*SLAB
    inside = (z > Z_BED) & (z < Z_BED + H)
    C = np.where(inside, Ci_slab, np.nan)
    rho = np.where(inside, C*1000 + (1 - C)*2500, np.nan)
    d = np.where(inside, C*d_i + (1 - C)*d_r, np.nan)
    phi = np.where(inside, 0.6, 0.0)
    f_rr, f_ii, f_ri = contact_probs(C, d_r, d_i)
    return dict(z=z, z_lo=z_lo, z_hi=z_hi, C_i=C, rho=rho, d=d, phi=phi, f_rr=f_rr, f_ii=f_ii,
                f_ri=f_ri), inside


def mixture(outdir):
    theta, R = 16.0, 0.7
    d_r = DS*max(R, 1)
    d_i = d_r/R
    z = SLAB*np.arange(NSLAB) + 0.5*SLAB
    zeta = (z - Z_BED)/H
    Ci = np.where(zeta < 0.45, 0.3, 0.95)
    Ci = np.where(np.abs(zeta - 0.45) < 0.05, 0.625, Ci)
    prof, inside = base_profiles(theta, Ci, d_r, d_i)
    laws = {"rr": ROCK_ROCK, "ii": ICE_ICE, "ri": ICE_ICE}
    col = Column(theta, H, (d_r, 2500), (d_i, 1000), laws, lam=0.4, phi=0.6, g=G,
                 table=(zeta[inside]*H, Ci[inside]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sol = col.solve(1e-6, n0=200, max_nodes=50000)
    u = np.array([slab_mean(lambda x: sol.sol(x)[2], lo, hi) if ins else np.nan
                  for lo, hi, ins in zip(prof["z_lo"], prof["z_hi"], inside)])
    u[0] = 0.0
    prof["u"] = u
    mu = math.tan(math.radians(theta))
    P = np.where(inside, 0.6*G*math.cos(math.radians(theta))*col.weight_above(np.clip(z - Z_BED, 0, H)), 0)
    prof.update(P=P, tau=mu*P, mu=np.where(inside, mu, np.nan), I=np.full(NSLAB, np.nan),
                gammaDot=np.full(NSLAB, np.nan))
    write(os.path.join(outdir, "syn_mix_creep.h5"),
          dict(theta=theta, R=R, Ci=0.5, mu_rr=0.6, mu_ii=0.01, mu_ri=0.01, dS=DS, rhoR=2500.0,
               rhoI=1000.0, g=G), prof)
    return sol.status


def rock(outdir, theta):
    prof, inside = base_profiles(theta, np.zeros(NSLAB), DS, DS)
    mu = math.tan(math.radians(theta))
    I = inertial_number(mu, *LAW_X)
    bag = lambda x: bagnold_velocity(x, H, math.radians(theta), DS, 0.6, G, *LAW_X)
    prof["u"] = np.array([slab_mean(bag, lo, hi) if ins else np.nan
                          for lo, hi, ins in zip(prof["z_lo"], prof["z_hi"], inside)])
    prof["u"][0] = 0.0
    zc = np.clip(prof["z"] - Z_BED, 0, H)
    P = np.where(inside, 0.6*2500*G*math.cos(math.radians(theta))*(H - zc), 0)
    prof.update(P=P, tau=mu*P, mu=np.where(inside, mu, np.nan), I=np.where(inside, I, np.nan),
                gammaDot=np.where(inside, I/DS*np.sqrt(np.maximum(P, 1e-30)/2500), np.nan))
    write(os.path.join(outdir, f"syn_rock_t{theta:g}.h5"),
          dict(theta=float(theta), R=1.0, Ci=0.0, mu_rr=0.6, mu_ii=0.01, mu_ri=0.01, dS=DS,
               rhoR=2500.0, rhoI=1000.0, g=G), prof)


def rock_static(outdir, theta=19.0):
    prof, inside = base_profiles(theta, np.zeros(NSLAB), DS, DS)
    zc = np.clip(prof["z"] - Z_BED, 0, H)
    P = np.where(inside, 0.6*2500*G*math.cos(math.radians(theta))*(H - zc), 0)
    mu = math.tan(math.radians(theta))
    prof.update(u=np.where(inside, 0.0, np.nan), P=P, tau=mu*P, mu=np.where(inside, mu, np.nan),
                I=np.full(NSLAB, np.nan), gammaDot=np.full(NSLAB, np.nan))
    write(os.path.join(outdir, f"syn_rock_t{theta:g}.h5"),
          dict(theta=float(theta), R=1.0, Ci=0.0, mu_rr=0.6, mu_ii=0.01, mu_ri=0.01, dS=DS,
               rhoR=2500.0, rhoI=1000.0, g=G), prof, static=True)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    st = mixture(out)
    for th in (24, 27, 30):
        rock(out, th)
    rock_static(out)
    print(f"synthetic DEM cases in {out} (solve_bvp status {st})")


if __name__ == "__main__":
    main()
