#!/usr/bin/python3
"""Calibrate the segregation closure on the DEM mixtures.

Stages, each on the DEM case named (skipped, and said so, when that case has
not landed in validation/dem/data yet):

  1. CD, the density coefficient, on mix_R1_C0.5_t20 (R = 1: equal sizes,
     density segregation alone, so the size parameters do not enter).
  2. frictionFactor (f) and kappa, the size-term scaling and its
     concentration asymmetry, on mix_R2_C0.5_t20 (R = 2: small light ice,
     large heavy rock, size and density compete), CD fixed from stage 1,
     under the constraint of Cui et al. Fig. 3b that ice sinks at C_i = 0.2
     for R = 2: the closure's ice segregation velocity at C_i = 0.2 must be
     negative (pointwise: the model column at C_i = 0.2 and 20 deg may
     hardly flow, so its Delta COM would not show the direction). A coarse grid
     over (f, kappa) first (its cost map is plotted: it shows how well the
     one DEM case pins the two parameters), then Nelder-Mead from the best
     grid point.

  3. Joint fit over every DEM mixture in the data (R 0.5, 0.7, 1, 2 at
     C_i 0.5 and R 2 at C_i 0.2 when present) of CD, frictionFactor and
     kappaRho (the concentration dependence of the density term; kappa,
     the size-term asymmetry, stays 0): the mean cost over the cases, a
     coarse grid then Nelder-Mead. Leave-one-out: the fit repeated without
     each case in turn (from the joint optimum), the left-out case then a
     prediction; its measures are reported beside the joint fit's.

  4. Closure variants (--variants, VARIANTS below): the joint fit and the
     leave-one-out fits of each variant of the closure's keywords
     (mobility, densityFriction) with its own parameters; the variant with
     the lowest mean leave-one-out cost becomes "joint" (the study's
     closure). An earlier joint fit over fewer cases (--stagesFrom) is kept
     as "joint5": the prediction made before the later cases entered a fit.

CS (size) and A (diffusion) stay at the published values (Schlick et al.
2015 / Fan et al. 2014). In stages 1 and 2 every other DEM mixture is a
prediction; in the joint fit every case is a calibration case, and the
leave-one-out runs give the predictions.

Cost of one case: rms over the DEM's time samples of the difference of
Delta COM / Delta COM_fin (model interpolated to the DEM times) plus rms over
the DEM's flowing slabs of the difference of the final C_i (model averaged
over each slab). Both terms are O(1) measures of segregation; the first
weighs the rate and the final level, the second the shape of the layering.

Writes calibration.json (fitted values, the case and the cost terms of each
stage, the residuals per case for the published and calibrated closures)
and plots/calibration_*.png beside this script (or into --out DIR).

    calibrate.py [--out DIR] [--data DIR] [--nCells N] [--grid NF NK]
                 [--jointGrid NCD NF NKR] [--jointFev JOINT LOO]
                 [--stagesFrom JSON] [--noJoint] [--variants V ...]
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time

import numpy as np
from scipy import optimize

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import segregation as seg  # noqa: E402
from rockice.dem import segregation_case  # noqa: E402
from rockice.reference import ice_segregation_length  # noqa: E402

STAGE1_CASE = "mix_R1_C0.5_t20"
STAGE2_CASE = "mix_R2_C0.5_t20"
CD_BOUNDS = (0.005, 1.0)
KAPPA_MAX = 0.95


def cost_terms(case, model):
    """(rms dCOM/dCOM_fin over time, rms final C_i over the flowing slabs)"""
    if not model["ok"]:
        return float("inf"), float("inf")
    ts, mts = case["ts"], model["ts"]
    t = ts["t"]
    dm = np.interp(t, mts["t"], mts["dCOM_over_fin"])
    good = np.isfinite(ts["dCOM_over_fin"])
    e_t = float(np.sqrt(np.mean((dm[good] - ts["dCOM_over_fin"][good])**2)))
    pr, mpr = case["prof"], model["prof"]
    zc = pr["z"] - case["z_bed"]
    fl = (zc > 0) & (zc < case["H"]) & (pr["u"] > 0)
    cm = np.array([seg.slab_mean(mpr["z"], mpr["Ci"], lo - case["z_bed"], hi - case["z_bed"])
                   for lo, hi in zip(pr["z_lo"][fl], pr["z_hi"][fl])])
    e_c = float(np.sqrt(np.mean((cm - pr["C_i"][fl])**2))) if fl.any() else 0.0
    return e_t, e_c


class Evaluator:
    """Runs segregatingColumn on one DEM case for closures; counts runs"""

    def __init__(self, case, tmp, nCells):
        self.case, self.tmp, self.nCells = case, tmp, nCells
        self.runs = 0
        self.cache = {}

    def model(self, closure):
        key = tuple(sorted((k, v if isinstance(v, str) else round(v, 12)) for k, v in closure.items()))
        if key not in self.cache:
            self.runs += 1
            # without "prof": no ngfColumn run on the DEM's C_i (not needed here)
            c = {k: v for k, v in self.case.items() if k != "prof"}
            m = seg.run_model(c, self.tmp, closure, self.nCells)
            self.cache[key] = m
            shutil.rmtree(os.path.join(self.tmp, self.case["name"]), ignore_errors=True)
        return self.cache[key]

    def cost(self, closure):
        e_t, e_c = cost_terms(self.case, self.model(closure))
        return e_t + e_c, e_t, e_c


def loo_row(left, ev, closure, cost_fit, tmp, nCells):
    """The leave-one-out record of a case: the fit without it (closure,
    cost_fit), its cost terms and its measures as a prediction"""
    m = ev.model(closure)
    r = seg.compare(left, seg.run_model(left, tmp, closure, nCells))
    shutil.rmtree(os.path.join(tmp, left["name"]), ignore_errors=True)
    e_t, e_c = cost_terms(left, m)
    return {"left_out": left["name"], "closure": closure, "cost_fit": cost_fit,
            "cost_left_out": e_t + e_c, "cost_dCOM_t": e_t, "cost_Ci_final": e_c,
            "dCOM": r.get("model_dCOM"), "t_seg": r.get("model_t_seg"),
            "RMSLE": r.get("RMSLE"), "T": r.get("T"), "dem_dCOM": r["dem_dCOM"],
            "dem_t_seg": r["dem_t_seg"]}


def sinks_at_02(case2, closure):
    """Segregation length of ice at C_i = 0.2 for the species of the R = 2
    DEM case, in d_S (negative: ice sinks there)"""
    d_r = case2["dS"]*max(case2["R"], 1.0)
    d_i = d_r/case2["R"]
    return ice_segregation_length(closure, d_r, d_i, case2["rhoR"], case2["rhoI"], 0.2)/case2["dS"]


def stage1(case, tmp, closure, nCells):
    ev = Evaluator(case, tmp, nCells)

    def J(logCD):
        return ev.cost(dict(closure, CD=math.exp(logCD)))[0]

    res = optimize.minimize_scalar(J, bounds=tuple(map(math.log, CD_BOUNDS)), method="bounded",
                                   options={"xatol": 1e-3})
    CD = float(math.exp(res.x))
    # Cost profile for the plot and for the identifiability statement
    grid = np.exp(np.linspace(math.log(CD_BOUNDS[0]), math.log(CD_BOUNDS[1]), 25))
    prof = [ev.cost(dict(closure, CD=float(c))) for c in grid]
    J0, et, ec = ev.cost(dict(closure, CD=CD))
    Jpub = ev.cost(dict(closure))
    # Range of CD within 10 % of the minimum cost
    fine = np.exp(np.linspace(math.log(CD/3), math.log(min(3*CD, CD_BOUNDS[1])), 31))
    ok = [float(c) for c in fine if ev.cost(dict(closure, CD=float(c)))[0] <= 1.1*J0]
    return {"case": case["name"], "parameter": "CD", "CD": CD, "cost": J0, "cost_dCOM_t": et,
            "cost_Ci_final": ec, "cost_published": Jpub[0], "CD_published": closure["CD"],
            "CD_within_10pct_of_min_cost": [min(ok), max(ok)] if ok else None,
            "runs": ev.runs, "profile": {"CD": grid.tolist(), "cost": [p[0] for p in prof]}}, ev


def stage2(case, tmp, closure, nCells, nf, nk):
    ev = Evaluator(case, tmp, nCells)
    sink_cache = {}

    def sink(f, k):
        key = (round(f, 9), round(k, 9))
        if key not in sink_cache:
            sink_cache[key] = sinks_at_02(case, dict(closure, frictionFactor=f, kappa=k))
        return sink_cache[key]

    fs = np.linspace(0.0, 1.0, nf)
    ks = np.linspace(-0.9, 0.9, nk)
    J = np.full((nk, nf), np.nan)
    S = np.full((nk, nf), np.nan)
    for i, k in enumerate(ks):
        for j, f in enumerate(fs):
            J[i, j] = ev.cost(dict(closure, frictionFactor=float(f), kappa=float(k)))[0]
            S[i, j] = sink(float(f), float(k))
    feasible = S < 0
    any_feasible = bool(feasible.any())
    if any_feasible:
        Jf = np.where(feasible, J, np.inf)
        i0, j0 = np.unravel_index(np.argmin(Jf), J.shape)
    else:
        i0, j0 = np.unravel_index(np.nanargmin(J), J.shape)

    def Jpen(x):
        f, k = float(x[0]), float(x[1])
        if not (0 <= f <= 1) or abs(k) >= KAPPA_MAX:
            return 10.0
        c = ev.cost(dict(closure, frictionFactor=f, kappa=k))[0]
        s = sink(f, k)
        # Constraint: ice sinks at C_i 0.2 (s < 0); a penalty growing with the
        # violation keeps the simplex on the feasible side (if no grid point is
        # feasible the fit is unconstrained, and constraint_met says so)
        if not any_feasible:
            return c
        return c + (0 if s < 0 else 1.0 + 10*(s if np.isfinite(s) else 1.0))

    res = optimize.minimize(Jpen, x0=[fs[j0], ks[i0]], method="Nelder-Mead",
                            options={"xatol": 5e-3, "fatol": 1e-4, "maxfev": 60,
                                     "initial_simplex": [[fs[j0], ks[i0]],
                                                         [min(fs[j0] + 0.1, 1.0), ks[i0]],
                                                         [fs[j0], ks[i0] + (0.2 if ks[i0] < 0.7 else -0.2)]]})
    f, k = float(res.x[0]), float(res.x[1])
    if Jpen([f, k]) > Jpen([fs[j0], ks[i0]]):
        f, k = float(fs[j0]), float(ks[i0])     # the simplex did not improve on the grid
    Jbest, et, ec = ev.cost(dict(closure, frictionFactor=f, kappa=k))
    unconstrained = np.unravel_index(np.nanargmin(J), J.shape)
    return {"case": case["name"], "parameters": ["frictionFactor", "kappa"],
            "frictionFactor": f, "kappa": k, "cost": Jbest, "cost_dCOM_t": et, "cost_Ci_final": ec,
            "S_ice_at_C0.2_over_dS": sink(f, k),
            "constraint": "closure: ice segregation velocity at C_i = 0.2 negative for the R = 2 "
                          "species (Cui et al. Fig. 3b: ice sinks there)",
            "constraint_met": bool(sink(f, k) < 0),
            "cost_published": ev.cost(dict(closure, frictionFactor=1.0, kappa=0.0))[0],
            "grid_best_unconstrained": {"frictionFactor": float(fs[unconstrained[1]]),
                                        "kappa": float(ks[unconstrained[0]]),
                                        "cost": float(J[unconstrained])},
            "grid": {"frictionFactor": fs.tolist(), "kappa": ks.tolist(), "cost": J.tolist(),
                     "S_ice_at_C0.2_over_dS": S.tolist()},
            "runs": ev.runs}, ev


# Joint fit: the parameters, their search transform and bounds. kappa (the
# size-term asymmetry) stays 0: the concentration dependence is carried by
# the density term (kappaRho), see segregationVelocity.H.
JOINT_PARAMETERS = ("CD", "frictionFactor", "kappaRho")


def joint_closure(base, x):
    return dict(base, CD=math.exp(x[0]), frictionFactor=float(x[1]), kappaRho=float(x[2]), kappa=0.0)


def joint_x(closure):
    return [math.log(closure["CD"]), closure["frictionFactor"], closure.get("kappaRho", 0.0)]


def joint_fit(evs, base, x0, maxfev):
    """Nelder-Mead on the mean cost over the evaluators' cases of
    (log CD, frictionFactor, kappaRho), bounds by a penalty; returns
    (closure, mean cost, per-case (cost, e_t, e_c), evaluations)"""
    nfev = [0]

    def J(x):
        if not (CD_BOUNDS[0] <= math.exp(x[0]) <= CD_BOUNDS[1]) or not (0 <= x[1] <= 1) \
                or abs(x[2]) >= KAPPA_MAX:
            return 10.0
        nfev[0] += 1
        cl = joint_closure(base, x)
        return float(np.mean([ev.cost(cl)[0] for ev in evs]))

    simplex = [list(x0), [x0[0] + 0.4, x0[1], x0[2]],
               [x0[0], min(x0[1] + 0.15, 1.0) if x0[1] < 0.85 else x0[1] - 0.15, x0[2]],
               [x0[0], x0[1], x0[2] + 0.3 if x0[2] < 0.6 else x0[2] - 0.3]]
    res = optimize.minimize(J, x0=x0, method="Nelder-Mead",
                            options={"xatol": 5e-3, "fatol": 1e-4, "maxfev": maxfev,
                                     "initial_simplex": simplex})
    cl = joint_closure(base, res.x)
    per = {ev.case["name"]: ev.cost(cl) for ev in evs}
    return cl, float(np.mean([v[0] for v in per.values()])), per, nfev[0]


def joint(cases, tmp, base, nCells, grid, fev=(120, 50)):
    """Joint fit over all DEM mixtures (a coarse grid over (CD, f,
    kappaRho) first, then Nelder-Mead from its best point), and leave-one-
    out: the fit repeated without each case (from the joint optimum),
    which then predicts the left-out case"""
    evs = [Evaluator(c, tmp, nCells) for c in cases]
    CDs = np.exp(np.linspace(math.log(0.015), math.log(0.15), grid[0]))
    fs = np.linspace(0.0, 1.0, grid[1])
    ks = np.linspace(-0.8, 0.8, grid[2])
    best, x0 = float("inf"), None
    for cd in CDs:
        for f in fs:
            for k in ks:
                x = [math.log(cd), f, k]
                Jx = float(np.mean([ev.cost(joint_closure(base, x))[0] for ev in evs]))
                if Jx < best:
                    best, x0 = Jx, x
    cl, J, per, nfev = joint_fit(evs, base, x0, maxfev=fev[0])
    out = {"parameters": list(JOINT_PARAMETERS), "kappa": 0.0,
           "cases": [c["name"] for c in cases],
           "grid": {"CD": CDs.tolist(), "frictionFactor": fs.tolist(), "kappaRho": ks.tolist(),
                    "best": {"CD": math.exp(x0[0]), "frictionFactor": x0[1], "kappaRho": x0[2],
                             "cost": best}},
           "closure": cl, "cost": J,
           "per_case": {n: {"cost": v[0], "cost_dCOM_t": v[1], "cost_Ci_final": v[2]}
                        for n, v in per.items()},
           "S_ice_at_C0.2_R2_over_dS": None, "loo": []}
    r2 = [c for c in cases if c["R"] == 2]
    if r2:
        out["S_ice_at_C0.2_R2_over_dS"] = sinks_at_02(r2[0], cl)
    print(f"joint ({len(cases)} cases): CD {cl['CD']:.4g}, frictionFactor {cl['frictionFactor']:.4g}, "
          f"kappaRho {cl['kappaRho']:.4g}; mean cost {J:.4f} (grid best {best:.4f}); "
          f"{sum(ev.runs for ev in evs)} runs so far", flush=True)
    for k, left in enumerate(cases):
        rest = [ev for j, ev in enumerate(evs) if j != k]
        clk, Jk, _, _ = joint_fit(rest, base, joint_x(cl), maxfev=fev[1])
        row = loo_row(left, evs[k], clk, Jk, tmp, nCells)
        out["loo"].append(row)
        print(f"  leave out {left['name']}: CD {clk['CD']:.4g}, f {clk['frictionFactor']:.4g}, "
              f"kappaRho {clk['kappaRho']:.4g}; its dCOM/dCOM_fin {row['dCOM']:.3f} (DEM "
              f"{row['dem_dCOM']:.3f}), cost {row['cost_left_out']:.3f} (in the joint fit "
              f"{per[left['name']][0]:.3f})", flush=True)
    out["runs"] = sum(ev.runs for ev in evs)
    out["maxfev"] = {"joint": fev[0], "loo": fev[1]}
    return out


def plot_fit(fig, ax, ev, closures, path, title):
    """DEM against the model for labelled closures: Delta COM / Delta COM_fin
    against time (ax[0]) and the final C_i(z) (ax[1]); saves the figure"""
    case = ev.case
    tH = math.sqrt(case["H"]/case["g"])
    ax[0].plot(case["ts"]["t"]/tH, case["ts"]["dCOM_over_fin"], "k-", lw=0.7, label="DEM")
    for cl, lab, col in closures:
        m = ev.model(cl)
        ax[0].plot(m["ts"]["t"]/tH, m["ts"]["dCOM_over_fin"], col + "-", label=lab)
        ax[1].plot(m["prof"]["Ci"], m["prof"]["zOverH"], col + "-", label=lab)
    pr = case["prof"]
    ax[1].plot(pr["C_i"], (pr["z"] - case["z_bed"])/case["H"], "ko", ms=4, label="DEM")
    ax[0].set_xlabel("t / sqrt(H/g)")
    ax[0].set_ylabel("Delta COM / Delta COM_fin")
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel("C_i (final)")
    ax[1].set_ylabel("z / H")
    ax[1].set_ylim(0, 1.05)
    ax[1].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_stage1(s1, ev, closure, path):
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].loglog(s1["profile"]["CD"], s1["profile"]["cost"], "k.-")
    ax[0].axvline(s1["CD"], color="r", ls="--", label=f"fit CD {s1['CD']:.3g}")
    ax[0].axvline(s1["CD_published"], color="b", ls=":", label=f"published {s1['CD_published']:g}")
    ax[0].set_xlabel("CD")
    ax[0].set_ylabel("cost")
    ax[0].legend(fontsize=8)
    plot_fit(fig, ax[1:], ev, ((dict(closure), "published", "b"),
                               (dict(closure, CD=s1["CD"]), "calibrated", "r")),
             path, f"stage 1: CD on {ev.case['name']}")


def plot_stage2(s2, ev, closure, path):
    g = s2["grid"]
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    J = np.array(g["cost"])
    im = ax[0].pcolormesh(g["frictionFactor"], g["kappa"], J, shading="nearest", cmap="viridis")
    fig.colorbar(im, ax=ax[0], label="cost")
    S = np.array(g["S_ice_at_C0.2_over_dS"])
    if np.nanmin(S) < 0 < np.nanmax(S):
        ax[0].contour(g["frictionFactor"], g["kappa"], S, levels=[0], colors="w")
    ax[0].plot([s2["frictionFactor"]], [s2["kappa"]], "r*", ms=12)
    ax[0].set_xlabel("frictionFactor f")
    ax[0].set_ylabel("kappa")
    ax[0].set_title("cost; white line: closure w_i(C_i 0.2) = 0 (ice sinks at larger f)", fontsize=8)
    plot_fit(fig, ax[1:], ev,
             ((dict(closure, frictionFactor=1.0, kappa=0.0), "published f, kappa (CD stage 1)", "b"),
              (dict(closure, frictionFactor=s2["frictionFactor"], kappa=s2["kappa"]), "calibrated", "r")),
             path, f"stage 2: frictionFactor, kappa on {ev.case['name']}")


# Closure variants (segregationVelocity.H: mobility, densityFriction), each
# fitted jointly over every DEM mixture with leave-one-out: the fixed
# keywords, then per parameter (name, transform, bounds, initial simplex
# step). "log": fitted in log, step and bounds in the parameter's units.
VARIANTS = {
    "shearRate": {
        "fixed": {"mobility": "shearRate", "densityFriction": "none"},
        "params": [("CD", "log", CD_BOUNDS, 0.4), ("frictionFactor", "lin", (0.0, 1.0), 0.15),
                   ("kappaRho", "lin", (-KAPPA_MAX, KAPPA_MAX), 0.3)]},
    "contactRatio": {
        "fixed": {"mobility": "shearRate", "densityFriction": "contactRatio"},
        "params": [("CD", "log", CD_BOUNDS, 0.4), ("frictionFactor", "lin", (0.0, 1.0), 0.15),
                   ("kappaRho", "lin", (-KAPPA_MAX, KAPPA_MAX), 0.3), ("nRho", "lin", (0.0, 4.0), 1.0)]},
    "fluctuation": {
        "fixed": {"mobility": "fluctuation", "densityFriction": "contactRatio"},
        "params": [("CD", "log", CD_BOUNDS, 0.4), ("frictionFactor", "lin", (0.0, 1.0), 0.15),
                   ("kappaRho", "lin", (-KAPPA_MAX, KAPPA_MAX), 0.3),
                   ("beta", "log", (1e-3, 10.0), 0.7), ("nRho", "lin", (0.0, 4.0), 1.0)]},
}
VARIANT_START = {"beta": 0.3, "nRho": 1.0}
# Leave-one-out fits start from the joint optimum with a smaller simplex
# (the joint optimum is near the optimum without one case)
LOO_SIMPLEX_SCALE = 0.25


def variant_closure(base, spec, x):
    cl = dict(base, kappa=0.0, **spec["fixed"])
    for (name, tr, _, _), v in zip(spec["params"], x):
        cl[name] = math.exp(v) if tr == "log" else float(v)
    return cl


def variant_x(spec, closure):
    return [math.log(closure[n]) if tr == "log" else closure[n] for n, tr, _, _ in spec["params"]]


def variant_fit(evs, base, spec, x0, maxfev, scale=1.0):
    """Nelder-Mead on the mean cost over the evaluators' cases of the
    variant's parameters from x0 (initial simplex steps times scale),
    bounds by a penalty; returns (closure, mean cost, per-case (cost, e_t,
    e_c), evaluations)"""
    nfev = [0]

    def J(x):
        cl = variant_closure(base, spec, x)
        for name, _, (lo, hi), _ in spec["params"]:
            if not (lo <= cl[name] <= hi):
                return 10.0
        nfev[0] += 1
        return float(np.mean([ev.cost(cl)[0] for ev in evs]))

    simplex = [list(x0)]
    for k, (name, tr, (lo, hi), step) in enumerate(spec["params"]):
        x = list(x0)
        up = x[k] + scale*step
        lim = math.log(hi) if tr == "log" else hi
        x[k] = up if up <= lim else x[k] - scale*step
        simplex.append(x)
    res = optimize.minimize(J, x0=x0, method="Nelder-Mead",
                            options={"xatol": 5e-3, "fatol": 1e-4, "maxfev": maxfev,
                                     "initial_simplex": simplex})
    best = res.x if res.fun <= J(x0) else np.asarray(x0)
    cl = variant_closure(base, spec, best)
    per = {ev.case["name"]: ev.cost(cl) for ev in evs}
    return cl, float(np.mean([v[0] for v in per.values()])), per, nfev[0]


def variant_joint(name, cases, tmp, base, start, nCells, fev, evs=None):
    """Joint fit of a closure variant over all cases from the closure start
    (Nelder-Mead, fev[0] evaluations), and leave-one-out: the fit repeated
    without each case from the joint optimum (fev[1] evaluations), which
    then predicts the left-out case. The same record as joint()."""
    spec = VARIANTS[name]
    evs = evs or [Evaluator(c, tmp, nCells) for c in cases]
    t0 = time.time()
    runs0 = sum(ev.runs for ev in evs)
    x0 = variant_x(spec, dict(VARIANT_START, **start))
    cl, J, per, nfev = variant_fit(evs, base, spec, x0, fev[0])
    params = [p[0] for p in spec["params"]]
    out = {"variant": name, "fixed": spec["fixed"], "parameters": params, "kappa": 0.0,
           "cases": [c["name"] for c in cases], "start": variant_closure(base, spec, x0),
           "closure": cl, "cost": J,
           "per_case": {n: {"cost": v[0], "cost_dCOM_t": v[1], "cost_Ci_final": v[2]}
                        for n, v in per.items()},
           "S_ice_at_C0.2_R2_over_dS": None, "loo": []}
    r2 = [c for c in cases if c["R"] == 2]
    if r2:
        out["S_ice_at_C0.2_R2_over_dS"] = sinks_at_02(r2[0], cl)
    print(f"variant {name} joint ({len(cases)} cases): " + ", ".join(f"{p} {cl[p]:.4g}" for p in params)
          + f"; mean cost {J:.4f}; {sum(ev.runs for ev in evs) - runs0} runs, {time.time() - t0:.0f} s",
          flush=True)
    for k, left in enumerate(cases):
        rest = [ev for j, ev in enumerate(evs) if j != k]
        clk, Jk, _, _ = variant_fit(rest, base, spec, variant_x(spec, cl), fev[1], LOO_SIMPLEX_SCALE)
        row = loo_row(left, evs[k], clk, Jk, tmp, nCells)
        out["loo"].append(row)
        print(f"  {name}: leave out {left['name']}: " + ", ".join(f"{p} {clk[p]:.4g}" for p in params)
              + f"; its dCOM/dCOM_fin {row['dCOM']:.3f} (DEM {row['dem_dCOM']:.3f}), cost "
              f"{row['cost_left_out']:.3f} (in the joint fit {per[left['name']][0]:.3f}); "
              f"{time.time() - t0:.0f} s", flush=True)
    out["runs"] = sum(ev.runs for ev in evs) - runs0
    out["maxfev"] = {"joint": fev[0], "loo": fev[1]}
    out["loo_simplex_scale"] = LOO_SIMPLEX_SCALE
    out["wall_s"] = time.time() - t0
    out["loo_mean_cost"] = float(np.mean([r["cost_left_out"] for r in out["loo"]]))
    return out


def residuals(data, tmp, closures, nCells, roles):
    """Cost terms and headline measures of every DEM mixture for each closure"""
    import glob
    out = []
    for path in sorted(glob.glob(os.path.join(data, "mix_*.h5"))):
        case = segregation_case(path)
        if not (0 < case["Ci"] < 1):
            continue
        row = {"case": case["name"], "role": roles.get(case["name"], "prediction")}
        for name, cl in closures.items():
            m = seg.run_model({k: v for k, v in case.items() if k != "prof"}, tmp, cl, nCells)
            r = seg.compare(case, m)
            e_t, e_c = cost_terms(case, m)
            row[name] = {"cost_dCOM_t": e_t, "cost_Ci_final": e_c,
                         "dCOM": r.get("model_dCOM"), "t_seg": r.get("model_t_seg"),
                         "T": r.get("T"), "RMSLE": r.get("RMSLE")}
            shutil.rmtree(os.path.join(tmp, case["name"]), ignore_errors=True)
        row["dem"] = {"dCOM": r["dem_dCOM"], "t_seg": r["dem_t_seg"]}
        out.append(row)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=seg.HERE)
    ap.add_argument("--data", default=os.path.join(seg.ROOT, "validation", "dem", "data"))
    ap.add_argument("--nCells", type=int, default=100)
    ap.add_argument("--grid", type=int, nargs=2, default=[11, 10], metavar=("NF", "NK"))
    ap.add_argument("--jointGrid", type=int, nargs=3, default=[4, 4, 5], metavar=("NCD", "NF", "NKR"),
                    help="coarse grid of the joint fit over (CD, frictionFactor, kappaRho)")
    ap.add_argument("--noJoint", action="store_true", help="stages 1 and 2 only")
    ap.add_argument("--stagesFrom", metavar="JSON",
                    help="take stages 1 and 2 from an earlier calibration.json instead of re-running them")
    ap.add_argument("--jointFev", type=int, nargs=2, default=[120, 50], metavar=("JOINT", "LOO"),
                    help="Nelder-Mead evaluations of the joint fit and of each leave-one-out fit")
    ap.add_argument("--variants", nargs="+", choices=sorted(VARIANTS), metavar="VARIANT",
                    help="fit these closure variants jointly over every DEM mixture with leave-one-out "
                    "(budget: --jointFev) in place of the joint fit; the one with the lowest mean "
                    "leave-one-out cost becomes 'joint'. With --stagesFrom, that file's joint fit "
                    "is kept as 'joint5' when it was made over fewer cases (the prediction made before the "
                    f"later cases entered a fit). Variants: {', '.join(sorted(VARIANTS))}")
    args = ap.parse_args()

    t0 = time.time()
    closure = dict(seg.CLOSURE_DEFAULTS)
    result = {"published": dict(closure), "nCells": args.nCells,
              "options": {"grid": args.grid, "jointGrid": args.jointGrid, "jointFev": args.jointFev,
                          "variants": args.variants,
                          "stagesFrom": "an earlier calibration.json" if args.stagesFrom else None},
              "cost": "rms_t(dCOM/dCOM_fin model - DEM) + rms_slabs(final C_i model - DEM)",
              "fixed": {"CS": closure["CS"], "A": closure["A"]}}
    os.makedirs(os.path.join(args.out, "plots"), exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="segCalibrate.")
    roles = {}
    try:
        p1 = os.path.join(args.data, STAGE1_CASE + ".h5")
        prev = json.load(open(args.stagesFrom)) if args.stagesFrom else None
        if prev is not None:
            # Stages 1 and 2 of an earlier run (same DEM cases, same closure
            # with kappaRho 0): their values and costs taken over, not re-run
            for st in ("stage1", "stage2"):
                result[st] = dict(prev[st], reused_from_earlier_run=True)
            closure = dict(seg.CLOSURE_DEFAULTS, **prev["calibrated"])
            roles = dict(prev["roles"])
            print(f"stages 1 and 2 taken from {args.stagesFrom}: CD {closure['CD']:.4g}, "
                  f"frictionFactor {closure['frictionFactor']:.4g}, kappa {closure['kappa']:.4g}")
        elif os.path.isfile(p1):
            case1 = segregation_case(p1)
            s1, ev1 = stage1(case1, tmp, closure, args.nCells)
            plot_stage1(s1, ev1, closure, os.path.join(args.out, "plots", "calibration_stage1.png"))
            closure["CD"] = s1["CD"]
            result["stage1"] = {k: v for k, v in s1.items() if k != "profile"}
            result["stage1"]["profile"] = s1["profile"]
            roles[STAGE1_CASE] = "calibration (CD)"
            print(f"stage 1 ({STAGE1_CASE}): CD {s1['CD']:.4g} (published {s1['CD_published']:g}); "
                  f"cost {s1['cost']:.4f} (published {s1['cost_published']:.4f}; "
                  f"dCOM(t) {s1['cost_dCOM_t']:.4f}, C_i {s1['cost_Ci_final']:.4f}); {s1['runs']} runs")
        else:
            result["stage1"] = {"case": STAGE1_CASE, "skipped": "DEM case not in the data yet"}
            print(f"stage 1: {STAGE1_CASE} not in {args.data}; CD stays {closure['CD']:g}")
        p2 = os.path.join(args.data, STAGE2_CASE + ".h5")
        if prev is not None:
            pass
        elif os.path.isfile(p2):
            case2 = segregation_case(p2)
            s2, ev2 = stage2(case2, tmp, closure, args.nCells, *args.grid)
            plot_stage2(s2, ev2, closure, os.path.join(args.out, "plots", "calibration_stage2.png"))
            closure["frictionFactor"] = s2["frictionFactor"]
            closure["kappa"] = s2["kappa"]
            result["stage2"] = s2
            roles[STAGE2_CASE] = "calibration (frictionFactor, kappa)"
            print(f"stage 2 ({STAGE2_CASE}): frictionFactor {s2['frictionFactor']:.4g}, kappa "
                  f"{s2['kappa']:.4g}; cost {s2['cost']:.4f} (f 1, kappa 0: {s2['cost_published']:.4f}); "
                  f"S_ice(C_i 0.2)/d_S {s2['S_ice_at_C0.2_over_dS']:.4f} (constraint "
                  f"{'met' if s2['constraint_met'] else 'NOT met'}); {s2['runs']} runs")
        else:
            result["stage2"] = {"case": STAGE2_CASE, "skipped": "DEM case not in the data yet"}
            print(f"stage 2: {STAGE2_CASE} not in {args.data}; frictionFactor, kappa stay "
                  f"{closure['frictionFactor']:g}, {closure['kappa']:g}")
        result["calibrated"] = dict(closure)
        result["roles"] = roles
        # Joint fit over every DEM mixture, with leave-one-out
        import glob
        allCases = [segregation_case(p) for p in sorted(glob.glob(os.path.join(args.data, "mix_*.h5")))]
        allCases = [c for c in allCases if 0 < c["Ci"] < 1]
        if prev is not None and ("joint5" in prev or ("joint" in prev
                                                      and len(prev["joint"]["cases"]) < len(allCases))):
            result["joint5"] = dict(prev.get("joint5", prev.get("joint")),
                                    recorded="the joint fit made before the later DEM cases entered any fit")
        if args.variants and len(allCases) >= 3:
            evs = [Evaluator(c, tmp, args.nCells) for c in allCases]
            start = result["joint5"]["closure"] if "joint5" in result else dict(seg.CLOSURE_DEFAULTS)
            result["variants"] = {}
            for name in args.variants:
                result["variants"][name] = variant_joint(name, allCases, tmp, dict(seg.CLOSURE_DEFAULTS),
                                                         start, args.nCells, args.jointFev, evs)
            best = min(result["variants"], key=lambda n: result["variants"][n]["loo_mean_cost"])
            result["default_variant"] = best
            result["joint"] = result["variants"][best]
            print("mean leave-one-out cost: " + ", ".join(
                f"{n} {v['loo_mean_cost']:.4f}" for n, v in result["variants"].items())
                + f"; default {best}", flush=True)
        elif len(allCases) >= 3 and not args.noJoint:
            result["joint"] = joint(allCases, tmp, dict(seg.CLOSURE_DEFAULTS), args.nCells,
                                    args.jointGrid, args.jointFev)
        closures = {"published": result["published"], "calibrated": closure}
        if "joint" in result:
            closures["joint"] = result["joint"]["closure"]
        result["residuals"] = residuals(args.data, tmp, closures, args.nCells, roles)
        for r in result["residuals"]:
            print(f"  {r['case']} [{r['role']}]: cost dCOM(t)/C_i " + ", ".join(
                f"{n} {r[n]['cost_dCOM_t']:.3f}/{r[n]['cost_Ci_final']:.3f}" for n in closures))
        result["wall_s"] = time.time() - t0
        with open(os.path.join(args.out, "calibration.json"), "w") as f:
            json.dump(result, f, indent=1, default=float)
        print(f"wrote {os.path.join(args.out, 'calibration.json')} ({result['wall_s']:.0f} s)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
