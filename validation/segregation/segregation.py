#!/usr/bin/python3
"""Predicted segregation against the DEM.

For every mixture case in validation/dem/data (0 < C_i < 1), segregatingColumn
runs the 1D transient segregation from the same well-mixed start (size-and-
density closures of granularCore, shear rate of the steady NGF column re-
solved on the current C_i) for the DEM's simulated time, and is compared with
the DEM on

  - the final Delta COM / Delta COM_fin (mean over the DEM's averaging
    window; the model's value at the same time),
  - t_seg, the first time the rising species' centre of mass reaches 90 % of
    its rise to the final level (the DEM runner's definition; both computed
    here from the time series in the same way), in sqrt(H/g),
  - the final u(z) over the flowing layers, model speed averaged over each
    DEM slab, with RMSLE (Eq. B1, natural log) and Theil's T (Eq. B2) of
    Cui et al. Appendix B, u in sqrt(gH).

Writes README.md, results.json and plots/ (or into --out DIR).

    segregation.py [--out DIR] [--data DIR] [--cases GLOB] [--nCells N]
                   [--set KEY=VALUE ...] [--ci]

--set overrides a closure coefficient (CS, CD, A, kappa, kappaRho,
frictionFactor, beta, nRho) or keyword (mobility, densityFriction) for a
sensitivity run; --ci runs the reduced check of ctest (a synthetic 'DEM'
built from segregatingColumn itself: the pipeline must reproduce it exactly,
and non-mixture cases must be skipped).
"""
import argparse
import fnmatch
import glob
import json
import math
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from rockice.dem import attribute, segregation_case  # noqa: E402
from rockice.foam import read_csv  # noqa: E402
from rockice.metrics import rmsle_theil  # noqa: E402
from rockice.reference import ice_segregation_length, table1_law  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

CLOSURE_DEFAULTS = {"CS": 0.26, "CD": 0.081, "A": 0.042, "kappa": 0.0,
                    "kappaRho": 0.0, "frictionFactor": 1.0}
ZERO_SPEED = 1e-6     # sqrt(gH): a model speed of 0 in RMSLE
SCHEME = "upwind"     # segregation flux of segregatingColumn (--scheme)


def t_seg(t, com_ice, com_rock, t_final_from=None):
    """First t at which the rising species reaches 90 % of its rise to the
    final level (mean over t >= t_final_from, else the last value)."""
    t = np.asarray(t)
    sel = t >= t_final_from if t_final_from is not None else np.arange(len(t)) == len(t) - 1
    if not sel.any():
        sel = np.arange(len(t)) == len(t) - 1
    d_fin = np.mean(com_ice[sel] - com_rock[sel])
    com = com_ice if d_fin >= 0 else com_rock
    rise = com - com[0]
    final = np.mean(com[sel]) - com[0]
    if final <= 0:
        return float("nan")
    k = np.argmax(rise >= 0.9*final)
    return float(t[k])


def dem_final(case):
    ts = case["ts"]
    t0 = case["avg"][0]
    try:
        t0 = float(t0)
    except (TypeError, ValueError):
        t0 = None
    if t0 is None or not np.any(ts["t"] >= t0):
        t0 = ts["t"][-1] - 0.1*(ts["t"][-1] - ts["t"][0])
    sel = ts["t"] >= t0
    return float(np.nanmean(ts["dCOM_over_fin"][sel])), t0


def closure_entries(closure):
    """sizeDensityCoeffs entries of a closure dict (numbers and the words
    of mobility and densityFriction)"""
    return " ".join(f"{k} {v};" if isinstance(v, str) else f"{k} {v:.10g};"
                    for k, v in closure.items())


def write_case(case, tmp, closure, nCells, writeInterval):
    d = os.path.join(tmp, case["name"])
    os.makedirs(os.path.join(d, "constant"), exist_ok=True)
    os.makedirs(os.path.join(d, "system"), exist_ok=True)
    R, dS = case["R"], case["dS"]
    dr = dS*max(R, 1.0)
    di = dr/R
    rr, ii, ri = table1_law(case["mu_rr"]), table1_law(case["mu_ii"]), table1_law(case["mu_ri"])
    coeffs = closure_entries(closure)
    head = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
    with open(os.path.join(d, "constant", "granularProperties"), "w") as f:
        f.write(head % "granularProperties")
        f.write(f"""rheology nonLocal;
mixture contactProbability;
segregation sizeDensity;
phi 0.6;
species {{ rock {{ d {dr:.10g}; rho {case['rhoR']:.10g}; }} ice {{ d {di:.10g}; rho {case['rhoI']:.10g}; }} }}
muI
{{
    rockRock {{ mu1 {rr[0]}; mu2 {rr[1]}; I0 {rr[2]}; }}
    iceIce   {{ mu1 {ii[0]}; mu2 {ii[1]}; I0 {ii[2]}; }}
    rockIce  {{ mu1 {ri[0]}; mu2 {ri[1]}; I0 {ri[2]}; }}
}}
oneSpeciesCoeffs {{ species rock; }}
nonLocalCoeffs {{ lambda 0.4; }}
sizeDensityCoeffs {{ {coeffs} }}
""")
    with open(os.path.join(d, "system", "segregatingColumnDict"), "w") as f:
        f.write(head % "segregatingColumnDict")
        f.write(f"""theta {case['theta']:.10g};
H {case['H']:.10g};
g {case['g']:.10g};
nCells {nCells};
pressure lithostatic;
initial {case['Ci']:.10g};
segregation
{{
    endTime {case['ts']['t'][-1]:.10g};
    maxDeltaT 0.05;
    cfl 0.5;
    shearInterval 1;
    writeInterval {writeInterval:.10g};
    shear column;
    scheme {SCHEME};
}}
""")
    return d


def run_model(case, tmp, closure, nCells):
    d = write_case(case, tmp, closure, nCells,
                   writeInterval=max(case["ts"]["t"][-1]/2000, 1e-3))
    t0 = time.time()
    p = subprocess.run(["segregatingColumn", "-case", d, "-quiet"],
                       capture_output=True, text=True)
    wall = time.time() - t0
    if p.returncode != 0:
        return {"ok": False, "message": (p.stdout + p.stderr).strip().splitlines()[-3:],
                "wall_s": wall}
    out = os.path.join(d, "postProcessing", "segregatingColumn")
    ngf = run_ngf_on_dem_ci(case, d) if "prof" in case else None
    return {"ok": True, "ts": read_csv(os.path.join(out, "timeseries.csv")),
            "prof": read_csv(os.path.join(out, "profile.csv")), "wall_s": wall,
            "log": p.stdout, "ngfDemCi": ngf}


