#!/usr/bin/python3
"""Study of the DEM reference set: reads validation/dem/data/*.h5 and
data/runs/*.json and writes validation/dem/study.md (tables) and
validation/dem/plots/*.png.

    /usr/bin/python3 validation/dem/analyse.py

- per chute case: steadiness, cost, bulk mu = tau/P against tan(theta),
  surface speed, solid fraction, Bagnold exponent of u(z), I range;
- mu(I) fits (Eq. 1) of pure rock and pure ice against Table 1's
  gravity-driven rows (target: mu1 within 0.03);
- flowing ranges (rock must not flow at 19 deg, ice not at 7 deg) and the
  flowing range of each species from all angles run;
- contact fractions of the mixtures against Eqs. 3-5;
- segregation: Delta COM / Delta COM_fin and t_seg / sqrt(H/g);
- planar shear (Section 3.2, Fig. 5b): bulk mu and I of each case against
  Eq. 2 with Table 1's planar-shear rows weighted by Eqs. 3-5 at the
  measured C_i, contact fractions against Eqs. 3-5, the imposed shear rate
  against the measured u(z);
- the size effect (rock_t25 against rock_t25_L35x20), once the larger case
  is in;
- the cost of every run (data/runs/*.json).
Every section says which cases are in; re-running after new cases land
regenerates everything. Needs numpy, scipy, h5py, matplotlib (Debian
python3-* packages). DEM_DATA, DEM_PLOTS, DEM_STUDY, DEM_QUEUE override the
folders and files (used by the tests).
"""
import glob
import json
import math
import os
import re

import h5py
import numpy as np
from scipy.optimize import curve_fit
from rockice.dem import attribute
from rockice.reference import TABLE1, TABLE1_SHEAR, contact_probs, diameters, mixture_law, muI

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.environ.get("DEM_DATA", os.path.join(HERE, "data"))
PLOTS = os.environ.get("DEM_PLOTS", os.path.join(HERE, "plots"))
QUEUE = os.environ.get("DEM_QUEUE", os.path.join(HERE, "queue", "reference.txt"))
# Table 1's planar-shear rows (TABLE1_SHEAR): Section 3.2, the dashed
# predictions of Fig. 5b put "the best-fit mu(I) coefficients of single-phase
# flows" of Fig. 5a (the planar-shear single-phase runs) into Eq. 2, so the
# planar-shear mixtures are compared with these rows.
G = 9.81
# planar shear: slabs whose centre lies closer than this (in small diameters)
# to the base or the lid are wall layers and left out of the bulk
SHEAR_WALL_EXCL_D = 3.0
# size effect: the reference case and its larger-domain twin
SIZE_PAIR = ("rock_t25", "rock_t25_L35x20")
NAN = float("nan")
# our own gravity-driven mu(I) fits by contact friction (filled by main()'s
# single-phase section; the planar-shear section compares with them)
CHUTE_FITS = {}


def load(path):
    with h5py.File(path, "r") as f:
        c = {}
        for k in f.attrs:
            c[k] = attribute(f, k)
        # the file name is the case's identity (a case renamed after its run,
        # e.g. *_rhoI1000, keeps its old name in the HDF5 metadata)
        c["name"] = os.path.splitext(os.path.basename(path))[0]
        c["p"] = {k: f["profiles"][k][:] for k in f["profiles"]}
        c["ts"] = {k: f["timeseries"][k][:] for k in f["timeseries"]}
    return c


def bulk(c):
    """Slabs inside the layer, one slab away from bed and surface."""
    p = c["p"]
    h = c["demProfiles.slab_thickness_m"]
    zb, zs = c["demProfiles.z_bed_m"], c["demProfiles.z_surface_m"]
    return (p["z"] > zb + h) & (p["z"] < zs - h) & np.isfinite(p["mu"]) & (p["P"] > 0)


def bagnold(c):
    p = c["p"]
    zb, H = c["demProfiles.z_bed_m"], c["demProfiles.H_m"]
    zeta = (p["z"] - zb) / H
    m = (zeta > 0) & (zeta < 1) & np.isfinite(p["u"])
    if m.sum() < 4:
        return float("nan"), float("nan"), float("nan")

    def f(z, us, a):
        return us * (1 - np.clip(1 - z, 0, None) ** a)
    try:
        (us, a), _ = curve_fit(f, zeta[m], p["u"][m], p0=(max(p["u"][m].max(), 1e-6), 1.5),
                               bounds=([0, 0.2], [np.inf, 5]))
    except RuntimeError:
        return float("nan"), float("nan"), float("nan")
    res = p["u"][m] - f(zeta[m], us, a)
    ss = ((p["u"][m] - p["u"][m].mean()) ** 2).sum()
    return a, us, 1 - (res ** 2).sum() / ss if ss > 0 else float("nan")


def case_contact_probs(Ci, R, dS):
    """Eqs. 3-5 (rockice.reference.contact_probs): p_rr, p_ii, p_ri at ice
    fractions Ci (clipped to [0, 1]) of a case of size ratio R and small
    diameter dS."""
    return contact_probs(np.clip(Ci, 0, 1), *diameters(R, dS))


def contact_fraction_rms(c):
    """rms(f_k - p_k) of a mixture case over its bulk slabs, k = rr, ii, ri:
    the measured contact fractions against Eqs. 3-5 at each slab's C_i (nan
    without a bulk slab)."""
    p = c["p"]
    b = bulk(c) & np.isfinite(p["C_i"]) & np.isfinite(p["f_rr"])
    if not b.any():
        return [NAN] * 3
    q = case_contact_probs(p["C_i"][b], c["params.R"], c["params.dS"])
    return [math.sqrt(np.mean((p[k][b] - qk) ** 2)) for k, qk in zip(("f_rr", "f_ii", "f_ri"), q)]


