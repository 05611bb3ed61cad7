#!/usr/bin/env python3
"""Checks of the study's derived figures (validation/dem/analyse.py) on
hand-made cases with known answers:

- creep_chains: a creeping layer run in two legs whose speed falls linearly
  gives that slope, the extrapolated time to 0.01 sqrt(gH) and the legs in
  order; a flat creep gives no falling trend; a layer at rest is left out.
- shear_single_phase: a mixture whose mu is exactly the contact-weighted
  sum of its single-phase runs' mu gives 0 in that column, and the offset-law
  column adds sum p_k (mu_k - Table 1 row_k) to Eq. 2.
- shear_offset_pivot: one cell per (C_i, shear rate), the *_rhoI1000 runs
  left out.
- contact_fraction_rms: Eqs. 3-5 are exact at C_i = 0 and 1 (p_rr = 1 at
  C_i = 0, p_ii = 1 at C_i = 1, no NaN), and a bulk slab at C_i = 0 or 1
  counts in the rms of the measured contact fractions.

Run: /usr/bin/python3 validation/dem/tests/test_analyse.py (exit 1 on a
failure)."""
import math
import sys

import numpy as np
from rockice import reference, study

analyse = study.import_script("validation/dem/analyse.py")

FAIL = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAIL.append(what)


def chute(name, theta, t, u, Ci=0.0, start=None, us=0.02):
    H = 20 * 0.005
    c = {"name": name, "params.Ci": Ci, "params.theta": theta, "params.Hd": 20.0, "params.dS": 0.005,
         "_u_s": us, "ts": {"t": np.asarray(t, float), "u": np.asarray(u, float) * math.sqrt(analyse.G * H)}}
    if start:
        c["started_from.case"] = start
    return c


def table_rows(lines, first):
    return [l for l in lines if l.startswith("| %s |" % first)]


def test_creep_chains():
    tu = math.sqrt(0.1 / analyse.G)          # sqrt(H/g) [s]
    # 2 legs of 100 sqrt(H/g) each; speed 0.03 - 5e-5 t (t in sqrt(H/g))
    t = np.linspace(0, 100 * tu, 1001)
    s = lambda T: 0.03 - 5e-5 * T
    leg1 = chute("rock_t19", 19, t, s(t / tu))
    leg2 = chute("rock_t19_cont", 19, t, s(t / tu + 100), start="rock_t19")
    flat = chute("rock_t18", 18, t, 0.011 + 0.0 * t)
    rest = chute("ice_t7", 7, t, 0.0 * t, Ci=1.0, us=0.0)
    flowing = chute("rock_t25", 25, t, 1.0 + 0 * t, us=1.7)
    out = analyse.creep_chains([leg2, flat, rest, flowing, leg1])
    r19 = [l for l in out if l.startswith("| 19 | rock |")]
    r18 = [l for l in out if l.startswith("| 18 | rock |")]
    check(len(r19) == 1 and len(r18) == 1, "one row per creeping angle")
    check(not any(l.startswith("| 7 |") or l.startswith("| 25 |") for l in out), "rest and flowing left out")
    f = [x.strip() for x in r19[0].split("|")]
    check(f[3].startswith("rock_t19 ") and "; rock_t19_cont " in f[3], "legs in order: " + f[3])
    check(abs(float(f[4]) - 200) < 0.5, "total time 200 sqrt(H/g): " + f[4])
    # mean speed over the chain: s(100) = 0.025
    check(abs(float(f[5]) - 0.025) < 2e-4, "mean speed 0.025: " + f[5])
    # slope per 100 relative to the mean: -5e-3 / 0.025 = -20 %
    trend = float(f[7].split("+-")[0].replace("%", ""))
    check(abs(trend + 20.0) < 0.2, "trend -20 %% per 100: %s" % f[7])
    # extrapolated rest: 0.03 - 5e-5 t = 0.01 at t = 400
    reach = float(f[8].split("=")[1])
    check(abs(reach - 400) < 2, "at rest at t = 400: " + f[8])
    f18 = [x.strip() for x in r18[0].split("|")]
    check("falling" in f18[8] or "within" in f18[8], "a flat creep has no extrapolated rest: " + f18[8])


def shear_case(name, Ci, gd, mu_ii=0.01, rhoI=2500.0):
    return {"name": name, "params.Ci": Ci, "params.gd": gd, "params.mu_rr": 0.6, "params.mu_ii": mu_ii,
            "params.mu_ri": 0.1, "params.rhoI": rhoI}


def shear_res(c, mu, I, p=(0.25, 0.25, 0.5), Ci=None):
    laws = analyse.shear_laws(c)
    if c["params.Ci"] in (0.0, 1.0):
        eq2 = reference.muI(I, *laws["rr" if c["params.Ci"] == 0 else "ii"])
    else:
        eq2 = reference.muI(I, *reference.mixture_law(*p, laws))
    return {"name": c["name"], "n_bulk": 5, "Ci": c["params.Ci"] if Ci is None else Ci, "I": I, "mu": mu,
            "mu_std": 0.001, "mu_eq2": eq2, "p_rr": p[0], "p_ii": p[1], "p_ri": p[2]}