def run_ngf_on_dem_ci(case, d):
    """ngfColumn (NGF, same materials) on the DEM's own final C_i(z): the
    error of the column alone, without the predicted segregation"""
    pr = case["prof"]
    zc = (pr["z"] - case["z_bed"])/case["H"]
    inside = (zc > 0) & (zc < 1)
    with open(os.path.join(d, "constant", "CiProfile"), "w") as f:
        for a, c in zip(zc[inside], pr["C_i"][inside]):
            f.write(f"{a:.10g} {min(max(c, 0.0), 1.0):.10g}\n")
    with open(os.path.join(d, "system", "ngfColumnDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object ngfColumnDict; }\n")
        f.write(f"theta {case['theta']:.10g};\nH {case['H']:.10g};\ng {case['g']:.10g};\n"
                "nCells 400;\nmesh uniform;\npressure lithostatic;\n"
                "concentration { type table; file \"constant/CiProfile\"; normalised true; }\n")
    p = subprocess.run(["ngfColumn", "-case", d, "-quiet"], capture_output=True, text=True)
    if p.returncode != 0:
        return None
    return read_csv(os.path.join(d, "postProcessing", "ngfColumn", "profile.csv"))


def slab_mean(z, u, lo, hi):
    a, b = max(lo, z[0]), min(hi, z[-1])
    if b <= a:
        return 0.0
    zz = np.linspace(a, b, 201)
    return float(np.trapz(np.interp(zz, z, u), zz)/(b - a))


def compare(case, model):
    H, g = case["H"], case["g"]
    tH, uH = math.sqrt(H/g), math.sqrt(g*H)
    dem_d, t_avg = dem_final(case)
    ts = case["ts"]
    res = {
        "case": case["name"], "R": case["R"], "Ci": case["Ci"], "theta": case["theta"],
        "mu_ri": case["mu_ri"], "H": H, "steady": case["steady"],
        "dem_dCOM": dem_d,
        "dem_t_seg": t_seg(ts["t"], ts["com_ice"], ts["com_rock"], t_avg)/tH,
        "dem_t_seg_runner": case["t_seg_runner"],
        "ok": model["ok"],
    }
    if not model["ok"]:
        res["message"] = model["message"]
        return res
    mts, mpr = model["ts"], model["prof"]
    sel = mts["t"] >= t_avg
    res["model_dCOM"] = float(np.mean(mts["dCOM_over_fin"][sel])) if sel.any() else float(mts["dCOM_over_fin"][-1])
    res["model_t_seg"] = t_seg(mts["t"], mts["com_ice"], mts["com_rock"], t_avg)/tH
    res["wall_s"] = model["wall_s"]

    # u over the flowing layers, model slab-averaged
    pr = case["prof"]
    zc = pr["z"] - case["z_bed"]
    flowing = (zc > 0) & (zc < H) & (pr["u"] > 0)
    u_dem = pr["u"][flowing]/uH
    u_mod = np.array([slab_mean(mpr["z"], mpr["u"], lo - case["z_bed"], hi - case["z_bed"])
                      for lo, hi in zip(pr["z_lo"][flowing], pr["z_hi"][flowing])])/uH
    res["layers"] = int(flowing.sum())
    res["zero"] = int(np.sum(u_mod <= 0))
    if flowing.sum() > 0:
        m = rmsle_theil(u_dem, u_mod, floor=ZERO_SPEED)
        res["RMSLE"], res["T"] = m["RMSLE"], m["T"]
    if flowing.sum() > 0:
        k = np.argmax(flowing)
        res["base_Ci_dem"] = float(pr["C_i"][k])
        res["base_Ci_model"] = slab_mean(mpr["z"], mpr["Ci"], pr["z_lo"][k] - case["z_bed"],
                                         pr["z_hi"][k] - case["z_bed"])
        res["base_u_dem"] = float(u_dem[0])
        res["base_u_model"] = float(u_mod[0])
        bulk = flowing & (zc < 0.7*H)
        if bulk.any():
            res["bulk_Ci_dem"] = [float(np.min(pr["C_i"][bulk])), float(np.max(pr["C_i"][bulk]))]
        low = flowing & (zc < 0.5*H)
        if low.any():
            res["lowerHalf_Ci_dem"] = float(np.mean(pr["C_i"][low]))
            res["lowerHalf_Ci_model"] = float(np.mean(
                [slab_mean(mpr["z"], mpr["Ci"], lo - case["z_bed"], hi - case["z_bed"])
                 for lo, hi in zip(pr["z_lo"][low], pr["z_hi"][low])]))
    ngf = model.get("ngfDemCi")
    if ngf is not None and flowing.sum() > 0:
        u_ngf = np.array([slab_mean(ngf["z"], ngf["u"], lo - case["z_bed"], hi - case["z_bed"])
                          for lo, hi in zip(pr["z_lo"][flowing], pr["z_hi"][flowing])])/uH
        m = rmsle_theil(u_dem, u_ngf, floor=ZERO_SPEED)
        res["RMSLE_ngfDemCi"], res["T_ngfDemCi"] = m["RMSLE"], m["T"]
    res["_plot"] = {"zc": zc, "flowing": flowing, "u_dem": pr["u"]/uH, "Ci_dem": pr["C_i"],
                    "u_mod_slab": u_mod, "tH": tH, "uH": uH}
    return res


def plot_case(case, model, res, path):
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    H, tH = case["H"], res["_plot"]["tH"]
    ts = case["ts"]
    ax[0].plot(ts["t"]/tH, ts["dCOM_over_fin"], "k-", lw=0.8, label="DEM")
    ax[0].plot(model["ts"]["t"]/tH, model["ts"]["dCOM_over_fin"], "r-", label="model")
    for v, c in ((res["dem_t_seg"], "k"), (res["model_t_seg"], "r")):
        if np.isfinite(v):
            ax[0].axvline(v, color=c, ls=":", lw=0.8)
    ax[0].set_xlabel("t / sqrt(H/g)")
    ax[0].set_ylabel("Delta COM / Delta COM_fin")
    ax[0].legend()
    zc = res["_plot"]["zc"]
    ax[1].plot(res["_plot"]["Ci_dem"], zc/H, "ko", ms=4, label="DEM")
    ax[1].plot(model["prof"]["Ci"], model["prof"]["zOverH"], "r-", label="model")
    ax[1].set_xlim(-0.02, 1.02)
    ax[1].set_ylim(0, 1.05)
    ax[1].set_xlabel("C_i (final)")
    ax[1].set_ylabel("z / H")
    fl = res["_plot"]["flowing"]
    ax[2].semilogx(res["_plot"]["u_dem"][fl], zc[fl]/H, "ko", ms=4, label="DEM")
    ax[2].semilogx(np.maximum(model["prof"]["uOverSqrtGH"], 1e-6), model["prof"]["zOverH"],
                   "r-", label="model")
    if model.get("ngfDemCi") is not None:
        ngf = model["ngfDemCi"]
        ax[2].semilogx(np.maximum(ngf["uOverSqrtGH"], 1e-6), ngf["zOverH"], "b--", lw=0.8,
                       label="NGF on DEM C_i")
    ax[2].legend(fontsize=8)
    ax[2].set_xlabel("u / sqrt(gH) (final)")
    ax[2].set_ylim(0, 1.05)
    ax[2].set_title(f"RMSLE {res.get('RMSLE', float('nan')):.2f}, T {res.get('T', float('nan')):.2f}")
    fig.suptitle(f"{case['name']}: R {case['R']:g}, C_i {case['Ci']:g}, theta {case['theta']:g} deg, "
                 f"mu_ri {case['mu_ri']:g}")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def f3(x):
    try:
        return "%.3f" % x if np.isfinite(x) else "n/a"
    except TypeError:
        return str(x)


def f0(x):
    try:
        return "%.0f" % x if np.isfinite(x) else "n/a"
    except TypeError:
        return str(x)


def r2_window(CD, dS=0.005, rhoR=2500.0, rhoI=1000.0):
    """For R = 2 and the given CD (CS published): (f_max, g_min) with ice
    rising at C_i = 0.5 for f < f_max and sinking at C_i = 0.2 for
    f (1 + 0.6 kappa) > g_min (pointwise closure, rockice.reference)"""
    c0 = dict(CLOSURE_DEFAULTS, CD=CD, frictionFactor=0.0, kappa=0.0)
    c1 = dict(c0, frictionFactor=1.0)
    d_r, d_i = 2*dS, dS
    out = []
    for Ci in (0.5, 0.2):
        Srho = ice_segregation_length(c0, d_r, d_i, rhoR, rhoI, Ci)
        Sd = Srho - ice_segregation_length(c1, d_r, d_i, rhoR, rhoI, Ci)     # size part at f 1, kappa 0
        out.append(Srho/Sd)
    return out[0], out[1]


NO_SEGREGATION = 0.02   # |Delta COM / Delta COM_fin| below: no direction


def direction(d):
    """+1 ice up, -1 ice down, 0 no segregation (|d| < NO_SEGREGATION)"""
    return 0 if abs(d) < NO_SEGREGATION else int(np.sign(d))


def joint_calibration_lines(calibration):
    """README lines of the joint fit and its leave-one-out (calibration.json
    "joint")"""
    j = calibration["joint"]
    c = j["closure"]
    o = calibration.get("options", {})
    L = []
    if o:
        L.append("- This calibration.json: `validation/segregation/calibrate"
                 + (" --stagesFrom <earlier calibration.json>" if o.get("stagesFrom") else "")
                 + (f" --jointGrid {' '.join(map(str, o['jointGrid']))}" if o.get("jointGrid") else "")
                 + (f" --jointFev {' '.join(map(str, o['jointFev']))}" if o.get("jointFev") else "")
                 + (f" --variants {' '.join(o['variants'])}" if o.get("variants") else "")
                 + "`" + (" (stages 1 and 2 taken over from the earlier run: their DEM cases and closure "
                          "unchanged)" if o.get("stagesFrom") else "")
                 + (f"; the joint fit below is variant {calibration['default_variant']} (lowest mean "
                    "leave-one-out cost, see Closure variants)" if calibration.get("default_variant") else "")
                 + ".")
    if o.get("variants") and "grid" not in j:
        L = [x.replace("--jointGrid " + " ".join(map(str, o["jointGrid"])) + " ", "") for x in L]
    P = j["parameters"]
    fixed = j.get("fixed", {})
    L += [f"- Joint fit ({', '.join(P)}; kappa = 0"
          + "".join(f"; {k} {v}" for k, v in fixed.items())
          + f") over the {len(j['cases'])} DEM mixtures ({', '.join(j['cases'])}), mean cost: "
          + ", ".join(f"{p} = {c[p]:.4g}" for p in P) + f"; mean cost {j['cost']:.4f}"
          + (f" (coarse grid best {j['grid']['best']['cost']:.4f})" if "grid" in j else
             " (Nelder-Mead from " + ", ".join(f"{p} {j['start'][p]:.4g}" for p in P) + ")" if "start" in j else "")
          + f"; {j['runs']} segregatingColumn runs"
          + (f"; closure S_ice(C_i 0.2)/d_S for R = 2: {j['S_ice_at_C0.2_R2_over_dS']:.4f} "
             f"({'sinks' if j['S_ice_at_C0.2_R2_over_dS'] < 0 else 'rises'}; not a constraint here, the "
             "C_i 0.2 DEM case is in the fit)" if j.get("S_ice_at_C0.2_R2_over_dS") is not None else "")
          + ".",
          "", "Leave-one-out (the joint fit without the case, from the joint optimum; the case is then a "
          "prediction):", "",
          "| left out | " + " | ".join(P) + " | cost of the fit | cost of the left-out case "
          "(in the joint fit) | its dCOM/dCOM_fin: prediction / DEM |",
          "|---|" + "---|"*len(P) + "---|---|---|"]
    for r in j["loo"]:
        cl = r["closure"]
        L.append(f"| {r['left_out']} | " + " | ".join(f"{cl[p]:.4g}" for p in P) + " | "
                 f"{r['cost_fit']:.4f} | {r['cost_left_out']:.3f} ({j['per_case'][r['left_out']]['cost']:.3f}) | "
                 f"{f3(r['dCOM'])} / {f3(r['dem_dCOM'])} |")
    return L


def joint_results_lines(rows):
    """The results table of a run with the joint fit: DEM against the joint
    fit, its leave-one-out prediction, the staged calibration and the
    published closure"""
    nan = float("nan")
    cols = ("joint", "LOO", "staged", "published")
    get = lambda r, c: r if c == "joint" else r.get({"LOO": "loo"}.get(c, c), {})
    L = ["Columns: joint = the joint fit over every DEM mixture (the closure of this run); LOO = the "
         "leave-one-out prediction (the joint fit without that case); staged = stages 1-2 (CD on R = 1, "
         "frictionFactor and kappa on R = 2, C_i 0.5); published = the published closure.\n",
         "| case | R | C_i | theta | DEM steady | dCOM/dCOM_fin DEM | " + " | ".join(cols) +
         " | t_seg DEM | " + " | ".join(cols) + " | layers | RMSLE / T " + " | RMSLE / T ".join(cols) +
         " | NGF on DEM C_i: RMSLE / T |",
         "|---|---|---|---|---|---|" + "---|"*4 + "---|" + "---|"*4 + "---|" + "---|"*4 + "---|"]
    for r in rows:
        if not r["ok"]:
            L.append(f"| {r['case']} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | {r['steady']} | "
                     f"{f3(r['dem_dCOM'])} | failed: {' '.join(r['message'])} |")
            continue
        L.append(f"| {r['case']} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | {r['steady']} | "
                 f"{f3(r['dem_dCOM'])} | " + " | ".join(f3(get(r, c).get("model_dCOM", nan)) for c in cols)
                 + f" | {f0(r['dem_t_seg'])} | " + " | ".join(f0(get(r, c).get("model_t_seg", nan)) for c in cols)
                 + f" | {r.get('layers', 0)} | " + " | ".join(
                     f"{f3(get(r, c).get('RMSLE', nan))} / {f3(get(r, c).get('T', nan))}" for c in cols)
                 + f" | {f3(r.get('RMSLE_ngfDemCi', nan))} / {f3(r.get('T_ngfDemCi', nan))} |")
    L.append("")
    for c in cols:
        ok = [r for r in rows if r["ok"] and np.isfinite(get(r, c).get("model_dCOM", nan))]
        same = [r for r in ok if direction(r["dem_dCOM"]) == direction(get(r, c)["model_dCOM"])]
        err = [abs(get(r, c)["model_dCOM"] - r["dem_dCOM"]) for r in ok]
        if not ok:
            L.append(f"- {c}: no case of this run has it.")
            continue
        L.append(f"- {c}: direction of segregation (sign of Delta COM; |dCOM/dCOM_fin| < {NO_SEGREGATION:g} "
                 f"counts as none) right in {len(same)} of {len(ok)} "
                 f"cases; |dCOM/dCOM_fin model - DEM| mean {np.mean(err):.3f}, max {np.max(err):.3f}"
                 + f"; T mean {np.nanmean([get(r, c).get('T', nan) for r in ok]):.3f}.")
    L.append("")
    return L


# Out-of-sample targets per case: |Delta COM/Delta COM_fin error|, t_seg
# relative error, Theil's T of u from the predicted C_i(z)
TARGET_DCOM, TARGET_TSEG, TARGET_T = 0.15, 0.30, 0.15


def targets(r, m):
    """(dCOM error, t_seg relative error, T, met flags) of the measures m
    (model_dCOM, model_t_seg, T) against the DEM of row r"""
    nan = float("nan")
    e = m.get("model_dCOM", nan) - r["dem_dCOM"]
    ts = m.get("model_t_seg", nan)/r["dem_t_seg"] - 1 if r["dem_t_seg"] else nan
    T = m.get("T", nan)
    return e, ts, T, (abs(e) <= TARGET_DCOM, abs(ts) <= TARGET_TSEG, T <= TARGET_T)


def gap_reason(r, m):
    """Why the targets of measures m are missed for row r, from the numbers"""
    e, ts, T, met = targets(r, m)
    why = []
    if not met[0]:
        why.append(("over" if e > 0 else "under") + f"-segregates by {abs(e):.2f}")
    if not met[1]:
        why.append(f"t_seg {'late' if ts > 0 else 'early'} by {abs(ts)*100:.0f} %")
    if not met[2]:
        Tn = r.get("T_ngfDemCi", float("nan"))
        why.append(f"T {T:.2f}" + (f" (NGF on the DEM's own C_i: T {Tn:.2f}, the column's error)"
                                    if Tn > TARGET_T else f" (NGF on the DEM's own C_i: T {Tn:.2f}: "
                                    "the predicted C_i(z))"))
    return "; ".join(why)


def variant_lines(rows, calibration):
    """Closure variants fitted by calibrate --variants: per case the joint
    fit, the leave-one-out prediction (out of sample) and, for the cases
    that entered no fit before, the earlier fit's prediction, against the
    targets"""
    V = calibration.get("variants", {})
    if not V:
        return []
    j5 = calibration.get("joint5")
    new = set(c for c in V[next(iter(V))]["cases"]) - set(j5["cases"]) if j5 else set()
    L = ["## Closure variants and out-of-sample targets\n",
         f"Targets per case: |dCOM/dCOM_fin model - DEM| <= {TARGET_DCOM:g}, t_seg within "
         f"{TARGET_TSEG*100:.0f} %, Theil's T of u(z) from the predicted C_i(z) <= {TARGET_T:g}. Variants "
         "(`validation/segregation/calibrate --variants`, src/granularCore/segregationVelocity.H): "
         "shearRate = the published form (mobility gammaDot); contactRatio = mobility gammaDot with "
         "densityFriction contactRatio; fluctuation = mobility gammaDot (1 + beta "
         "I^-1/2) (Kharel and Rognon 2017) in flux and diffusion, with densityFriction contactRatio (the "
         "density term times (mu1_ii/mu1_ri)^nRho, after the drag of Tripathi and Khakhar 2013). Each is "
         "fitted jointly over every DEM mixture; LOO = the fit without the case (out of sample). A "
         "mobility from the NGF fluidity G itself is no variant: in the column gammaDot = mu G with mu = "
         "tan theta through the layer, so it is the shear rate up to a constant that CD absorbs."
         + (" pre = the joint fit over the " + str(len(j5["cases"])) + " earlier cases ("
            + ", ".join(j5["cases"]) + "), the prediction made before the " + str(len(new))
            + " later cases entered any fit (in sample for the earlier cases, marked *)." if j5 else "") + "\n"]
    for name, v in V.items():
        P = v["parameters"]
        L.append(f"- {name}: joint " + ", ".join(f"{p} {v['closure'][p]:.4g}" for p in P)
                 + f"; mean cost {v['cost']:.4f}, mean leave-one-out cost {v['loo_mean_cost']:.4f}; "
                 f"{v['runs']} runs, {v['wall_s']:.0f} s (Nelder-Mead {v['maxfev']['joint']} joint / "
                 f"{v['maxfev']['loo']} per leave-one-out evaluations).")
    L.append("")
    cols = [(n, k) for n in V for k in ("joint", "LOO")] + ([("pre", "")] if j5 else [])
    L.append("| case | " + " | ".join(f"{n} {k}".strip() + ": dCOM err / t_seg err / T" for n, k in cols)
             + " | LOO targets met (" + ", ".join(V) + ") |")
    L.append("|---|" + "---|"*len(cols) + "---|")
    fmt = lambda e, ts, T, met: (f"{e:+.2f}{'' if met[0] else '!'} / {ts*100:+.0f}%{'' if met[1] else '!'}"
                                 f" / {T:.2f}{'' if met[2] else '!'}")
    count = {n: [0, 0, 0, 0] for n in V}
    count_pre = [0, 0, 0, 0]
    for r in rows:
        if not r["ok"] or "variants" not in r:
            continue
        cells, metc = [], []
        for n, k in cols:
            m = r["variants"][n]["joint" if k == "joint" else "loo"] if n != "pre" else r.get("pre", {})
            if not m:
                cells.append("n/a")
                continue
            t = targets(r, m)
            cells.append(fmt(*t) + ("*" if n == "pre" and r["case"] not in new else ""))
            if k == "LOO":
                count[n][0] += all(t[3])
                count[n][1] += t[3][0]
                count[n][2] += t[3][1]
                count[n][3] += t[3][2]
                metc.append("/".join("y" if x else "n" for x in t[3]))
            if n == "pre" and r["case"] in new:
                for i, x in enumerate((all(t[3]),) + tuple(t[3])):
                    count_pre[i] += x
        L.append(f"| {r['case']} | " + " | ".join(cells) + " | " + ", ".join(metc) + " |")
    nrow = sum(1 for r in rows if r["ok"] and "variants" in r)
    L.append("\n(! = target missed; met flags y/n for dCOM / t_seg / T.)\n")
    for n in V:
        c = count[n]
        L.append(f"- {n}, out of sample (LOO): all three targets met in {c[0]} of {nrow} cases; dCOM in {c[1]}, "
                 f"t_seg in {c[2]}, T in {c[3]}.")
    if j5 and new:
        L.append(f"- pre (the earlier {len(j5['cases'])}-case fit) on the {len(new)} later cases: all three met in "
                 f"{count_pre[0]}; dCOM in {count_pre[1]}, t_seg in {count_pre[2]}, T in {count_pre[3]}.")
    best = calibration.get("default_variant")
    if best:
        L.append(f"- Default: {best}, the lower mean leave-one-out cost ("
                 + ", ".join(f"{n} {v['loo_mean_cost']:.4f}" for n, v in V.items())
                 + "); the study's closure above (\"joint\") is its joint fit.")
    L.append("\nGaps of the default's leave-one-out predictions:\n")
    for r in rows:
        if not r["ok"] or "variants" not in r or not best:
            continue
        why = gap_reason(r, r["variants"][best]["loo"])
        if why:
            extra = ""
            if "base_u_dem" in r:
                extra = (f" Lowest flowing slab u/sqrt(gH) DEM {r['base_u_dem']:.2g}, the joint fit "
                         f"{r['base_u_model']:.2g}.")
            L.append(f"- {r['case']} (R {r['R']:g}, C_i {r['Ci']:g}, theta {r['theta']:g}, DEM steady "
                     f"{r['steady']}): {why}.{extra}")
    L.append("")
    return L


def joint_gaps_lines(rows, calibration):
    """'What the gaps mean' of a run with the joint fit: measured, per case
    and for the closure as a whole"""
    nan = float("nan")
    j = calibration["joint"]
    c = j["closure"]
    L = []
    L.append(f"- The joint fit has {len(j['parameters'])} parameters for {len(j['cases'])} cases; its values "
             f"are effective parameters of this closure for rock-ice (the DEM's rock-ice contact friction mu_ri; "
             f"the DEM's 10 % polydispersity; the quasi-steady shear below), not measurements: CD "
             f"{c['CD']:.3g} (published {CLOSURE_DEFAULTS['CD']:g}), frictionFactor {c['frictionFactor']:.3g} "
             f"(published 1), kappaRho {c['kappaRho']:.3g} (kappa 0). kappaRho > 0 means a buoyant rise of ice "
             "that weakens where ice is scarce; it is the one concentration dependence of the closure in this "
             "fit, in place of the staged fit's size-term asymmetry kappa." if c["kappaRho"] > 0 else
             f"- The joint fit: CD {c['CD']:.3g}, frictionFactor {c['frictionFactor']:.3g}, kappaRho "
             f"{c['kappaRho']:.3g} (kappa 0); kappaRho <= 0: the data did not ask for a density term weaker "
             "where ice is scarce.")
    loo_err, joint_err = [], []
    for r in rows:
        if not r["ok"] or "loo" not in r:
            continue
        lo, st, pb = r["loo"], r.get("staged", {}), r.get("published", {})
        ej, el = abs(r["model_dCOM"] - r["dem_dCOM"]), abs(lo["model_dCOM"] - r["dem_dCOM"])
        joint_err.append(ej)
        loo_err.append(el)
        txt = (f"- {r['case']}: Delta COM / Delta COM_fin DEM {f3(r['dem_dCOM'])}; joint fit "
               f"{f3(r['model_dCOM'])}, leave-one-out prediction {f3(lo['model_dCOM'])} (CD "
               f"{lo['closure']['CD']:.3g}, f {lo['closure']['frictionFactor']:.3g}, kappaRho "
               f"{lo['closure']['kappaRho']:.3g}"
               + "".join(f", {p} {lo['closure'][p]:.3g}" for p in j["parameters"]
                         if p not in ("CD", "frictionFactor", "kappaRho"))
               + f"), staged {f3(st.get('model_dCOM', nan))}, published "
               f"{f3(pb.get('model_dCOM', nan))}; t_seg DEM {f0(r['dem_t_seg'])}, joint {f0(r['model_t_seg'])}, "
               f"leave-one-out {f0(lo['model_t_seg'])} sqrt(H/g)")
        if "lowerHalf_Ci_dem" in r:
            txt += (f"; mean C_i of the lower half of the flowing layer DEM {f3(r['lowerHalf_Ci_dem'])}, joint "
                    f"{f3(r['lowerHalf_Ci_model'])}")
        txt += "."
        same_closure = all(abs(lo["closure"][k] - c[k]) < 1e-12 for k in j["parameters"])
        if direction(lo["model_dCOM"]) != direction(r["dem_dCOM"]):
            txt += " Without this case the fit predicts the wrong direction of segregation for it."
        elif same_closure:
            txt += (" The fit without this case did not move from the joint optimum (its Nelder-Mead "
                    "evaluations from there found no better point), so the leave-one-out value is the joint "
                    "fit's: an optimistic bound for a prediction of this case.")
        elif el > max(2*ej, ej + 0.1):
            txt += (" Without this case the fit predicts it clearly worse: the case holds information the "
                    "others do not (the closure's parameters are not pinned by the rest).")
        else:
            txt += " Its leave-one-out prediction is about as good as the joint fit: the others carry it."
        if r["dem_dCOM"] < 0:
            says = lambda d: ("gets it" if direction(d) < 0 else
                              "predicts no segregation" if direction(d) == 0 else "predicts ice rising")
            txt += (" This is the case where the paper reports downward ice segregation (Cui et al. Fig. 3b); "
                    "the DEM here has it: the joint fit " + says(r["model_dCOM"]) + ", its leave-one-out "
                    "prediction " + says(lo["model_dCOM"])
                    + (", the staged calibration (pointwise sinking constraint at C_i 0.2) "
                       + says(st.get("model_dCOM", nan)) if st else "")
                    + (", the published closure " + says(pb.get("model_dCOM", nan)) if pb else "") + ".")
            if "base_Ci_dem" in r:
                txt += (f" Lowest flowing slab C_i DEM {f3(r['base_Ci_dem'])}, joint fit "
                        f"{f3(r['base_Ci_model'])}.")
        L.append(txt)
    if loo_err:
        mf = j.get("maxfev", {}).get("loo")
        L.append(f"- Over the {len(loo_err)} cases |dCOM/dCOM_fin - DEM|: joint fit mean {np.mean(joint_err):.3f}, "
                 f"leave-one-out mean {np.mean(loo_err):.3f} (the prediction error of this closure with these "
                 "DEM cases). The leave-one-out fits start from the joint optimum"
                 + (f" and take at most {mf} Nelder-Mead evaluations" if mf else "")
                 + ", so they may move less far from it than a full refit would: the leave-one-out errors "
                 "are, if anything, optimistic.")
    s1 = calibration.get("stage1", {})
    r1 = [r for r in rows if r["ok"] and r["case"] == s1.get("case")]
    rng = s1.get("CD_within_10pct_of_min_cost")
    if r1 and rng and c["CD"] > 2*rng[1]:
        r1 = r1[0]
        L.append(f"- The largest remaining gap is the density-only case {r1['case']} (R = 1): alone it asks for "
                 f"CD = {s1['CD']:.3g} (stage 1; cost within 10 % of its minimum for CD in [{rng[0]:.3g}, "
                 f"{rng[1]:.3g}]), the joint fit takes CD = {c['CD']:.3g}, {c['CD']/s1['CD']:.1f} times more, "
                 "which the cases with a size difference ask for (with frictionFactor near 1 the size term is "
                 "the published one). In a closure that adds the size and the density terms, one CD cannot "
                 "serve both: measured against this DEM, density segregation between equal-sized rock and ice "
                 "is weaker than the density part that the mixed-size cases need, i.e. the two mechanisms do "
                 "not add. The joint fit therefore over-predicts this case (Delta COM / Delta COM_fin "
                 f"{f3(r1['model_dCOM'])} against {f3(r1['dem_dCOM'])}, t_seg {f0(r1['model_t_seg'])} against "
                 f"{f0(r1['dem_t_seg'])}; the DEM's lower half keeps C_i {f3(r1.get('lowerHalf_Ci_dem', nan))}, "
                 f"the model's {f3(r1.get('lowerHalf_Ci_model', nan))}; the DEM case is not steady by its own "
                 "test). A density coefficient that depends on the size ratio (Duan et al. 2021 fit their "
                 "combined model over size and density ratios; their form could not be retrieved) is the "
                 "next closure to try (the DEM's 10 % polydispersity is the same in every case, so it does not single out "
                 "R = 1).")
    r2 = [r for r in rows if r["ok"] and r["R"] > 1]
    if r2:
        ratio = [r["model_t_seg"]/r["dem_t_seg"] for r in r2 if np.isfinite(r["model_t_seg"])]
        if ratio and min(ratio) > 1.5:
            L.append("- For R = 2 the DEM segregates faster than the model: t_seg DEM " + ", ".join(
                f"{f0(r['dem_t_seg'])} ({r['case']})" for r in r2) + " against the joint fit's " + ", ".join(
                f0(r["model_t_seg"]) for r in r2) + f" sqrt(H/g), {min(ratio):.1f} to {max(ratio):.1f} times "
                "slower, while the final levels are close: the DEM's rise is fast and then flat. The flux is "
                "proportional to the mobility (the shear rate, or with mobility fluctuation gammaDot (1 + beta "
                "I^-1/2)), and the model's base shears far less than the DEM's: lowest "
                "flowing slab u/sqrt(gH) " + ", ".join(
                    f"DEM {r['base_u_dem']:.2g}, model {r['base_u_model']:.2g}" for r in r2 if "base_u_dem" in r)
                + " (the quasi-steady NGF column, next bullets).")
    return L


def write_readme(path, args, rows, skipped, closure, t_total, preds=None, calibration=None, staged=None,
                 notChute=()):
    L = []
    L.append("# validation/segregation: predicted segregation against the DEM\n")
    # the command that wrote this file, without where it was written
    argv, skip = [], False
    for x in sys.argv[1:]:
        if skip:
            skip = False
        elif x == "--out":
            skip = True
        elif not x.startswith("--out="):
            argv.append(shlex.quote(x))
    command = " ".join(["validation/segregation/run"] + argv)
    L.append(f"Generated by `{command}` (`segregation.py`; do not edit by hand). "
             "Every number and plot comes from the DEM chute mixtures in `validation/dem/data/` "
             f"({len(rows)} in this run) and segregatingColumn. Re-run the same command after new DEM cases "
             "land.\n")
    L.append("```\nvalidation/segregation/run                      # this file, results.json, plots/\n"
             "validation/segregation/run --set kappa=0.5 --out DIR   # a sensitivity run\n"
             "validation/segregation/run --ci --out DIR       # the reduced check of ctest\n"
             "validation/segregation/run --chute2D            # rockIceFoam's 2D chute on the creeping cases: chute2D.md\n```\n")
    L.append("## Method\n")
    L.append("- Each DEM mixture gives a segregatingColumn case: its theta, H (= z_surface - z_bed of the DEM), "
             "d_r = d_S max(R, 1), d_i = d_r/R, rho 2500/1000, Table 1 laws by contact friction "
             "(rock-ice law by mu_ri), NGF (lambda 0.4), phi 0.6, lithostatic pressure, "
             f"{args.nCells} cells, segregation flux {args.scheme}; the well-mixed start C_i = the mean; run "
             "for the DEM's simulated time.")
    L.append("- Closures (src/granularCore/segregationVelocity.H): "
             + ", ".join(f"{k} = {v}" if isinstance(v, str) else f"{k} = {v:.4g}" for k, v in closure.items())
             + ((" (the joint fit over every DEM mixture: `validation/segregation/calibrate` -> "
                 "calibration.json \"joint\"; predictions by leave-one-out)") if staged is not None else
                (" (calibrated: `validation/segregation/calibrate` -> calibration.json; "
                 + "; ".join(f"{c}: {r}" for c, r in calibration.get("roles", {}).items())
                 + "; every other case is a prediction)") if calibration else " (the published closure)")
             + ". Published: " + ", ".join(f"{k} = {v:g}" for k, v in CLOSURE_DEFAULTS.items())
             + ". C_S and A: Schlick et al. 2015 / Fan et al. 2014 (verified against a public "
               "restatement only); C_D: Xiao et al. 2016 (not verified); kappa, kappaRho, frictionFactor: this "
               "project's parameters for the concentration dependence of the size and the density terms "
               "and the contact friction (src/granularCore/segregationVelocity.H).")
    L.append("- Final Delta COM / Delta COM_fin: mean over the DEM's averaging window (the model's over the same "
             "times). t_seg: first time the rising species reaches 90 % of its rise to that final level, "
             "computed in the same way from both time series, in sqrt(H/g).")
    L.append("- u(z): final profiles; flowing layers = DEM slab centre inside the layer with DEM u > 0; model "
             f"u averaged over each slab; RMSLE (natural log; a model speed 0 counts as {ZERO_SPEED:g}) and "
             "Theil's T of Cui et al. Appendix B, u in sqrt(gH).\n")
    if calibration:
        L.append("## Calibration (`validation/segregation/calibrate` -> calibration.json)\n")
        L.append("Cost of a case: " + calibration.get("cost", "") + "; CS and A fixed at the published "
                 "values. Plots: " + ", ".join(f"[{n}](plots/calibration_{n}.png)" for n in ("stage1", "stage2")
                                               if calibration.get(n, {}).get("case") and
                                               "skipped" not in calibration.get(n, {})) + ".\n")
        s1, s2 = calibration.get("stage1", {}), calibration.get("stage2", {})
        if "skipped" in s1:
            L.append(f"- Stage 1 (CD on {s1.get('case')}): skipped, {s1['skipped']}.")
        elif s1:
            rng = s1.get("CD_within_10pct_of_min_cost")
            L.append(f"- Stage 1, CD on {s1['case']} (R = 1: density alone): CD = {s1['CD']:.4g} "
                     f"(published {s1['CD_published']:g}); cost {s1['cost']:.4f} (dCOM(t) "
                     f"{s1['cost_dCOM_t']:.4f} + C_i {s1['cost_Ci_final']:.4f}) against "
                     f"{s1['cost_published']:.4f} with the published CD"
                     + (f"; cost within 10 % of its minimum for CD in [{rng[0]:.3g}, {rng[1]:.3g}]" if rng else "")
                     + f"; {s1['runs']} segregatingColumn runs.")
        if "skipped" in s2:
            L.append(f"- Stage 2 (frictionFactor, kappa on {s2.get('case')}): skipped, {s2['skipped']}.")
        elif s2:
            gb = s2["grid_best_unconstrained"]
            L.append(f"- Stage 2, frictionFactor and kappa on {s2['case']} (R = 2: size and density compete), "
                     f"CD from stage 1: frictionFactor = {s2['frictionFactor']:.4g}, kappa = {s2['kappa']:.4g}; "
                     f"cost {s2['cost']:.4f} (dCOM(t) {s2['cost_dCOM_t']:.4f} + C_i {s2['cost_Ci_final']:.4f}) "
                     f"against {s2['cost_published']:.4f} with f = 1, kappa = 0. Constraint ({s2['constraint']}): "
                     f"{'met' if s2['constraint_met'] else 'NOT met'}, S_ice(C_i 0.2)/d_S = "
                     f"{s2['S_ice_at_C0.2_over_dS']:.4f}. Best grid point without the constraint: f "
                     f"{gb['frictionFactor']:.3g}, kappa {gb['kappa']:.3g}, cost {gb['cost']:.4f}; "
                     f"{s2['runs']} segregatingColumn runs.")
        if "joint" in calibration:
            L.extend(joint_calibration_lines(calibration))
        res = calibration.get("residuals", [])
        if res:
            names = [n for n in ("published", "calibrated", "joint") if n in res[0]]
            L.append("\nResiduals (cost terms dCOM(t) / final C_i) per DEM mixture (calibrated = staged; "
                     "role: in the staged calibration):\n")
            L.append("| case | role | " + " | ".join(names) + " |")
            L.append("|---|---|" + "---|"*len(names))
            for r in res:
                L.append(f"| {r['case']} | {r['role']} | " + " | ".join(
                    f"{r[n]['cost_dCOM_t']:.3f} / {r[n]['cost_Ci_final']:.3f}" for n in names) + " |")
        L.append("")
    L.append("## Results\n")
    if not rows:
        L.append("No DEM mixture case has finished yet (validation/dem/data holds only single-phase cases: "
                 + (", ".join(skipped) if skipped else "none") + "). The pipeline is checked by "
                 "`run --ci` (ctest `case.segregationValidationTest`) on a synthetic case.\n")
    elif staged is not None:
        L.extend(joint_results_lines(rows))
        L.append("Plots: " + ", ".join(f"[{r['case']}](plots/{r['case']}.png)" for r in rows if r["ok"]) + "\n")
        L.extend(variant_lines(rows, calibration))
    else:
        L.append("Model columns: the closure of the run" + (" (calibrated); published: the published closure"
                 if calibration else "") + ".\n")
        L.append("| case | role | R | C_i | theta | mu_ri | DEM steady | dCOM/dCOM_fin DEM | model | published | "
                 "t_seg DEM | model | published | layers | RMSLE | T | published RMSLE | T | "
                 "NGF on DEM C_i: RMSLE | T | model wall [s] |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            if not r["ok"]:
                L.append(f"| {r['case']} | {r.get('role', '')} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | "
                         f"{r['mu_ri']:g} | {r['steady']} | {f3(r['dem_dCOM'])} | failed: "
                         f"{' '.join(r['message'])} | | | | | | | | | | | | |")
                continue
            pb = r.get("published", {})
            nan = float("nan")
            L.append(f"| {r['case']} | {r.get('role', '')} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | "
                     f"{r['mu_ri']:g} | {r['steady']} | {f3(r['dem_dCOM'])} | {f3(r['model_dCOM'])} | "
                     f"{f3(pb.get('model_dCOM', nan))} | {f0(r['dem_t_seg'])} | {f0(r['model_t_seg'])} | "
                     f"{f0(pb.get('model_t_seg', nan))} | {r.get('layers', 0)} | "
                     f"{f3(r.get('RMSLE', nan))} | {f3(r.get('T', nan))} | {f3(pb.get('RMSLE', nan))} | "
                     f"{f3(pb.get('T', nan))} | {f3(r.get('RMSLE_ngfDemCi', nan))} | "
                     f"{f3(r.get('T_ngfDemCi', nan))} | {r['wall_s']:.1f} |")
        L.append("")
        L.append("Plots: " + ", ".join(f"[{r['case']}](plots/{r['case']}.png)" for r in rows if r["ok"]) + "\n")
        sens = [r for r in rows if r.get("sensitivity")]
        if sens:
            L.append("Sensitivity (one closure change at a time): model dCOM/dCOM_fin / t_seg / T\n")
            names = [v for v, _ in SENSITIVITY]
            L.append("| case | " + " | ".join(names) + " |")
            L.append("|---|" + "---|"*len(names))
            for r in sens:
                L.append(f"| {r['case']} | " + " | ".join(
                    f"{f3(v['dCOM'])} / {f0(v['t_seg'])} / {f3(v['T'])}" for v in r["sensitivity"]) + " |")
            L.append("")
        same = [r for r in rows if r["ok"] and np.sign(r["dem_dCOM"]) == np.sign(r["model_dCOM"])]
        L.append(f"Direction of segregation (sign of Delta COM) right in {len(same)} of "
                 f"{sum(r['ok'] for r in rows)} cases.\n")
    if preds and staged is not None:
        L.append("## Predictions for the queued DEM mixtures not in yet (ahead of the DEM)\n")
        L.append("validation/dem/queue/reference.txt's mixtures that have not landed, H = 20 d_S, run to 300 "
                 "sqrt(H/g) from the well-mixed start; Delta COM / Delta COM_fin at the end, t_seg in sqrt(H/g), "
                 "u(H/2)/u(H), for the closure of this run (the joint fit, \"run closure\") and the published "
                 "closure. The closure has no dependence on the rock-ice contact friction mu_ri (frictionFactor "
                 "is one number), so these cases test the rheology's mu_ri, not the segregation closure's.\n")
    elif preds:
        L.append("## Predictions for the queued DEM mixtures not in yet (ahead of the DEM)\n")
        L.append("validation/dem/queue/reference.txt's mixtures that have not landed, H = 20 d_S, run to 300 "
                 "sqrt(H/g) from the well-mixed start; Delta COM / Delta COM_fin at the end, t_seg in sqrt(H/g), "
                 "u(H/2)/u(H) (small: the shear concentrates in the ice-rich top), for the closure of this run "
                 "(\"run closure\"), the published closure and variants of it (f = frictionFactor). The paper's DEM (Fig. 3b): about 1 for R <= 1, << 1 for "
                 "R = 2 at C_i = 0.5, negative for R = 2 at C_i = 0.2. The f/kappa variants are chosen by hand "
                 "from the pointwise closure, not fitted to DEM data: with the published CD (%g), ice rises "
                 "at C_i = 0.5 for R = 2 when f < %.2f and sinks at C_i = 0.2 when f (1 + 0.6 kappa) > %.2f; "
                 "with the CD of this run (%.3g) the window is f < %.2f and f (1 + 0.6 kappa) > %.2f, "
                 % ((CLOSURE_DEFAULTS["CD"],) + r2_window(CLOSURE_DEFAULTS["CD"]) + (closure["CD"],)
                    + r2_window(closure["CD"])) +
                 ("which the last variant (f 0.2, kappa 0.9) sits in. "
                  if r2_window(closure["CD"])[0] > 0.2 and 0.2*(1 + 0.6*0.9) > r2_window(closure["CD"])[1]
                  else "which the last variant (f 0.2, kappa 0.9) misses. ") +
                 "They show that the closure can hold "
                 "the paper's R = 2 regime; which part of the window is right is for the R = 2 DEM cases "
                 "(stage 2 of calibrate) to say.\n")
    if preds:
        names = list(preds[0]["variants"])
        L.append("| case | R | C_i | theta | mu_ri | " + " | ".join(f"{n}: dCOM / t_seg / u(H/2)/u(H)" for n in names) + " |")
        L.append("|---|---|---|---|---|" + "---|"*len(names))
        for r in preds:
            cells = []
            for n in names:
                v = r["variants"][n]
                cells.append("failed" if not v["ok"] else
                             f"{f3(v['dCOM'])} / {f0(v['t_seg'])} / {f3(v['u_half_over_surface'])}")
            L.append(f"| {r['case']} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | {r['mu_ri']:g} | " + " | ".join(cells) + " |")
        L.append("")
    L.append("## What the gaps mean\n")
    if staged is not None:
        L.extend(joint_gaps_lines(rows, calibration))
    else:
        if calibration:
            fitted = [p for st, ps in (("stage1", ["CD"]), ("stage2", ["frictionFactor", "kappa"]))
                      if calibration.get(st) and "skipped" not in calibration[st] for p in ps]
            unfitted = [p for p in ("CD", "frictionFactor", "kappa") if p not in fitted]
            L.append("- " + (", ".join(fitted[:-1]) + " and " if len(fitted) > 1 else "") + fitted[-1]
                     + (" is" if len(fitted) == 1 else " are") + " fitted to this DEM "
                     "(one case per stage, see Calibration)"
                     + (("; " + ", ".join(unfitted) + " stay at the published values (their DEM case had not "
                         "landed)") if unfitted else "") + "; fitted values are "
                     "effective parameters of this closure for rock-ice, not measurements: they absorb "
                     "what the closure does not hold (smooth rock-ice contacts, mu_ri = 0.01, against the "
                     "frictional glass beads the published coefficients come from; the DEM's 10 % polydispersity; "
                     "the quasi-steady shear below). CS and A stay at the published values (verified only against "
                     "a public restatement). Cases marked prediction were not used in any fit.")
        else:
            L.append("- The closure coefficients are literature values for frictional glass-bead-like grains, not "
                     "fits to this DEM: C_D is unverified, and no coefficient knows that rock-ice contacts are "
                     "smooth (mu_ri = 0.01). Size segregation needs enduring frictional contacts (Jing et al. 2017; "
                     "Cui et al. Fig. 3g), so with frictionFactor = 1 the size term is expected to be too strong for "
                     "rock-ice, most visibly for R > 1 where it competes with density.")
        L.append("- With kappa = 0 the size flux is symmetric in concentration; the only concentration dependence of "
                 "the direction is then through dbar in the density term, which for R > 1 makes ice rise more "
                 "easily where the large rock dominates, the opposite of the DEM trend. The downward ice "
                 "segregation of R = 2, C_i = 0.2 (Cui et al. Fig. 3b) needs kappa > 0 (the closure's asymmetry; "
                 "Duan et al. 2021 report the concentration-dependent direction) together with a size term "
                 "comparable to the density term (frictionFactor); the calibration keeps it as a constraint, and "
                 "the mix_R2_C0.2_t20 DEM case, when it lands, tests it as a prediction.")
        if calibration and "skipped" in calibration.get("stage2", {"skipped": 1}):
            fm, gm = r2_window(closure["CD"])
            L.append(f"- Stage 2 has not run (mix_R2_C0.5_t20 not in the data): with the fitted CD "
                     f"({closure['CD']:.3g}) and frictionFactor {closure['frictionFactor']:g}, kappa "
                     f"{closure['kappa']:g}, the size term outweighs the density term for R = 2 even more than with "
                     "the published CD, and the closure of this run predicts ice sinking at C_i = 0.5 (table above), "
                     "against the paper's rising ice; the lower CD narrows the window of frictionFactor in which "
                     f"the paper's R = 2 regime holds to f < {fm:.2f}. The R = 2 predictions of the run closure are "
                     "therefore not to be trusted before stage 2.")
        for r in rows:
            if not r["ok"] or "lowerHalf_Ci_dem" not in r:
                continue
            pb = r.get("published", {})
            txt = (f"- {r['case']} ({r.get('role', '')}): final Delta COM / Delta COM_fin model {f3(r['model_dCOM'])}"
                   + (f" (published closure {f3(pb['model_dCOM'])})" if pb else "")
                   + f" against DEM {f3(r['dem_dCOM'])}; t_seg model {f0(r['model_t_seg'])}"
                   + (f" (published {f0(pb['model_t_seg'])})" if pb else "")
                   + f" against {f0(r['dem_t_seg'])} sqrt(H/g); mean C_i of the lower half of the flowing layer DEM "
                   f"{f3(r['lowerHalf_Ci_dem'])}, model {f3(r['lowerHalf_Ci_model'])}.")
            if r.get("role", "").startswith("calibration (CD)"):
                txt += (" The DEM rises fast at first and slowly later (ice left in the rock-rich lower part"
                        + (", the DEM not steady by its own test" if str(r["steady"]) == "False" else "")
                        + "), which no single CD of this closure follows: the fitted "
                        "CD trades the early rate for the late level (see plots/calibration_stage1.png). A "
                        "concentration-dependent density term (light grains rising more slowly among many heavy "
                        "ones; Duan et al. 2021's quadratic dependence) would be the next closure to try.")
            elif r.get("role", "").startswith("calibration (frictionFactor") and calibration:
                s2 = calibration["stage2"]
                g = np.array(s2["grid"]["cost"])
                kap_spread = float(np.nanmax(np.nanmax(g, axis=0) - np.nanmin(g, axis=0)))
                f_spread = float(np.nanmax(np.nanmax(g, axis=1) - np.nanmin(g, axis=1)))
                gb = s2["grid_best_unconstrained"]
                txt += (f" On the (f, kappa) grid the cost changes by up to {f_spread:.2f} along f but at most "
                        f"{kap_spread:.2f} along kappa at fixed f: this case pins f, not kappa. kappa = "
                        f"{s2['kappa']:.3g} comes from the constraint (ice sinking at C_i = 0.2 with f near the "
                        f"data's optimum; the search bound is |kappa| < 0.95), and the constraint binds: without it "
                        f"the best grid point is f {gb['frictionFactor']:.3g}, kappa {gb['kappa']:.3g}, cost "
                        f"{gb['cost']:.3f} against {s2['cost']:.3f}, i.e. this DEM case asks for a weaker size term "
                        "than the paper's downward ice at C_i = 0.2 allows in this closure. The DEM's rise is "
                        f"fast and then flat (t_seg {f0(r['dem_t_seg'])} against the model's {f0(r['model_t_seg'])}; "
                        f"its flowing slabs below 0.7 H hold C_i {f3(r['bulk_Ci_dem'][0])} to "
                        f"{f3(r['bulk_Ci_dem'][1])} under the ice-rich top), the model's rise slow and its "
                        "profile smooth.")
            elif r.get("role") == "prediction" and pb and np.isfinite(pb.get("model_dCOM", float("nan"))):
                better = abs(r["model_dCOM"] - r["dem_dCOM"]) < abs(pb["model_dCOM"] - r["dem_dCOM"])
                txt += (" The calibration brings this prediction " + ("closer to" if better else "further from")
                        + " the DEM" + ("" if better else
                        ": the coefficients fitted on the other cases weaken the lift of this one, in which size "
                        "and density both raise the ice (CD from R = 1 lowers the density term"
                        + (", frictionFactor from R = 2 the size term" if calibration and "frictionFactor" in
                           calibration.get("stage2", {}) else ", and frictionFactor <= 1 cannot strengthen the "
                           "size term") + "); the closure's terms, as written, are not transferable between "
                        "the rock-ice cases")
                        + ".")
            L.append(txt)
    L.append("- The shear rate is quasi-steady (the steady NGF column on the current C_i): the DEM's transient "
             "(acceleration from rest, then, below the rocks' stopping angle, the slowing down of the layer as "
             "its base turns rock-rich) is not modelled; t_seg compares the whole approach, not only the "
             "closure.")
    for r in rows:
        if not r["ok"] or "RMSLE_ngfDemCi" not in r:
            continue
        column_part = r["RMSLE_ngfDemCi"] > 0.5*r["RMSLE"]
        capped = r["model_dCOM"] < r["dem_dCOM"] and r["base_u_model"] < 0.1*r["base_u_dem"]
        L.append(f"- {r['case']}: NGF on the DEM's own final C_i(z) gives RMSLE {f3(r['RMSLE_ngfDemCi'])}, "
                 f"T {f3(r['T_ngfDemCi'])}, against {f3(r['RMSLE'])}, {f3(r['T'])} with the predicted C_i(z): "
                 + ("the RMSLE is mostly the column's (its creeping base is slower than the DEM's), the rest "
                    "is the predicted segregation. " if column_part else
                    "most of the RMSLE comes from the predicted C_i(z) (the column on the DEM's C_i does much "
                    "better). ")
                 + f"Lowest flowing slab: C_i DEM {f3(r['base_Ci_dem'])}, model {f3(r['base_Ci_model'])}; "
                 f"u/sqrt(gH) DEM {r['base_u_dem']:.2g}, model {r['base_u_model']:.2g}"
                 + (": a base that hardly shears hardly segregates, which caps the model's final Delta COM"
                    + (" (a larger C_S speeds the approach, see the sensitivity table, but raises the final "
                       "level less)." if r.get("sensitivity") else ".") if capped else "."))
    L.append("- u(z) inherits the errors of the NGF column itself (see validation/profiles: basal shear, "
             "phi = 0.6) on top of the predicted C_i(z): compare the RMSLE/T here with validation/profiles' "
             "NGF on the DEM's own C_i(z) to separate the two.")
    if skipped:
        L.append(f"\nNot mixtures (skipped): {', '.join(skipped)}.")
    if notChute:
        L.append(f"\nNot inclined chutes (planar shear cells; skipped): {', '.join(notChute)}.")
    L.append(f"\nStudy wall time {t_total:.0f} s.")
    open(path, "w").write("\n".join(L) + "\n")


def synthetic_ci(outdir, tmp, closure, nCells):
    """A synthetic 'DEM' mixture from segregatingColumn itself (R 0.7, C_i
    0.5, 20 deg), in the layout of validation/dem/data, plus a one-species
    case that must be skipped. Returns the data folder."""
    data = os.path.join(tmp, "data")
    os.makedirs(data)
    H, zb, dS = 0.1, 0.0085, 0.005
    base = {"name": "syn_mix_R0.7_C0.5_t20", "Ci": 0.5, "R": 0.7, "theta": 20.0, "mu_rr": 0.6,
            "mu_ii": 0.01, "mu_ri": 0.01, "dS": dS, "rhoR": 2500.0, "rhoI": 1000.0, "g": 9.81,
            "H": H, "z_bed": zb, "ts": {"t": np.array([0.0, 20.0])}}
    m = run_model(base, tmp, closure, nCells)
    assert m["ok"], m
    mts, mpr = m["ts"], m["prof"]
    lo = np.arange(13)*0.01
    hi = lo + 0.01
    z = lo + 0.005
    u = np.array([slab_mean(mpr["z"], mpr["u"], a - zb, b - zb) if b - zb > 0 and a - zb < H else 0.0
                  for a, b in zip(lo, hi)])
    u[(z - zb) >= H] = 0
    C = np.interp(z - zb, mpr["z"], mpr["Ci"])

    def write(path, params, t, ci, cr, d, u, C, avg):
        with h5py.File(path, "w") as f:
            for k, v in params.items():
                f.attrs["params." + k] = v
            f.attrs["demProfiles.H_m"] = H
            f.attrs["demProfiles.z_bed_m"] = zb
            f.attrs["steady"] = "True"
            f.attrs["t_seg_s"] = ""
            f.attrs["average.t_start"] = avg
            f.attrs["average.t_end"] = t[-1]
            g = f.create_group("timeseries")
            for k, v in (("t", t), ("com_ice", ci), ("com_rock", cr), ("dCOM_over_fin", d)):
                g[k] = v
            p = f.create_group("profiles")
            for k, v in (("z", z), ("z_lo", lo), ("z_hi", hi), ("u", u), ("C_i", C)):
                p[k] = v

    params = {"Ci": 0.5, "R": 0.7, "theta": 20.0, "mu_rr": 0.6, "mu_ii": 0.01, "mu_ri": 0.01,
              "dS": dS, "rhoR": 2500.0, "rhoI": 1000.0, "g": 9.81}
    write(os.path.join(data, base["name"] + ".h5"), params, mts["t"], mts["com_ice"] + zb,
          mts["com_rock"] + zb, mts["dCOM_over_fin"], u, C, 18.0)
    p1 = dict(params, Ci=1.0)
    write(os.path.join(data, "syn_ice_t17.h5"), p1, np.array([0.0, 1.0]), np.array([0.05, 0.05]),
          np.array([0.0, 0.0]), np.array([0.0, 0.0]), u, np.ones_like(z), 0.5)
    shutil.rmtree(os.path.join(tmp, base["name"]))
    return data


SENSITIVITY = [("CS x2", {"CS": 0.52}), ("CD x1.5", {"CD": 0.1215}), ("A /2", {"A": 0.021}),
               ("A x2", {"A": 0.084}), ("f 0.55, kappa 0.8", {"frictionFactor": 0.55, "kappa": 0.8})]


def sensitivity(case, tmp, closure, nCells):
    """Final dCOM/dCOM_fin, t_seg and T of one DEM case for closure changes
    (one at a time, relative to the closure of the run)"""
    out = []
    for name, over in SENSITIVITY:
        c = dict(closure)
        c.update(over)
        m = run_model(case, tmp, c, nCells)
        r = compare(case, m)
        out.append({"variant": name, "dCOM": r.get("model_dCOM", float("nan")),
                    "t_seg": r.get("model_t_seg", float("nan")), "RMSLE": r.get("RMSLE", float("nan")),
                    "T": r.get("T", float("nan"))})
    return out


def queued_mixtures(path):
    """(name, R, C_i, theta, mu_ri) of the mixtures in a DEM queue file"""
    out = []
    for line in open(path):
        w = line.split("#")[0].split()
        if not w or not w[0].startswith("mix_"):
            continue
        opt = dict(zip(w[1::2], w[2::2]))
        out.append((w[0], float(opt.get("--R", 1)), float(opt["--Ci"]), float(opt["--theta"]),
                    float(opt.get("--mu_ri", 0.01))))
    return out


# (name, overrides): None = the closure of the run; a dict = the published
# closure with those entries; ("run", dict) = the closure of the run with them
VARIANTS = [("run closure", None), ("published", {}),
            ("f 0.5, kappa 0.6", {"frictionFactor": 0.5, "kappa": 0.6}),
            ("f 0.55, kappa 0.8", {"frictionFactor": 0.55, "kappa": 0.8}),
            ("run CD, f 0.2, kappa 0.9", ("run", {"frictionFactor": 0.2, "kappa": 0.9}))]


def predictions(queue, tmp, closure, nCells, Hd=20.0, dS=0.005, t_end_scaled=300.0, present=(),
                variants=VARIANTS):
    """Model predictions for the queued DEM mixtures not in the data yet (DEM
    layer Hd small diameters thick, run to t_end_scaled sqrt(H/g)), for the
    closure of the run and variants of the published closure"""
    rows = []
    H = Hd*dS
    for name, R, Ci, theta, mu_ri in queued_mixtures(queue):
        if name in present:
            continue
        case = {"name": name, "Ci": Ci, "R": R, "theta": theta, "mu_rr": 0.6, "mu_ii": 0.01,
                "mu_ri": mu_ri, "dS": dS, "rhoR": 2500.0, "rhoI": 1000.0, "g": 9.81, "H": H,
                "z_bed": 0.0, "ts": {"t": np.array([0.0, t_end_scaled*math.sqrt(H/9.81)])}}
        row = {"case": name, "R": R, "Ci": Ci, "theta": theta, "mu_ri": mu_ri, "variants": {}}
        for vname, over in variants:
            if over is None:
                c = dict(closure)
            elif isinstance(over, tuple):
                c = dict(closure, **over[1])
            else:
                c = dict(CLOSURE_DEFAULTS, **over)
            m = run_model(case, tmp, c, nCells)
            if not m["ok"]:
                row["variants"][vname] = {"ok": False, "message": m["message"]}
                continue
            tH = math.sqrt(H/9.81)
            ts = m["ts"]
            d = float(ts["dCOM_over_fin"][-1])
            u = m["prof"]["uOverSqrtGH"]
            row["variants"][vname] = {
                "ok": True, "dCOM": d,
                "t_seg": t_seg(ts["t"], ts["com_ice"], ts["com_rock"]) / tH,
                "u_surface": float(u[-1]),
                "u_half_over_surface": float(u[len(u)//2]/u[-1]) if u[-1] > 0 else float("nan")}
            shutil.rmtree(os.path.join(tmp, name), ignore_errors=True)
        rows.append(row)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--data", default=os.path.join(ROOT, "validation", "dem", "data"))
    ap.add_argument("--cases", default="*")
    ap.add_argument("--nCells", type=int, default=100)
    ap.add_argument("--scheme", choices=("upwind", "vanLeer"), default="upwind",
                    help="segregation flux scheme of segregatingColumn")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--ci", action="store_true")
    ap.add_argument("--noPredict", action="store_true",
                    help="skip the predictions for the queued DEM mixtures")
    ap.add_argument("--calibration", default=os.path.join(HERE, "calibration.json"),
                    help="closure fitted by calibrate (default: calibration.json beside this "
                         "script; the published closure when the file does not exist)")
    ap.add_argument("--published", action="store_true",
                    help="use the published closure, not the calibration")
    ap.add_argument("--staged", action="store_true",
                    help="use the staged calibration (stages 1 and 2), not the joint fit")
    args = ap.parse_args()
    global SCHEME
    SCHEME = args.scheme

    closure = dict(CLOSURE_DEFAULTS)
    roles, calibration, staged, loo = {}, None, None, {}
    if not args.ci and not args.published and os.path.isfile(args.calibration):
        calibration = json.load(open(args.calibration))
        if "joint" in calibration and not args.staged:
            # The joint fit over every DEM mixture; the staged calibration
            # and the leave-one-out predictions are extra columns
            closure.update(calibration["joint"]["closure"])
            roles = {n: "joint fit" for n in calibration["joint"]["cases"]}
            staged = dict(CLOSURE_DEFAULTS, **calibration["calibrated"])
            loo = {r["left_out"]: r for r in calibration["joint"]["loo"]}
        else:
            closure.update(calibration["calibrated"])
            roles = calibration.get("roles", {})
    for kv in args.set:
        k, v = kv.split("=")
        if k not in closure and k not in ("mobility", "beta", "densityFriction", "nRho"):
            sys.exit(f"--set: unknown closure coefficient {k} (valid: {', '.join(closure)})")
        closure[k] = v if k in ("mobility", "densityFriction") else float(v)

    t0 = time.time()
    tmp = tempfile.mkdtemp(prefix="segValidation.")
    try:
        data = synthetic_ci(args.out, tmp, closure, args.nCells) if args.ci else args.data
        rows, skipped, notChute, cases, models = [], [], [], [], []
        for path in sorted(glob.glob(os.path.join(data, "*.h5"))):
            name = os.path.splitext(os.path.basename(path))[0]
            if not fnmatch.fnmatch(name, args.cases):
                continue
            # segregating chutes only: the planar shear cells (templates/shear.in)
            # and the releases have no steady inclined layer to predict
            with h5py.File(path, "r") as f:
                template = str(attribute(f, "template", "chute.in"))
            if not template.endswith("chute.in"):
                notChute.append(name)
                continue
            case = segregation_case(path)
            if not (0 < case["Ci"] < 1):
                skipped.append(name)
                continue
            model = run_model(case, tmp, closure, args.nCells)
            res = compare(case, model)
            res["role"] = roles.get(name, "prediction" if calibration else "published closure")
            if calibration is not None:
                pub = compare(case, run_model({k: v for k, v in case.items() if k != "prof"}, tmp,
                                              dict(CLOSURE_DEFAULTS), args.nCells))
                res["published"] = {k: pub.get(k, float("nan"))
                                    for k in ("model_dCOM", "model_t_seg", "RMSLE", "T")}
            if staged is not None:
                st = compare(case, run_model({k: v for k, v in case.items() if k != "prof"}, tmp,
                                             staged, args.nCells))
                res["staged"] = {k: st.get(k, float("nan"))
                                 for k in ("model_dCOM", "model_t_seg", "RMSLE", "T")}
            if calibration is not None and calibration.get("variants") and staged is not None:
                res["variants"] = {}
                for vn, v in calibration["variants"].items():
                    vm = compare(case, run_model({k: x for k, x in case.items() if k != "prof"}, tmp,
                                                 dict(CLOSURE_DEFAULTS, **v["closure"]), args.nCells))
                    vl = {x["left_out"]: x for x in v["loo"]}.get(name, {})
                    res["variants"][vn] = {
                        "joint": {k: vm.get(k, float("nan")) for k in ("model_dCOM", "model_t_seg", "RMSLE", "T")},
                        "loo": {"model_dCOM": vl.get("dCOM"), "model_t_seg": vl.get("t_seg"),
                                "RMSLE": vl.get("RMSLE"), "T": vl.get("T"), "closure": vl.get("closure")}
                        if vl else {}}
                if calibration.get("joint5"):
                    pm = compare(case, run_model({k: x for k, x in case.items() if k != "prof"}, tmp,
                                                 dict(CLOSURE_DEFAULTS, **calibration["joint5"]["closure"]),
                                                 args.nCells))
                    res["pre"] = {k: pm.get(k, float("nan")) for k in ("model_dCOM", "model_t_seg", "RMSLE", "T")}
            if name in loo:
                lo = loo[name]
                res["loo"] = {"model_dCOM": lo["dCOM"], "model_t_seg": lo["t_seg"],
                              "RMSLE": lo["RMSLE"], "T": lo["T"], "closure": lo["closure"]}
            if not args.ci and staged is None:
                res["sensitivity"] = sensitivity(case, tmp, closure, args.nCells)
            rows.append(res)
            cases.append(case)
            models.append(model)
            print(f"{name}: dCOM/dCOM_fin DEM {f3(res['dem_dCOM'])} model {f3(res.get('model_dCOM', float('nan')))}; "
                  f"t_seg DEM {f0(res['dem_t_seg'])} model {f0(res.get('model_t_seg', float('nan')))}; "
                  f"RMSLE {f3(res.get('RMSLE', float('nan')))} T {f3(res.get('T', float('nan')))}")
        os.makedirs(os.path.join(args.out, "plots"), exist_ok=True)
        for case, model, res in zip(cases, models, rows):
            if res["ok"]:
                plot_case(case, model, res, os.path.join(args.out, "plots", case["name"] + ".png"))
        preds = None
        queue = os.path.join(ROOT, "validation", "dem", "queue", "reference.txt")
        if not args.ci and not args.noPredict and os.path.isfile(queue):
            preds = predictions(queue, tmp, closure, args.nCells,
                                present={os.path.splitext(os.path.basename(p))[0]
                                         for p in glob.glob(os.path.join(data, "*.h5"))},
                                variants=VARIANTS[:2] if staged is not None else VARIANTS)
        clean = [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]
        json.dump({"closure": closure,
                   "calibration": os.path.relpath(args.calibration, ROOT) if calibration else None,
                   "roles": roles, "nCells": args.nCells, "cases": clean, "skipped": skipped,
                   "predictions": preds},
                  open(os.path.join(args.out, "results.json"), "w"), indent=1, default=float)
        write_readme(os.path.join(args.out, "README.md"), args, rows, skipped, closure, time.time() - t0,
                     preds, calibration, staged, notChute)
        print(f"{len(rows)} mixture cases, {len(skipped)} skipped; wrote {args.out}/README.md")

        if args.ci:
            ok = (len(rows) == 1 and skipped == ["syn_ice_t17"] and rows[0]["ok"]
                  and abs(rows[0]["model_dCOM"] - rows[0]["dem_dCOM"]) < 1e-9
                  and abs(rows[0]["model_t_seg"] - rows[0]["dem_t_seg"]) < 1e-9
                  and rows[0]["RMSLE"] < 1e-6 and rows[0]["T"] < 1e-6 and rows[0]["layers"] >= 8
                  and os.path.isfile(os.path.join(args.out, "plots", rows[0]["case"] + ".png")))
            print("CI check:", "PASS" if ok else "FAIL")
            return 0 if ok else 1
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