def save_plot(fig, name):
    """Write plots/<name>.png and close the figure."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(os.path.join(PLOTS, name + ".png"), dpi=110)
    plt.close(fig)


def labels(ax, xlabel, ylabel, fontsize=7):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=fontsize)


def is_shear(c):
    """A planar shear cell case (templates/shear.in) rather than a chute."""
    return "shear" in str(c.get("template", "")) or "params.gd" in c


def fnum(v):
    """A number from an attribute or record entry (None, '' -> nan)."""
    if v in (None, ""):
        return NAN
    try:
        return float(v)
    except (TypeError, ValueError):
        return NAN


def truthy(v):
    return v in (True, 1, "True", "true", "1")


def load_runs(data=None):
    """data/runs/*.json: the runner's record of every case (name -> dict)."""
    runs = {}
    for f in sorted(glob.glob(os.path.join(data or DATA, "runs", "*.json"))):
        with open(f) as fh:
            m = json.load(fh)
        runs[m.get("name", os.path.splitext(os.path.basename(f))[0])] = m
    return runs


def queued(pred=lambda args: True):
    """Case names of queue/reference.txt whose runCase arguments satisfy pred."""
    names = []
    if os.path.exists(QUEUE):
        for line in open(QUEUE):
            w = line.split("#", 1)[0].split()
            if w and pred(w[1:]):
                names.append(w[0])
    return names


def shear_laws(c):
    """Table 1 planar-shear rows for the case's three contact frictions (None
    when a friction has no row)."""
    laws = {}
    for k in ("rr", "ii", "ri"):
        row = TABLE1_SHEAR.get(round(c["params.mu_" + k], 3))
        if row is None:
            return None
        laws[k] = row
    return laws


def shear_bulk(c, excl_d=SHEAR_WALL_EXCL_D):
    """Bulk slabs of the shear cell: centre at least excl_d small diameters from
    the base (z_bed) and the lid (z_surface), finite mu and I, P > 0."""
    p = c["p"]
    dS = c["params.dS"]
    zb, zs = c["demProfiles.z_bed_m"], c["demProfiles.z_surface_m"]
    return ((p["z"] - zb >= excl_d * dS) & (zs - p["z"] >= excl_d * dS) & np.isfinite(p["mu"]) &
            (p["P"] > 0) & np.isfinite(p["I"]) & (p["I"] > 0) & np.isfinite(p["u"]))


def shear_analysis(c, excl_d=SHEAR_WALL_EXCL_D):
    """Planar shear cell (Section 3.2): bulk mu = tau/P and I, the imposed
    shear-rate check, contact fractions against Eqs. 3-5 and mu against Eq. 2
    (Table 1 planar-shear rows weighted by Eqs. 3-5 at the measured C_i of
    each slab, at the slab's measured I). Returns a dict (nan where there is
    no bulk slab)."""
    p = c["p"]
    b = shear_bulk(c, excl_d)
    r = {"name": c["name"], "n_bulk": int(b.sum()), "Ci_nominal": c["params.Ci"], "gd_imposed": c["params.gd"],
         "P_imposed": c.get("params.P", NAN), "steady": c.get("steady")}
    if r["n_bulk"] == 0:
        return r
    z, u = p["z"][b], p["u"][b]
    r["Ci"] = float(np.mean(p["C_i"][b]))
    r["mu"], r["mu_std"] = float(np.mean(p["mu"][b])), float(np.std(p["mu"][b]))
    r["I"] = float(np.mean(p["I"][b]))
    r["I_min"], r["I_max"] = float(np.min(p["I"][b])), float(np.max(p["I"][b]))
    r["P"] = float(np.mean(p["P"][b]))
    r["phi"] = float(np.mean(p["phi"][b]))
    r["gd_profile"] = float(np.mean(p["gammaDot"][b]))
    # spheres that got through the lid (the lid is a 1.5 d random layer and a
    # few, ice above all, slip through its gaps): solid volume in slabs more
    # than 2 small diameters above the lid's bottom over all flowing solid
    phi_all = np.nan_to_num(p["phi"])
    above = p["z"] > c["demProfiles.z_surface_m"] + 2 * c["params.dS"]
    r["escaped"] = float(phi_all[above].sum() / phi_all.sum()) if phi_all.sum() > 0 else NAN
    # imposed shear rate: least-squares line through the bulk u(z)
    if len(z) >= 2:
        slope, icpt = np.polyfit(z, u, 1)
        lin = slope * z + icpt
        ss = ((u - u.mean()) ** 2).sum()
        r["gd_fit"] = float(slope)
        r["lin_R2"] = float(1 - ((u - lin) ** 2).sum() / ss) if ss > 0 else NAN
        # largest departure from the line, relative to the bulk's velocity span
        r["lin_maxdev"] = float(np.max(np.abs(u - lin)) / (abs(slope) * (z.max() - z.min()))) \
            if slope != 0 and z.max() > z.min() else NAN
        # zero of the line against the bed height of the profile (slip at the base)
        r["u_zero_z_over_dS"] = float((-icpt / slope - c["demProfiles.z_bed_m"]) / c["params.dS"]) \
            if slope != 0 else NAN
    else:
        r["gd_fit"] = r["lin_R2"] = r["lin_maxdev"] = r["u_zero_z_over_dS"] = NAN
    # contact fractions over the bulk from the contact counts (Eq. 3-5 check)
    n = {k: float(np.nansum(p["n_" + k][b])) for k in ("rr", "ii", "ri")}
    ntot = sum(n.values())
    for k in ("rr", "ii", "ri"):
        r["f_" + k] = n[k] / ntot if ntot > 0 else NAN
    prr, pii, pri = case_contact_probs(p["C_i"][b], c["params.R"], c["params.dS"])
    r["p_rr"], r["p_ii"], r["p_ri"] = float(np.mean(prr)), float(np.mean(pii)), float(np.mean(pri))
    laws = shear_laws(c)
    if laws is None:
        r["mu_eq2"] = r["mu_eq2_f"] = NAN
        return r
    I = p["I"][b]
    # Eq. 2 with Eqs. 3-5 at each slab's C_i, Eq. 1 at each slab's I
    m_eq2 = muI(I, *mixture_law(prr, pii, pri, laws))
    # the same with the measured contact fractions of each slab as the weights
    f = [p["f_" + k][b] for k in ("rr", "ii", "ri")]
    m_eq2f = muI(I, *mixture_law(f[0], f[1], f[2], laws))
    r["mu_eq2"], r["mu_eq2_f"] = float(np.mean(m_eq2)), float(np.mean(m_eq2f))
    r["rms_eq2"] = float(np.sqrt(np.mean((p["mu"][b] - m_eq2) ** 2)))
    return r


def flow_state(c, run):
    """(u_max/sqrt(gH), static flag, u_s/sqrt(gH) of the profile) of a chute
    case. u_max is the runner's steadiness measure recomputed from the time
    series: the largest mean down-slope speed of the flowing spheres over the
    last steadiness window before the averaging stage, over sqrt(g Hd dS).
    The static flag is the runner's (None when its record predates the flag)."""
    ts = c["ts"]
    t0 = fnum(c.get("average.t_start"))
    w = fnum(c.get("window_s"))
    m = (ts["t"] <= t0 + 1e-9) & (ts["t"] >= t0 - w - 1e-9) if np.isfinite(t0) and np.isfinite(w) else \
        np.ones_like(ts["t"], dtype=bool)
    umax = float(np.max(np.abs(ts["u"][m]))) / math.sqrt(c["params.g"] * c["params.Hd"] * c["params.dS"]) \
        if m.any() else NAN
    # kinetic energy of the second half of that window over the first (< 1: decelerating)
    ke = ts["ke"][m]
    h = len(ke) // 2
    ke_ratio = float(np.mean(ke[h:]) / np.mean(ke[:h])) if h > 0 and np.mean(ke[:h]) > 0 else NAN
    # and over the whole run: that window's mean KE over the first window's (t = 0 to w)
    m0 = ts["t"] <= ts["t"][0] + w if np.isfinite(w) else np.zeros_like(m)
    ke_run = float(np.mean(ke) / np.mean(ts["ke"][m0])) if m0.any() and ke.size and np.mean(ts["ke"][m0]) > 0 \
        else NAN
    st = (run or {}).get("static", c.get("static"))
    return umax, (truthy(st) if st not in (None, "") else None), c["_u_s"], ke_ratio, ke_run


def size_effect(cases, pair=SIZE_PAIR, nz=21):
    """The reduced domain against the larger one at the same angle: u(z)/sqrt(gH)
    at common z/H, bulk mu, I, phi, surface speed, Bagnold exponent. None when
    either case is missing."""
    byname = {c["name"]: c for c in cases}
    if pair[0] not in byname or pair[1] not in byname:
        return None
    out = {}
    zeta = np.linspace(0.1, 0.9, nz)
    prof = []
    for nm in pair:
        c = byname[nm]
        p = c["p"]
        H = c["demProfiles.H_m"]
        zb = c["demProfiles.z_bed_m"]
        m = np.isfinite(p["u"]) & (p["z"] > zb) & (p["z"] < c["demProfiles.z_surface_m"])
        zz = (p["z"][m] - zb) / H
        prof.append(np.interp(zeta, zz, p["u"][m] / math.sqrt(G * H)))
        b = bulk(c)
        out[nm] = {"particles": c.get("particles", NAN), "Lxd": c["params.Lxd"], "Lyd": c["params.Lyd"],
                   "H": H, "u_s": c["_u_s"], "mu": float(np.nanmean(p["mu"][b])),
                   "I": float(np.nanmean(p["I"][b])), "phi": float(np.nanmean(p["phi"][b])),
                   "bagnold": c["_bag"], "steady": c.get("steady")}
        t1 = TABLE1.get(round(c["params.mu_rr"], 3))
        out[nm]["mu_minus_table1"] = out[nm]["mu"] - muI(out[nm]["I"], *t1) if t1 else NAN
    du = prof[1] - prof[0]
    out["zeta"] = zeta
    out["u"] = prof
    out["max_abs_du"] = float(np.max(np.abs(du)))
    out["rms_du"] = float(np.sqrt(np.mean(du ** 2)))
    out["max_rel_du"] = float(np.max(np.abs(du)) / max(np.max(np.abs(prof[1])), 1e-12))
    return out


def main():
    files = sorted(glob.glob(os.path.join(DATA, "*.h5")))
    allc = [load(f) for f in files]
    runs = load_runs()
    cases = [c for c in allc if not is_shear(c)]
    shear = [c for c in allc if is_shear(c)]
    os.makedirs(PLOTS, exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = ["# DEM reference set: study", "",
           "Generated by `validation/dem/analyse.py` from `data/*.h5` and `data/runs/*.json` "
           "(do not edit by hand; re-run it when cases land).", "",
           "In: %d chute and %d planar-shear profiles of the %d cases of `queue/reference.txt`." % (
               len(cases), len(shear), len(queued())), ""]
    out += ["## Cases", "",
            "| case | theta | R | C_i | mu_ri | steady | t_flow [s] | t/sqrt(H/g) | wall [s] | wall per sim s | "
            "particles | steps | bulk mu | tan theta | u_s/sqrt(gH) | phi bulk | Bagnold a (R^2) | I range |",
            "|" + "---|" * 18]
    for c in cases:
        b = bulk(c)
        p = c["p"]
        H = c["demProfiles.H_m"]
        th = c["params.theta"]
        mu_b = np.nanmean(p["mu"][b]) if b.any() else NAN
        zs = c["demProfiles.z_surface_m"]
        top = np.where((p["z"] < zs) & np.isfinite(p["u"]))[0]
        us = p["u"][top[-1]] if len(top) else NAN
        a, _, r2 = bagnold(c)
        Ir = (np.nanmin(p["I"][b]), np.nanmax(p["I"][b])) if b.any() else (NAN,) * 2
        c["_u_s"] = us / math.sqrt(G * H)
        if not c["_u_s"] > 0.01:
            a = r2 = NAN     # a layer at rest has no velocity profile to fit
        c["_mu_b"] = mu_b
        c["_bag"] = a
        out.append("| %s | %g | %g | %g | %g | %s | %.2f | %.0f | %.0f | %.0f | %d | %d | %.3f | %.3f | %.3f | "
                   "%.3f | %.2f (%.4f) | %.3f-%.3f |" % (
                       c["name"], th, c["params.R"], c["params.Ci"], c["params.mu_ri"], c.get("steady"),
                       fnum(c.get("t_flow_total_s")), fnum(c.get("t_flow_total_s")) / c["tau_s"],
                       fnum(c.get("wall_total_s")), fnum(c.get("wall_per_sim_s")), c.get("particles", 0),
                       c.get("steps_total", 0), mu_b, math.tan(math.radians(th)), c["_u_s"],
                       np.nanmean(p["phi"][b]) if b.any() else NAN, a, r2, Ir[0], Ir[1]))
    out.append("")

    # ---- mu(I) of the single-phase flows
    out += ["## mu(I) of the single-phase flows (Eq. 1) against Table 1 (gravity-driven)", "",
            "Bulk slabs (one slab away from bed and surface) of the flowing cases "
            "(u_s/sqrt(gH) > 0.05); the first row of each species fits every flowing angle, the second only the "
            "angles whose run met the steadiness test; in brackets the standard errors of the least-squares fit "
            "(scipy curve_fit covariance). Target: mu1 within 0.03 of Table 1.", "",
            "| species | mu_con | cases | angles | mu1 | mu2 | I0 | Table 1 mu1 | mu2 | I0 | mu1 - Table 1 | "
            "within 0.03? |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    fig, ax = plt.subplots(figsize=(5, 4))
    for sp, Cival, mukey, col in (("rock", 0.0, "params.mu_rr", "k"), ("ice", 1.0, "params.mu_ii", "b")):
        flowing = [c for c in cases if c["params.Ci"] == Cival and c["_u_s"] > 0.05]
        if not flowing:
            continue
        mc = flowing[0][mukey]
        t1 = TABLE1.get(round(mc, 3))
        for which, sel in (("all flowing", flowing), ("steady only", [c for c in flowing if truthy(c.get("steady"))])):
            I = np.concatenate([c["p"]["I"][bulk(c)] for c in sel]) if sel else np.array([])
            mu = np.concatenate([c["p"]["mu"][bulk(c)] for c in sel]) if sel else np.array([])
            if which == "all flowing":
                ax.plot(I, mu, "x", color=col, label="%s DEM (%d cases)" % (sp, len(sel)))
            fit, se = (NAN,) * 3, (NAN,) * 3
            if len(sel) >= 3 and len(I) >= 6:
                try:
                    fit, cov = curve_fit(muI, I, mu, p0=t1 if t1 else (0.3, 0.6, 0.3),
                                         bounds=([0, 0, 1e-4], [2, 3, 10]))
                    se = np.sqrt(np.diag(cov))
                except RuntimeError:
                    pass
            Ig = np.logspace(-3, 0.3, 100)
            if which == "all flowing" and np.all(np.isfinite(fit)):
                ax.plot(Ig, muI(Ig, *fit), "-", color=col, label="%s fit" % sp)
            if which == "all flowing" and t1:
                ax.plot(Ig, muI(Ig, *t1), "--", color=col, alpha=0.6, label="%s Table 1" % sp)
            d1 = fit[0] - t1[0] if t1 and np.isfinite(fit[0]) else NAN
            if which == "all flowing" and np.all(np.isfinite(fit)):
                CHUTE_FITS[round(mc, 3)] = tuple(float(v) for v in fit)
            out.append("| %s (%s) | %g | %d | %s | %.3f (%.3f) | %.3f (%.3f) | %.3f (%.3f) | %s | %s | %s | %s | %s |" % (
                sp, which, mc, len(sel), ", ".join("%g" % c["params.theta"] for c in sel), fit[0], se[0], fit[1],
                se[1], fit[2], se[2],
                *(("%.3f" % v) for v in (t1 or (NAN,) * 3)),
                "%+.3f" % d1 if np.isfinite(d1) else "n/a",
                ("yes" if abs(d1) <= 0.03 else "no") if np.isfinite(d1) else "n/a"))
    ax.set_xscale("log")
    out += ["", "(a fit needs at least three angles; nan / n/a until then)", "",
            "Each case against Table 1's law at its own bulk I:", "",
            "| case | theta | steady | mean bulk I | mean bulk mu | Table 1 mu(I) | DEM - Table 1 |",
            "|---|---|---|---|---|---|---|"]
    for c in cases:
        if c["params.Ci"] not in (0.0, 1.0) or not c["_u_s"] > 0.05:
            continue
        b = bulk(c)
        Ib, mb = np.nanmean(c["p"]["I"][b]), np.nanmean(c["p"]["mu"][b])
        t1 = TABLE1.get(round(c["params.mu_rr"] if c["params.Ci"] == 0 else c["params.mu_ii"], 3))
        mt = muI(Ib, *t1) if t1 else NAN
        out.append("| %s | %g | %s | %.4f | %.4f | %.4f | %+.4f |" % (
            c["name"], c["params.theta"], c.get("steady"), Ib, mb, mt, mb - mt))
    labels(ax, "I", "mu = tau/P", 7)
    fig.tight_layout()
    fig.savefig(os.path.join(PLOTS, "muI_single_phase.png"), dpi=110)
    plt.close(fig)
    out.append("")
    out.append("Plot: `plots/muI_single_phase.png`.")
    out.append("")

    # ---- flowing ranges
    out += flowing_ranges(cases, runs, plt)

    # ---- contact fractions and segregation of the mixtures
    mix = [c for c in cases if 0 < c["params.Ci"] < 1]
    if mix:
        out += ["## Mixtures: segregation and contact fractions (Eqs. 3-5)", "",
                "| case | dCOM/dCOM_fin (window) | t_seg [s] | t_seg/sqrt(H/g) | rms(f_rr - p_rr) | "
                "rms(f_ii - p_ii) | rms(f_ri - p_ri) |", "|---|---|---|---|---|---|---|"]
        fig, axs = plt.subplots(1, 3, figsize=(11, 3.5))
        for c in mix:
            p = c["p"]
            b = bulk(c) & np.isfinite(p["C_i"]) & np.isfinite(p["f_rr"])
            rms = contact_fraction_rms(c)
            ts = fnum(c.get("t_seg_s"))
            out.append("| %s | %.3f | %.2f | %.0f | %.3f | %.3f | %.3f |" % (
                c["name"], c["demProfiles.dCOM_over_fin_window"], ts, ts / c["tau_s"], *rms))
            for ax, k in zip(axs, ("f_rr", "f_ii", "f_ri")):
                ax.plot(p["C_i"][b], p[k][b], "o", ms=3, label=c["name"])
        fig2, ax2 = plt.subplots(figsize=(5, 3.5))
        for c in mix:
            ts = c["ts"]
            ax2.plot(ts["t"] / c["tau_s"], ts["dCOM_over_fin"], "-", lw=1, label=c["name"])
            tsg = fnum(c.get("t_seg_s"))
            if np.isfinite(tsg):
                ax2.axvline(tsg / c["tau_s"], ls=":", lw=0.8, color=ax2.lines[-1].get_color())
        labels(ax2, "t / sqrt(H/g)", "dCOM / dCOM_fin", 6)
        save_plot(fig2, "segregation")
        Cg = np.linspace(0.01, 0.99, 99)
        for R in sorted(set(c["params.R"] for c in mix)):
            q = case_contact_probs(Cg, R, 0.005)
            for ax, qq in zip(axs, q):
                ax.plot(Cg, qq, "-", lw=1, label="Eqs 3-5 R=%g" % R)
        for ax, k in zip(axs, ("p_rr", "p_ii", "p_ri")):
            ax.set_xlabel("C_i")
            ax.set_ylabel(k)
        axs[0].legend(fontsize=5)
        save_plot(fig, "contact_fractions")
        out.append("")
        out.append("Plots: `plots/contact_fractions.png`, `plots/segregation.png` (dotted: t_seg).")
        out.append("")

    # ---- planar shear, size effect, costs
    out += planar_shear(shear, plt)
    out += size_effect_section(cases, plt)
    out += costs(runs)

    # ---- velocity profiles
    fig, ax = plt.subplots(figsize=(5, 4))
    for c in cases:
        p = c["p"]
        H = c["demProfiles.H_m"]
        m = np.isfinite(p["u"]) & (p["z"] > c["demProfiles.z_bed_m"]) & (p["z"] < c["demProfiles.z_surface_m"])
        ax.plot(p["u"][m] / math.sqrt(G * H), (p["z"][m] - c["demProfiles.z_bed_m"]) / H, "-o", ms=3,
                label=c["name"])
    labels(ax, "u / sqrt(gH)", "z / H", 6)
    save_plot(fig, "velocity_profiles")
    out.append("Plot: `plots/velocity_profiles.png` (chute cases).")
    with open(os.environ.get("DEM_STUDY", os.path.join(HERE, "study.md")), "w") as f:
        f.write("\n".join(out) + "\n")
    print("\n".join(out))


def flowing_ranges(cases, runs, plt=None):
    """Flowing-range section: every single-phase angle, flowing or at rest,
    the issue's two at-rest requirements, and each species' range."""
    # the flowing range: rock must not flow at 19 deg, ice not at 7 deg (the paper's
    # steady ranges: ice 9-23 deg, rock 21-35 deg, Section 2.1)
    req = {"rock": (19.0, (21, 35)), "ice": (7.0, (9, 23))}
    out = ["## Flowing ranges", "",
           "A case is at rest when the runner's static flag is set (mean speed below 0.01 sqrt(gH) over the "
           "steadiness window, `static` in `data/runs/*.json`) and flows when the profile's surface speed exceeds "
           "0.05 sqrt(gH); in between it is reported as creeping (the kinetic energy's ratios, second over first half "
           "of the last window and last over first window of the run, tell a layer still slowing down from one "
           "that keeps creeping). u_max: the largest mean down-slope speed of the flowing spheres over the last "
           "steadiness window before the averaging stage (the runner's measure). The issue requires rock at rest at 19 deg and "
           "ice at rest at 7 deg; the paper (Section 2.1) finds steady flow for ice at 9-23 deg and rock at "
           "21-35 deg.", "",
           "| case | theta | u_max/sqrt(gH) (runner window) | static flag | u_s/sqrt(gH) (profile) | final KE [J] | "
           "KE 2nd/1st half of window | KE last/first window | state | steady | required |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    ranges = {}
    for c in sorted(cases, key=lambda c: (c["params.Ci"], c["params.theta"])):
        if c["params.Ci"] not in (0.0, 1.0):
            continue
        sp = "rock" if c["params.Ci"] == 0 else "ice"
        umax, static, us, ke_ratio, ke_run = flow_state(c, runs.get(c["name"]))
        rest = static if static is not None else umax < 0.01
        state = "at rest" if rest else ("flows" if us > 0.05 else "creeps")
        th = c["params.theta"]
        ranges.setdefault(sp, []).append((th, state, truthy(c.get("steady"))))
        need = ""
        if abs(th - req[sp][0]) < 1e-9:
            need = "at rest: %s" % ("met" if state == "at rest" else "NOT met")
        ke = c["ts"].get("ke", np.array([NAN]))[-1]
        out.append("| %s | %g | %.4f | %s | %.4f | %.3g | %.3f | %.3g | %s | %s | %s |" % (
            c["name"], th, umax, "-" if static is None else static, us, ke, ke_ratio, ke_run, state,
            c.get("steady"), need))
    out.append("")
    for sp in ("rock", "ice"):
        rows = ranges.get(sp, [])
        # an angle run in legs (--from a case of the same angle) counts once
        fl = sorted({t for t, s, _ in rows if s == "flows"})
        rest = sorted({t for t, s, _ in rows if s == "at rest"})
        unsteady = [t for t, s, st in rows if s == "flows" and not st]
        chk = req[sp][0]
        done = any(abs(t - chk) < 1e-9 for t, _, _ in rows)
        creep = sorted({t for t, s, _ in rows if s == "creeps"})
        line = "- %s: flows at %s; at rest at %s" % (
            sp, (", ".join("%g" % t for t in fl) + " deg") if fl else "no angle run",
            (", ".join("%g" % t for t in rest) + " deg") if rest else "no angle run")
        if creep:
            line += "; creeps at %s deg" % ", ".join("%g" % t for t in creep)
        if fl and rest and max(rest) < min(fl):
            line += "; so the lowest flowing angle lies in (%g, %g] deg (paper: %g deg)" % (
                max(rest), min(fl), req[sp][1][0])
        if fl:
            line += "; flowing range run: %g-%g deg (paper: %g-%g deg)" % (min(fl), max(fl), *req[sp][1])
        if unsteady:
            line += "; ran to tmax without meeting the steadiness test at %s deg (paper's highest steady angle: %g)" % (
                ", ".join("%g" % t for t in unsteady), req[sp][1][1])
        if not done:
            line += "; the %g deg check is not in yet" % chk
        out.append(line + ".")
    out.append("")
    out += creep_chains(cases, plt=plt)
    return out


def creep_chains(cases, nbin=6, plt=None):
    """Single-phase layers that neither flow nor rest, followed through their
    legs (a leg restarts from the previous one's restart file, --from): the
    mean down-slope speed of each leg and of each sixth of the chain, and the
    least-squares trend of the speed over the whole chain. A layer coming to
    rest shows a falling trend; a steady creep a flat one."""
    byname = {c["name"]: c for c in cases}
    ends = [c for c in cases if c["params.Ci"] in (0.0, 1.0) and c.get("_u_s", 1.0) <= 0.05
            and not any(d.get("started_from.case") == c["name"] for d in cases)]
    rows = []
    for c in sorted(ends, key=lambda c: (c["params.Ci"], c["params.theta"])):
        chain = [c]
        while chain[0].get("started_from.case") in byname:
            chain.insert(0, byname[chain[0]["started_from.case"]])
        H = c["params.Hd"] * c["params.dS"]
        tu, uu = math.sqrt(H / G), math.sqrt(G * H)
        t, u, legs, starts, T = [], [], [], [], 0.0
        for leg in chain:
            ts = leg["ts"]
            t.append((ts["t"] + T) / tu)
            u.append(ts["u"] / uu)
            legs.append("%s %.4f" % (leg["name"], np.mean(ts["u"]) / uu))
            T += float(ts["t"][-1])
            starts.append(T / tu)
        t, u = np.concatenate(t), np.concatenate(u)
        if u.size < 2 * nbin or not np.all(np.isfinite(u)):
            continue
        um = float(np.mean(u))
        if um < 0.01:
            continue     # at rest (listed above)
        # the trend from the means of the sixths: samples 0.1 sqrt(H/g) apart
        # are correlated (the creep is intermittent), the sixths much less so,
        # so their scatter gives the slope's standard error
        bins = [float(np.mean(b)) for b in np.array_split(u, nbin)]
        tb = [float(np.mean(b)) for b in np.array_split(t, nbin)]
        (slope, icpt), cov = np.polyfit(tb, bins, 1, cov=True)
        se = math.sqrt(cov[0][0])
        # time to the at-rest speed (0.01 sqrt(gH)) if the trend went on
        reach = (0.01 - icpt) / slope if slope + 2 * se < 0 else NAN
        rows.append({"c": c, "T": t[-1], "um": um, "slope": slope, "icpt": icpt, "se": se, "bins": bins,
                     "tb": tb, "legs": legs, "reach": reach, "t": t, "u": u, "new_legs": starts[:-1]})
    if not rows:
        return []
    out = ["Layers that creep, over all their legs (speeds in sqrt(gH), times in sqrt(H/g); trend: least-squares "
           "fit to the means of the six equal sixths of the chain, per 100 sqrt(H/g), relative to the chain's mean, "
           "with its standard error; at rest when extrapolated: when the trend line reaches 0.01 sqrt(gH)):", "",
           "| theta | species | legs (mean speed of each) | t total | mean speed | mean of each sixth | "
           "trend per 100 | at rest when extrapolated |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        c, um = r["c"], r["um"]
        out.append("| %g | %s | %s | %.0f | %.4f | %s | %+.1f +- %.1f %% | %s |" % (
            c["params.theta"], "rock" if c["params.Ci"] == 0 else "ice", "; ".join(r["legs"]), r["T"], um,
            " ".join("%.4f" % b for b in r["bins"]), 100 * 100 * r["slope"] / um, 100 * 100 * r["se"] / um,
            ("t = %.0f" % r["reach"]) if np.isfinite(r["reach"]) else
            ("no falling trend" if r["slope"] >= 0 else "trend within 2 standard errors of 0")))
    out.append("")
    if plt is not None:
        fig, ax = plt.subplots(figsize=(7, 3.5))
        for k, r in enumerate(rows):
            col = "C%d" % k
            lab = "%s %g deg" % ("rock" if r["c"]["params.Ci"] == 0 else "ice", r["c"]["params.theta"])
            ax.plot(r["t"], r["u"], "-", color=col, lw=0.5, alpha=0.5, label=lab + " (samples)")
            ax.plot(r["tb"], r["bins"], "o", color=col, label=lab + " (sixths)")
            ax.plot(r["t"], r["icpt"] + r["slope"] * r["t"], "--", color=col, lw=1, label=lab + " (trend)")
            for t0 in r["new_legs"]:
                ax.axvline(t0, color=col, lw=0.5, ls=":")
        ax.axhline(0.01, color="k", lw=0.8, ls=":", label="at rest below")
        labels(ax, "t / sqrt(H/g) (dotted verticals: a new leg)", "mean down-slope speed / sqrt(gH)", 6)
        save_plot(fig, "creep")
        out += ["Plot: `plots/creep.png` (the creeping layers' mean speed against time over all legs).", ""]
    return out


def shear_key(c):
    """(C_i, None) for a mixture of the shear set, (C_i, contact friction) for
    a single-phase run (C_i 0 or 1): the grouping of tables and plots."""
    Ci = c["params.Ci"]
    if Ci in (0.0, 1.0):
        return (Ci, round(c["params.mu_rr"] if Ci == 0 else c["params.mu_ii"], 3))
    return (Ci, None)


def shear_offset_pivot(shear, res):
    """DEM - Eq. 2 (Table 1 rows, Eqs. 3-5) of the mixtures by nominal C_i and
    shear rate: does the model's error depend on the rate (I) or on C_i?"""
    tab = {}
    for c, r in zip(shear, res):
        if shear_key(c)[1] is None and r["n_bulk"] and c.get("params.rhoI", 2500) == 2500:
            tab[(c["params.Ci"], c["params.gd"])] = (r["mu"] - r["mu_eq2"], r["I"])
    if not tab:
        return []
    Cis = sorted({k[0] for k in tab})
    gds = sorted({k[1] for k in tab})
    out = ["Mixtures (rho_i 2500): mu DEM - Eq. 2 (Table 1 shear rows, Eqs. 3-5) by ice fraction and shear rate "
           "(in brackets the bulk I):", "",
           "| C_i | " + " | ".join("gd %g" % g for g in gds) + " |", "|---|" + "---|" * len(gds)]
    for Ci in Cis:
        out.append("| %g | " % Ci + " | ".join(
            ("%+.4f (%.3f)" % tab[(Ci, g)]) if (Ci, g) in tab else "-" for g in gds) + " |")
    out.append("")
    return out


def shear_single_phase(shear, res):
    """Single-phase planar-shear runs against Table 1's planar-shear rows at
    their measured I, and the mixtures at the same shear rate against the
    contact-weighted sum of the single-phase frictions (Eq. 2 at fixed I: the
    weights of Eqs. 3-5 applied to the measured single-phase mu; exact for
    Eq. 2 when the measured laws differ from Table 1 by the same offset in
    mu1 and mu2, an approximation otherwise)."""
    single = {}
    for c, r in zip(shear, res):
        k = shear_key(c)
        if k[1] is not None and r["n_bulk"]:
            single[(k[1], c["params.gd"])] = (c, r)
    out = ["Single-phase runs (one contact friction throughout, the mixture's cell, P and densities) against Table 1's "
           "planar-shear row of that friction at the run's bulk I:", ""]
    if not single:
        qs = [n for n in queued(lambda a: "shear" in a and re.search(r"--Ci (0|1)(\.0*)?(\s|$)", " ".join(a)))
              if not any(n == c["name"] for c in shear)]
        return out + ["None in yet%s." % ((" (queued: %s)" % ", ".join(qs)) if qs else ""), ""]
    out += ["| case | contact friction | gd [1/s] | I | mu DEM (std) | Table 1 shear mu(I) | DEM - it | "
            "Table 1 gravity-driven mu(I) | DEM - it | our chute fit mu(I) | DEM - it |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for (mc, gd), (c, r) in sorted(single.items()):
        tg = muI(r["I"], *TABLE1[mc]) if mc in TABLE1 else NAN
        own = muI(r["I"], *CHUTE_FITS[mc]) if mc in CHUTE_FITS else NAN
        out.append("| %s | %g | %g | %.4f | %.4f (%.4f) | %.4f | %+.4f | %.4f | %+.4f | %s | %s |" % (
            c["name"], mc, gd, r["I"], r["mu"], r["mu_std"], r["mu_eq2"], r["mu"] - r["mu_eq2"], tg, r["mu"] - tg,
            "%.4f" % own if np.isfinite(own) else "no chute case", "%+.4f" % (r["mu"] - own) if np.isfinite(own)
            else "-"))
    out += ["", "(our chute fit: the 'all flowing' row of the single-phase mu(I) section, gravity-driven chutes; "
            "a friction without single-phase chute cases has none)", ""]
    rows = []
    for c, r in zip(shear, res):
        if shear_key(c)[1] is not None or not r["n_bulk"]:
            continue
        gd = c["params.gd"]
        fr = {"rr": round(c["params.mu_rr"], 3), "ii": round(c["params.mu_ii"], 3), "ri": round(c["params.mu_ri"], 3)}
        if not all((fr[k], gd) in single for k in fr):
            continue
        # the same densities only (the *_rhoI1000 runs shear at another I)
        if any(single[(fr[k], gd)][0].get("params.rhoI") != c.get("params.rhoI") for k in fr):
            continue
        ph = {k: single[(fr[k], gd)][1] for k in fr}
        # Eq. 2 at the mixture's I with each phase's offset from its Table 1 row
        off = sum(r["p_" + k] * (ph[k]["mu"] - ph[k]["mu_eq2"]) for k in fr)
        direct = sum(r["p_" + k] * ph[k]["mu"] for k in fr)
        rows.append((c["name"], r["Ci"], r["I"], max(abs(ph[k]["I"] - r["I"]) for k in fr), r["mu"], r["mu_eq2"],
                     r["mu_eq2"] + off, direct))
    if rows:
        out += ["Mixtures at the shear rate of the single-phase runs: Eq. 2 with Table 1's rows, Eq. 2 with each "
                "row moved by its phase's measured offset (weights Eqs. 3-5 at the bulk C_i), and the plain "
                "weighted sum p_rr mu_rr + p_ii mu_ii + p_ri mu_ri of the measured single-phase mu (their I differs "
                "from the mixture's by the column 'max |dI|'):", "",
                "| case | C_i bulk | I | max \|dI\| | mu DEM | Eq. 2 (Table 1) | DEM - it | Eq. 2 (offset laws) | "
                "DEM - it | sum p_k mu_k (DEM) | DEM - it |", "|" + "---|" * 11]
        for n, Ci, I, dI, mu, e2, e2o, dsum in rows:
            out.append("| %s | %.3f | %.4f | %.4f | %.4f | %.4f | %+.4f | %.4f | %+.4f | %.4f | %+.4f |" % (
                n, Ci, I, dI, mu, e2, mu - e2, e2o, mu - e2o, dsum, mu - dsum))
        out.append("")
    return out


def planar_shear(shear, plt):
    """Planar-shear section (Section 3.2, Fig. 5b)."""
    qs = queued(lambda a: "shear" in a)
    names = [c["name"] for c in shear]
    out = ["## Planar shear (Section 3.2, Fig. 5b)", "",
           "%d of the %d planar-shear cases of `queue/reference.txt` are in%s%s" % (
               len(shear), len(qs), (": " + ", ".join(names)) if names else "",
               ("; not yet: " + ", ".join(n for n in qs if n not in names)) if set(qs) - set(names) else "") + ".",
           "",
           "Set-up: R = 1, contact frictions rock-rock 0.6, rock-ice 0.1, ice-ice 0.01 (also base/lid-rock 0.6, "
           "base/lid-ice 0.1), lid pressure P, imposed shear rate gd, stabilising force m gd (gd (z - z_bed) - "
           "u(z)); ice density per case in the column rho_i (the paper's shear runs give both species "
           "2500 kg/m3; the *_rhoI1000 cases ran with ice at 1000 kg/m3 before that was noticed and show the "
           "density's effect; without gravity nothing segregates by density). Bulk: slabs whose centre is at "
           "least %g small diameters from the base and the lid. The model is the paper's Fig. 5b prediction: "
           "Eq. 2 with Table 1's planar-shear rows (mu_con 0.6: %s; 0.1: %s; 0.01: %s) weighted by Eqs. 3-5 at "
           "each bulk slab's measured C_i, evaluated (Eq. 1) at the slab's measured I; 'Eq. 2 (f)' uses the "
           "measured contact fractions as the weights instead. 'above the lid': the share of the flowing solid "
           "volume (time-averaged) in slabs more than 2 small diameters above the lid's bottom, i.e. spheres "
           "that got through the lid's gaps (the lid is a 1.5 d random layer; they leave the sheared layer, "
           "which is then thinner by that share)." % (
               SHEAR_WALL_EXCL_D, *("%g / %g / %g" % TABLE1_SHEAR[k] for k in (0.6, 0.1, 0.01))), ""]
    if not shear:
        out += ["No planar-shear profile is in yet.", ""]
        return out
    res = [shear_analysis(c) for c in shear]
    out += ["| case | rho_i [kg/m3] | steady | bulk slabs | C_i nominal | C_i bulk | phi | P bulk [Pa] | gd imposed [1/s] | "
            "gd of u(z) fit | fit/imposed | R^2 linear | max dev / span | z(u=0) - z_bed [d] | mean gammaDot | "
            "I (min-max) | mu DEM (std) | mu Eq. 2 | DEM - Eq. 2 | rms slab | mu Eq. 2 (f) | above the lid |",
            "|" + "---|" * 22]
    rhoi = {c["name"]: c.get("params.rhoI", NAN) for c in shear}
    for r in res:
        if r["n_bulk"] == 0:
            out.append("| %s | %g | %s | 0 | %g | no bulk slab |" % (r["name"], rhoi[r["name"]], r["steady"],
                       r["Ci_nominal"]) + " |" * 16)
            continue
        out.append("| %s | %g | %s | %d | %g | %.3f | %.3f | %.0f | %g | %.2f | %.3f | %.4f | %.3f | %+.2f | %.2f | "
                   "%.4f (%.4f-%.4f) | %.4f (%.4f) | %.4f | %+.4f | %.4f | %.4f | %.2f %% |" % (
                       r["name"], rhoi[r["name"]], r["steady"], r["n_bulk"], r["Ci_nominal"], r["Ci"], r["phi"], r["P"],
                       r["gd_imposed"], r["gd_fit"], r["gd_fit"] / r["gd_imposed"], r["lin_R2"], r["lin_maxdev"],
                       r["u_zero_z_over_dS"], r["gd_profile"], r["I"], r["I_min"], r["I_max"], r["mu"], r["mu_std"], r["mu_eq2"],
                       r["mu"] - r["mu_eq2"], r.get("rms_eq2", NAN), r["mu_eq2_f"], 100 * r["escaped"]))
    out += ["", "Contact fractions of the bulk (from the contact counts) against Eqs. 3-5 at the bulk C_i:", "",
            "| case | C_i bulk | f_rr | p_rr | f_ii | p_ii | f_ri | p_ri | f sum |", "|---|---|---|---|---|---|---|---|---|"]
    for r in res:
        if r["n_bulk"]:
            out.append("| %s | %.3f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.6f |" % (
                r["name"], r["Ci"], r["f_rr"], r["p_rr"], r["f_ii"], r["p_ii"], r["f_ri"], r["p_ri"],
                r["f_rr"] + r["f_ii"] + r["f_ri"]))
    out.append("")
    out += shear_offset_pivot(shear, res)
    out += shear_single_phase(shear, res)
    # plots: mu(I) with the Eq. 2 curves (Fig. 5b), u(z), contact fractions
    fig, axs = plt.subplots(1, 3, figsize=(13, 4))
    Ig = np.logspace(-3, 0, 100)
    cols = {}
    for c, r in zip(shear, res):
        b = shear_bulk(c)
        key = shear_key(c)
        col = cols.setdefault(key, "C%d" % len(cols))
        axs[0].plot(c["p"]["I"][b], c["p"]["mu"][b], "o", ms=4, color=col,
                    label="%s" % c["name"])
        p = c["p"]
        zb, zs = c["demProfiles.z_bed_m"], c["demProfiles.z_surface_m"]
        m = np.isfinite(p["u"]) & (p["z"] > zb) & (p["z"] < zs)
        U = c["params.gd"] * (zs - zb)
        axs[1].plot(p["u"][m] / U, (p["z"][m] - zb) / (zs - zb), "-o", ms=3, color=col, label=c["name"])
        for k, mk in (("rr", "o"), ("ii", "s"), ("ri", "^")):
            if r["n_bulk"]:
                axs[2].plot(r["Ci"], r["f_" + k], mk, color=col)
    laws = shear_laws(shear[0])
    for key, col in cols.items():
        if key[1] is not None:
            continue     # a single-phase run: its Table 1 row is drawn below
        Cm = np.mean([r["Ci"] for c, r in zip(shear, res) if shear_key(c) == key and r["n_bulk"]] or [key[0]])
        if laws:
            q = case_contact_probs(np.array([Cm]), 1.0, 0.005)
            axs[0].plot(Ig, muI(Ig, *mixture_law(q[0][0], q[1][0], q[2][0], laws)), "--", color=col,
                        lw=1, label="Eq. 2, C_i = %.2f" % Cm)
    for mc, ls in ((0.6, "-"), (0.1, "-."), (0.01, ":")):
        axs[0].plot(Ig, muI(Ig, *TABLE1_SHEAR[mc]), ls, color="grey", lw=1, label="Table 1 shear %g" % mc)
    axs[0].set_xscale("log")
    labels(axs[0], "I", "mu = tau/P", 5)
    axs[1].plot([0, 1], [0, 1], "k--", lw=1, label="imposed")
    labels(axs[1], "u / (gd H)", "(z - z_bed) / H", 5)
    Cg = np.linspace(0.01, 0.99, 99)
    for qq, k, ls in zip(case_contact_probs(Cg, 1.0, 0.005), ("rr (o)", "ii (s)", "ri (^)"), ("-", "--", ":")):
        axs[2].plot(Cg, qq, ls, color="k", lw=1, label="Eqs. 3-5 p_" + k)
    labels(axs[2], "C_i (bulk)", "contact fraction", 6)
    save_plot(fig, "planar_shear")
    out += ["Plot: `plots/planar_shear.png` (mu(I) with the Eq. 2 curves as in Fig. 5b; u(z) against the imposed "
            "line; contact fractions against Eqs. 3-5).", ""]
    return out


def size_effect_section(cases, plt):
    """Size-effect section: the reduced chute against the larger domain."""
    out = ["## Size effect (%s against %s)" % SIZE_PAIR, ""]
    se = size_effect(cases)
    if se is None:
        missing = [n for n in SIZE_PAIR if n not in {c["name"] for c in cases}]
        out += ["Not run yet: %s not in `data/` (queued in `queue/reference.txt`; it resumes from its last finished chunk). When it lands this section "
                "compares u(z)/sqrt(gH) at common z/H, bulk mu, I and phi of the two domains." % ", ".join(missing), ""]
        return out
    out += ["| case | Lx x Ly [d] | particles | H [m] | steady | u_s/sqrt(gH) | bulk mu | bulk I | bulk phi | "
            "Bagnold a | mu - Table 1 mu(I) |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for nm in SIZE_PAIR:
        s = se[nm]
        out.append("| %s | %g x %g | %d | %.4f | %s | %.3f | %.4f | %.4f | %.4f | %.2f | %+.4f |" % (
            nm, s["Lxd"], s["Lyd"], s["particles"], s["H"], s["steady"], s["u_s"], s["mu"], s["I"], s["phi"],
            s["bagnold"], s["mu_minus_table1"]))
    a, b = se[SIZE_PAIR[0]], se[SIZE_PAIR[1]]
    out += ["", "u(z)/sqrt(gH) at z/H = 0.1-0.9 (%d points): larger minus reduced max |du| %.4f, rms %.4f "
            "(%.1f %% of the larger domain's peak); bulk mu %+.4f, bulk I %+.4f, bulk phi %+.4f." % (
                len(se["zeta"]), se["max_abs_du"], se["rms_du"], 100 * se["max_rel_du"], b["mu"] - a["mu"],
                b["I"] - a["I"], b["phi"] - a["phi"]), ""]
    fig, ax = plt.subplots(figsize=(4, 4))
    for nm, u in zip(SIZE_PAIR, se["u"]):
        ax.plot(u, se["zeta"], "-o", ms=3, label=nm)
    labels(ax, "u / sqrt(gH)", "z / H", 7)
    save_plot(fig, "size_effect")
    out += ["Plot: `plots/size_effect.png`.", ""]
    return out


def costs(runs):
    """Cost of every reference run from data/runs/*.json."""
    out = ["## Cost of each reference run", "",
           "From `data/runs/*.json` (%d runs). Particles: base + flowing spheres (the shear cell's lid is not "
           "counted). Simulated time: the flow stages plus the averaging window (from t = 0 at the tilt / the start "
           "of shearing); time unit sqrt(H/g) for chutes, 1/gd (strain) for shear. Wall: build + flow + averaging "
           "on the given cores; a case started from another (`started from`) does not include that case's "
           "spin-up." % len(runs), "",
           "| case | template | particles | simulated [s] | simulated [time units] | wall [s] | wall per sim s | "
           "cores | steady | static | t_seg [s] | t_seg [time units] | started from |",
           "|" + "---|" * 13]
    tot = 0.0
    for nm, m in sorted(runs.items()):
        tsim = fnum(m.get("t_flow_total_s"))
        tu = fnum(m.get("tau_s"))
        wall = fnum(m.get("wall_total_s"))
        tot += wall if np.isfinite(wall) else 0.0
        ts = fnum(m.get("t_seg_s"))
        out.append("| %s | %s | %d | %.2f | %.0f | %.0f | %.0f | %s | %s | %s | %s | %s | %s |" % (
            nm, os.path.splitext(os.path.basename(m.get("template", "")))[0], m.get("particles", 0), tsim,
            tsim / tu, wall, fnum(m.get("wall_per_sim_s")), m.get("cores"), m.get("steady"), m.get("static"),
            "%.2f" % ts if np.isfinite(ts) else "-", "%.0f" % (ts / tu) if np.isfinite(ts) else "-",
            (m.get("started_from") or {}).get("case", "-")))
    out += ["", "Total wall time of these runs: %.0f s (%.2f h)." % (tot, tot / 3600), ""]
    return out


if __name__ == "__main__":
    main()