def test_shear_single_phase():
    I = 0.35
    rock = shear_case("shear_rock_gd45", 0.0, 45)
    ice = shear_case("shear_ice_gd45", 1.0, 45)
    m01 = shear_case("shear_mu0.1_gd45", 1.0, 45, mu_ii=0.1)
    mix = shear_case("shear_C0.5_gd45", 0.5, 45)
    old = shear_case("shear_C0.5_gd45_rhoI1000", 0.5, 45, rhoI=1000.0)
    mus = {"rr": 0.49, "ii": 0.36, "ri": 0.42}
    p = (0.25, 0.25, 0.5)
    mu_mix = p[0] * mus["rr"] + p[1] * mus["ii"] + p[2] * mus["ri"]
    shear = [rock, ice, m01, mix, old]
    res = [shear_res(rock, mus["rr"], I), shear_res(ice, mus["ii"], I), shear_res(m01, mus["ri"], I),
           shear_res(mix, mu_mix, I, p), shear_res(old, 0.40, 0.30, p)]
    out = analyse.shear_single_phase(shear, res)
    single = [l for l in out if l.startswith("|") and l.split("|")[1].strip() in ("shear_rock_gd45", "shear_ice_gd45", "shear_mu0.1_gd45")]
    check(len(single) == 3, "three single-phase rows")
    rows = table_rows(out, "shear_C0.5_gd45")
    check(len(rows) == 1, "the rho_i 2500 mixture only (rhoI1000 left out)")
    f = [x.strip() for x in rows[0].split("|")]
    check(abs(float(f[11])) < 1e-4, "mixture = weighted sum of single-phase mu: DEM - it = " + f[11])
    laws = analyse.shear_laws(mix)
    off = sum(pk * (mus[k] - reference.muI(I, *laws[k])) for pk, k in zip(p, ("rr", "ii", "ri")))
    e2 = reference.muI(I, *reference.mixture_law(*p, laws))
    check(abs(float(f[8]) - (e2 + off)) < 1e-4, "offset-law Eq. 2 = Eq. 2 + sum p_k offset_k: %s vs %.4f" % (
        f[8], e2 + off))
    pv = analyse.shear_offset_pivot(shear, res)
    cells = table_rows(pv, "0.5")
    check(len(cells) == 1 and ("%+.4f" % (mu_mix - e2)) in cells[0], "pivot cell C_i 0.5, gd 45")


def test_contact_probs_at_pure_ends():
    for R in (0.5, 1.0, 2.0):
        p0 = analyse.case_contact_probs(np.array([0.0]), R, 0.005)
        p1 = analyse.case_contact_probs(np.array([1.0]), R, 0.005)
        check(all(np.isfinite(q[0]) for q in p0 + p1), "R %g: Eqs. 3-5 finite at C_i = 0 and 1" % R)
        check(tuple(float(q[0]) for q in p0) == (1.0, 0.0, 0.0), "R %g: C_i = 0 gives p_rr = 1" % R)
        check(tuple(float(q[0]) for q in p1) == (0.0, 1.0, 0.0), "R %g: C_i = 1 gives p_ii = 1" % R)
    # a mixture case with four bulk slabs: pure rock at the base (C_i = 0),
    # pure ice at the top (C_i = 1), two mixed slabs in between; measured
    # contact fractions equal to Eqs. 3-5 except f_rr of the C_i = 0 slab,
    # 0.1 below its p_rr = 1, so rms(f_rr - p_rr) = sqrt(0.1^2/4) = 0.05
    R, dS, h = 2.0, 0.005, 0.01
    z = h * (np.arange(6) + 0.5)
    C = np.array([0.0, 0.0, 0.3, 0.7, 1.0, 1.0])
    q = reference.contact_probs(C, *reference.diameters(R, dS))
    f_rr = q[0].copy()
    f_rr[1] -= 0.1
    c = {"params.R": R, "params.dS": dS, "demProfiles.slab_thickness_m": h,
         "demProfiles.z_bed_m": 0.0, "demProfiles.z_surface_m": 6 * h,
         "p": {"z": z, "C_i": C, "f_rr": f_rr, "f_ii": q[1], "f_ri": q[2],
               "mu": np.full(6, 0.4), "P": np.full(6, 100.0)}}
    check(int(analyse.bulk(c).sum()) == 4, "four bulk slabs, C_i 0 to 1")
    rms = analyse.contact_fraction_rms(c)
    check(abs(rms[0] - 0.05) < 1e-12 and rms[1] < 1e-12 and rms[2] < 1e-12,
          "the C_i = 0 slab counts: rms(f_rr - p_rr) 0.05, the others 0: %s" % rms)


if __name__ == "__main__":
    test_creep_chains()
    test_shear_single_phase()
    test_contact_probs_at_pure_ends()
    print("%d failure(s)" % len(FAIL))
    sys.exit(1 if FAIL else 0)
