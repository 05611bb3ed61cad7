#!/usr/bin/python3
"""Continuum models against the DEM reference profiles.

For every DEM case in validation/dem/data: an ngfColumn case from the DEM's
own layer-wise C_i(z), theta, species and flowing thickness H; the local
and NGF models (and, for mixtures, the one-species concentration-weighted
local model of the older rock-ice models), each with two coefficient sets
(the paper's Table 1; our own single-phase mu(I) fits) and two pressure
models (phi = 0.6 as the paper; the DEM's measured phi(z)); u(z) against
the DEM by RMSLE and Theil's T over the flowing layers (Appendix B).
Also: the single-phase mu(I) fits against Table 1, the DEM contact fractions
against Eqs. 3-5, and a test of the base condition of the fluidity
(solve_bvp, validation/rockice/reference.py).

    validation/profiles/run            # everything; writes README.md, results.json, plots/
    validation/profiles/run --ci --out DIR   # reduced (no timing repeats, no
                                             # base-condition study), into DIR
    validation/profiles/run --no-chute2D   # without rockIceFoam's 2D chute (on by default)

Re-run after new DEM cases land: every case in validation/dem/data is picked up.
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time
import warnings

import numpy as np
from rockice import dem, metrics, modelcases, reference, study

HERE = os.path.dirname(os.path.abspath(__file__))

COLORS = {"local": "tab:blue", "NGF": "tab:red", "cw-local": "tab:green",
          "cw-local bulk": "tab:olive", "local chute2D": "tab:cyan", "NGF chute2D": "tab:purple"}
SETS = ("table1", "own")
SET_NAMES = {"table1": "Table 1", "own": "own DEM fits"}
PRESSURES = ("phi0.6", "phiDEM")


def fmt(x, f="%.3f"):
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f % x


def run_models(case, fits, tmp, repeats, proc_repeats, chute2D, ci=False):
    """All model runs of one DEM case; returns rows (dicts) with profiles.
    ci: the DEM-phi pressure and the bulk-C_i variant with Table 1 only."""
    rows = []
    models = ["local", "NGF"] + (["cw-local"] if case.species == "mixture" else [])
    for cset in SETS:
        laws, notes = dem.coefficient_set(case, cset, fits)
        pressures = PRESSURES if (cset == "table1" or not ci) else ("phi0.6",)
        variants = [(m, pr, "layers") for m in models for pr in pressures]
        if case.species == "mixture" and (cset == "table1" or not ci):
            variants.append(("cw-local", "phi0.6", "bulk"))
        for model, pressure, conc in variants:
            name = model + (" bulk" if conc == "bulk" else "")
            d = os.path.join(tmp, f"{case.name}_{cset}_{name.replace(' ', '_')}_{pressure}")
            modelcases.write_case(d, case, laws, model, pressure, N=400, mesh="surfaceGraded",
                          concentration=conc)
            r = modelcases.run_ngf(d, repeats=repeats, process_repeats=proc_repeats)
            row = {"case": case.name, "model": name, "set": cset, "pressure": pressure,
                   "status": r["status"], "message": r["message"], "notes": notes,
                   "solve_s": r.get("solve_s"), "process_s": r.get("process_s"),
                   "laws": laws, "solver": "ngfColumn N=400 surfaceGraded"}
            if r["status"] == "error":
                raise RuntimeError(f"ngfColumn failed on {d}:\n{r['message']}")
            if "profile" in r:
                pf = r["profile"]
                row["profile"] = pf
                row["u_surface"] = float(np.max(pf["uOverSqrtGH"]))
                if case.flowing:
                    up = metrics.slab_average(case, pf["z"], pf["u"])
                    row["u_pred"] = up
                    row.update(metrics.rmsle_theil(case.u_layers, up))
            rows.append(row)
        if chute2D:
            for model in ("local", "NGF"):
                res, why = modelcases.run_chute2D(case, laws, model, tmp)
                row = {"case": case.name, "model": f"{model} chute2D", "set": cset, "pressure": "phi0.6",
                       "notes": notes, "laws": laws, "solver": "rockIceFoam chute2D, 40 cells"}
                if res is None:
                    row.update(status="skipped", message=why)
                    rows.append(row)
                    break
                if res["status"] == "error":
                    raise RuntimeError(f"chute2D failed for {case.name}:\n{res['message']}")
                # rockIceFoam has no exact static state (a regularised
                # viscosity creeps): at rest when its top speed stays below
                # the DEM's criterion dem.U_STATIC
                us = float(np.max(res["profile"]["uOverSqrtGH"]))
                row.update(status="static" if us < dem.U_STATIC else res["status"],
                           message=res["message"], solve_s=None,
                           process_s=res["process_s"], profile=res["profile"],
                           steady_change=res["steady_change"], u_surface=us)
                if case.flowing:
                    up = metrics.slab_average(case, res["profile"]["z"], res["profile"]["u"])
                    row["u_pred"] = up
                    row.update(metrics.rmsle_theil(case.u_layers, up))
                rows.append(row)
    return rows


def base_condition_study(case, fits, tmp):
    """NGF with the three base conditions of the fluidity (ngfColumn,
    ngfColumnDict baseFluidity zero | local | zeroGradient, on the DEM's C_i
    table; own coefficients, phi = 0.6): does a wall condition restore the
    basal shear that G(0) = 0 removes? G(0) = 0 is also solved with solve_bvp
    (validation/rockice/reference.py, tol 1e-4, the paper's method) as an
    independent check of ngfColumn."""
    laws, _ = dem.coefficient_set(case, "own", fits)
    out = {}
    for base in ("zero", "local", "zeroGradient"):
        d = os.path.join(tmp, f"{case.name}_base_{base}")
        modelcases.write_case(d, case, laws, "NGF", "phi0.6", N=400, mesh="surfaceGraded", base=base)
        r = modelcases.run_ngf(d)
        if "profile" not in r:
            raise RuntimeError(f"ngfColumn baseFluidity {base} on {case.name}: {r['message']}")
        up = metrics.slab_average(case, r["profile"]["z"], r["profile"]["u"])
        m = metrics.rmsle_theil(case.u_layers, up)
        m.update(u_pred=up, basal_ratio=float(up[0]/case.u_layers[0]))
        out[base] = m
    kw = dict(theta_deg=case.theta, H=case.H, rock=(case.d_r, case.rho_r), ice=(case.d_i, case.rho_i),
              laws=laws, lam=modelcases.LAMBDA, phi=modelcases.PHI_PAPER, g=case.g)
    if case.species == "mixture":
        zt, ct = case.table("C_i")
        kw["table"] = (zt*case.H, ct)
    else:
        kw["Ci"] = case.Ci
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sol = reference.Column(base="zero", **kw).solve(1e-4, max_nodes=20000)
    zz = np.linspace(0, case.H, 2001)
    out["bvp_zero"] = metrics.rmsle_theil(case.u_layers, metrics.slab_average(case, zz, sol.sol(zz)[2]))
    out["bvp_zero"]["status"] = int(sol.status)
    return out


def pooled(rows, cases, model, cset, pressure, species):
    sel = [r for r in rows if r["model"] == model and r["set"] == cset and r["pressure"] == pressure
           and "u_pred" in r and species(cases[r["case"]])]
    if not sel:
        return None
    u = np.concatenate([cases[r["case"]].u_layers for r in sel])
    up = np.concatenate([r["u_pred"] for r in sel])
    m = metrics.rmsle_theil(u, up)
    m["cases"] = len(sel)
    m["max_T"] = max(r["T"] for r in sel)
    return m


def creeping(case, rows):
    """Layers below the yield of their own mixture law (tan theta <= mu1bar
    at the layer's C_i, the paper's creep criterion) and what each model
    predicts there."""
    out = {}
    for cset in SETS:
        r0 = [r for r in rows if r["case"] == case.name and r["set"] == cset and "u_pred" in r
              and r["pressure"] == "phi0.6"]
        if not r0:
            continue
        laws = r0[0]["laws"]
        C = case.p["C_i"][case.layers]
        mu1 = reference.mixture_law(*reference.contact_probs(C, case.d_r, case.d_i), laws)[0]
        creep = math.tan(math.radians(case.theta)) <= mu1
        if not creep.any():
            out[cset] = {"n": 0}
            continue
        u = case.u_layers[creep]
        o = {"n": int(creep.sum()), "zeta_max": float(case.zeta_layers[creep].max()),
             "u_dem_min": float(u.min()), "u_dem_max": float(u.max())}
        for r in r0:
            up = r["u_pred"][creep]
            with np.errstate(divide="ignore"):
                lr = np.log(np.maximum(up, metrics.U_FLOOR)/u)
            o[r["model"]] = {"zero_layers": int(np.sum(up <= 0)), "max_u": float(up.max()),
                             "RMSLE": float(np.sqrt(np.mean(lr**2))),
                             "geo_ratio": float(np.exp(np.mean(lr)))}
        out[cset] = o
    return out


def fit_sensitivity(cl, fits):
    """The own fits without the DEM cases that missed the steadiness test:
    NGF and local (phi = 0.6, N = 400) of every flowing case whose laws
    change, with the steady-only fits against the fits of every flowing
    case. Empty when every single-phase case is steady."""
    if not any(f.get("steady_only") for f in fits.values()):
        return {}
    alt = {mc: (f["steady_only"] or f) for mc, f in fits.items()}
    out = {}
    tmp = tempfile.mkdtemp(prefix="profiles.sens.")
    try:
        for c in cl:
            if not c.flowing:
                continue
            laws, _ = dem.coefficient_set(c, "own", fits)
            laws_s, _ = dem.coefficient_set(c, "own", alt)
            if laws_s == laws:
                continue
            o = {}
            for model in ("local", "NGF"):
                d = os.path.join(tmp, f"{c.name}_{model}")
                modelcases.write_case(d, c, laws_s, model, "phi0.6", N=400, mesh="surfaceGraded")
                r = modelcases.run_ngf(d)
                if "profile" not in r:
                    o[model] = {"status": r["status"]}
                    continue
                m = metrics.rmsle_theil(c.u_layers, metrics.slab_average(c, r["profile"]["z"], r["profile"]["u"]))
                m["status"] = r["status"]
                o[model] = m
            out[c.name] = o
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out


def flowing_range(cases, rows):
    """The flowing-range check of the continuum models: per DEM case its
    outcome (flowing or static: at rest below the flowing range) and that
    of every model run (ngfColumn: its own outcome, static when
    tan(theta) <= mu1bar everywhere; rockIceFoam: top speed below
    dem.U_STATIC sqrt(gH)), with the top speed of each. agree: the model
    flows exactly when the DEM does."""
    out = {}
    for name, c in cases.items():
        runs = []
        for r in rows:
            if r["case"] != name or r["status"] in ("skipped", "error"):
                continue
            flows = r["status"] in ("flowing", "noSteadyState")   # accelerating: not at rest
            runs.append({"model": r["model"], "set": r["set"], "pressure": r["pressure"],
                         "status": r["status"], "u_surface": r.get("u_surface", float("nan")),
                         "agree": flows == (not c.static)})
        mu1 = {}
        for cset in SETS:
            laws = next((r["laws"] for r in rows if r["case"] == name and r["set"] == cset), None)
            if laws is not None and c.species != "mixture":
                mu1[cset] = laws["rr" if c.species == "rock" else "ii"][0]
        out[name] = {"dem": "static" if c.static else "flowing", "u_surface_dem": c.u_surface,
                     "tan_theta": math.tan(math.radians(c.theta)), "mu1": mu1, "runs": runs,
                     "agree": all(x["agree"] for x in runs), "n_runs": len(runs),
                     "n_agree": sum(x["agree"] for x in runs)}
    return out


# ---------------------------------------------------------------- plots

def plot_case(case, rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 3, figsize=(12, 7.5), gridspec_kw={"width_ratios": [0.7, 1, 1]})
    zl, ul = case.zeta_layers, case.u_layers
    zt, ct = case.table("C_i")
    zp, pp = case.table("phi", positive=True)
    for i, cset in enumerate(SETS):
        a0, a1, a2 = axs[i]
        a0.plot(ct, zt, "s-", color="tab:cyan", ms=4, label="C_i (DEM)")
        a0.plot(pp, zp, "^-", color="0.4", ms=4, label="phi (DEM)")
        a0.axvline(modelcases.PHI_PAPER, color="0.6", ls=":", lw=1)
        a0.set_xlim(-0.02, 1.02)
        a0.set_ylim(0, 1.05)
        a0.set_xlabel("C_i, phi")
        a0.set_ylabel("z / H")
        a0.legend(fontsize=7, loc="lower right")
        nts = next((r["notes"] for r in rows if r["case"] == case.name and r["set"] == cset and r.get("notes")), [])
        fb = sorted({n.split(":")[0] for n in nts})
        a0.set_title(SET_NAMES[cset] + (f" (Table 1 for {', '.join(fb)})" if fb else ""), fontsize=9)
        for ax in (a1, a2):
            if case.flowing:
                ax.plot(ul, zl, "o", mfc="none", mec="k", ms=6, label="DEM", zorder=5)
            for r in rows:
                if r["set"] != cset or "profile" not in r or r["case"] != case.name:
                    continue
                if r["model"] not in COLORS:
                    continue
                ls = ("--" if "chute2D" in r["model"] else "-") if r["pressure"] == "phi0.6" else ":"
                if r["model"].startswith("cw") and r["pressure"] != "phi0.6":
                    continue
                pf = r["profile"]
                lab = f"{r['model']}" + ("" if r["pressure"] == "phi0.6" else " (phi DEM)")
                if "T" in r:
                    lab += f"  T={r['T']:.3f}"
                u = pf["uOverSqrtGH"]
                if ax is a2:
                    u = np.where(u > 0, u, np.nan)
                ax.plot(u, pf["zOverH"], ls, color=COLORS[r["model"]], lw=1.4, label=lab)
            ax.set_ylim(0, 1.05)
            ax.set_xlabel("u / sqrt(gH)")
        a2.set_xscale("log")
        top = max([np.nanmax(ul)] if case.flowing else [1e-3])
        a2.set_xlim(max(1e-5, min(ul.min() if case.flowing else 1e-5, top)/3), top*2)
        a1.legend(fontsize=6.5, loc="upper left")
    fig.suptitle(f"{case.name}: {case.describe()}, H = {case.H*1e3:.1f} mm "
                 f"({case.H/case.dS:.1f} d_S); ngfColumn N = 400", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_scatter(cases, rows, cset, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    models = ["local", "NGF"] + (["cw-local"] if any(c.species == "mixture" for c in cases.values()) else [])
    models += [m for m in ("NGF chute2D",) if any(r["model"] == m and "u_pred" in r for r in rows)]
    fig, axs = plt.subplots(1, len(models), figsize=(4.4*len(models), 4.3))
    markers = "osD^v<>ph*XP"
    lo = 1e-5
    for ax, model in zip(np.atleast_1d(axs), models):
        for k, (name, c) in enumerate(sorted(cases.items())):
            r = [r for r in rows if r["case"] == name and r["model"] == model and r["set"] == cset
                 and r["pressure"] == "phi0.6" and "u_pred" in r]
            if not r:
                continue
            up = np.maximum(r[0]["u_pred"], lo)
            ax.plot(c.u_layers, up, markers[k % len(markers)], mfc="none", ms=5, label=name,
                    color=plt.cm.tab10(k % 10))
        ax.plot([lo, 10], [lo, 10], "k--", lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(lo, 3)
        ax.set_ylim(lo, 3)
        ax.set_xlabel("u / sqrt(gH), DEM")
        ax.set_ylabel("u / sqrt(gH), model")
        m = pooled(rows, cases, model, cset, "phi0.6", lambda c: True)
        t = f"{model}" + (f": RMSLE {m['RMSLE']:.3f}, T {m['T']:.3f}" if m else "")
        ax.set_title(t, fontsize=9)
        ax.legend(fontsize=6, loc="upper left")
    fig.suptitle(f"Predicted against measured speed, all flowing layers of all cases "
                 f"({SET_NAMES[cset]}, phi = 0.6; zero predictions drawn at {lo:g})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_pressure(cases, rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fl = [c for c in cases.values() if c.flowing]
    if not fl:
        return False
    n = len(fl)
    nc = min(n, 4)
    nr = (n + nc - 1)//nc
    fig, axs = plt.subplots(nr, nc, figsize=(3.3*nc, 3.2*nr), squeeze=False)
    for ax, c in zip(axs.flat, fl):
        m = c.inside & np.isfinite(c.p["P"])
        ax.plot(c.p["P"][m], c.zeta[m], "o", mfc="none", mec="k", label="DEM P = s_zz")
        for pr, ls in (("phi0.6", "-"), ("phiDEM", ":")):
            r = [r for r in rows if r["case"] == c.name and r["model"] == "NGF" and r["set"] == "own"
                 and r["pressure"] == pr and "profile" in r]
            if r:
                ax.plot(r[0]["profile"]["P"], r[0]["profile"]["zOverH"], ls, color="tab:red",
                        label="model, " + ("phi = 0.6" if pr == "phi0.6" else "DEM phi(z)"))
        ax.set_title(c.name, fontsize=9)
        ax.set_xlabel("P [Pa]")
        ax.set_ylabel("z / H")
        ax.set_ylim(0, 1.05)
        ax.legend(fontsize=6)
    for ax in list(axs.flat)[n:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def plot_rheology(cases, fits, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4.3))
    Ig = np.logspace(-3, 0.3, 200)
    for mc, col in ((0.6, "k"), (0.01, "tab:blue")):
        f = fits[mc]
        sp = f["species"]
        for c in cases.values():
            if c.name in f["cases"]:
                ax.plot(c.p["I"][c.bulk], c.p["mu"][c.bulk], "x", color=col, ms=5)
                ax.axhline(math.tan(math.radians(c.theta)), color=col, lw=0.5, ls=":")
        ax.plot(Ig, reference.muI(Ig, *f["table1"]), "--", color=col, lw=1,
                label=f"{sp}: Table 1 (mu_con {mc:g})")
        if f["fitted"]:
            ax.plot(Ig, reference.muI(Ig, *f["law"]), "-", color=col, lw=1.5, label=f"{sp}: DEM fit")
        ax.plot([], [], "x", color=col, label=f"{sp} DEM bulk layers ({len(f['cases'])} cases)")
    ax.set_xscale("log")
    ax.set_xlabel("I")
    ax.set_ylabel("mu = tau / P")
    ax.set_title("Single-phase mu(I): DEM (dotted: tan theta) against Table 1", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def contact_fractions(cases):
    out = {}
    for c in cases.values():
        if c.species != "mixture" or "f_rr" not in c.p:
            continue
        m = c.inside & np.isfinite(c.p["C_i"]) & np.isfinite(c.p["f_rr"])
        if not m.any():
            continue
        q = reference.contact_probs(c.p["C_i"][m], c.d_r, c.d_i)
        out[c.name] = {k: {"rms": float(np.sqrt(np.mean((c.p[k][m] - qq)**2))),
                           "mean_diff": float(np.mean(c.p[k][m] - qq))}
                       for k, qq in zip(("f_rr", "f_ii", "f_ri"), q)}
        out[c.name]["n"] = int(m.sum())
    return out


def plot_contacts(cases, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    mix = [c for c in cases.values() if c.species == "mixture" and "f_rr" in c.p]
    if not mix:
        return False
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.8))
    Cg = np.linspace(0, 1, 201)
    Rs = sorted({c.R for c in mix})
    cm = {R: plt.cm.viridis(k/max(1, len(Rs) - 1)) for k, R in enumerate(Rs)}
    for c in mix:
        m = c.inside & np.isfinite(c.p["C_i"]) & np.isfinite(c.p["f_rr"])
        for ax, k in zip(axs, ("f_rr", "f_ii", "f_ri")):
            ax.plot(c.p["C_i"][m], c.p[k][m], "o", ms=4, mfc="none", color=cm[c.R], label=c.name)
    for R in Rs:
        dr = 0.005*max(R, 1)
        q = reference.contact_probs(Cg, dr, dr/R)
        for ax, qq in zip(axs, q):
            ax.plot(Cg, qq, "-", color=cm[R], lw=1.2, label=f"Eqs. 3-5, R = {R:g}")
    for ax, k in zip(axs, ("p_rr", "p_ii", "p_ri")):
        ax.set_xlabel("C_i (layer)")
        ax.set_ylabel(k + " (DEM: fraction of contacts)")
    axs[0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


# ---------------------------------------------------------------- README

def write_readme(path, args, cases, rows, fits, pools, creep, basal, contacts, mach, plots, t_total,
                 frange, sens):
    L = []
    w = L.append
    w("# validation/profiles: continuum models against the DEM reference profiles")
    w("")
    w("Generated by `validation/profiles/run` (`profiles.py`; do not edit by hand): "
      "every number and plot below comes from the DEM cases in `validation/dem/data/` "
      f"({len(cases)} now) and ngfColumn. Re-run the same command after new DEM cases land.")
    w("")
    w("```\nvalidation/profiles/run               # full study (this file, results.json, plots/)\n"
      "validation/profiles/run --ci --out D  # reduced check into folder D (ctest: validationProfilesTest)\n"
      "validation/profiles/run --no-chute2D  # without rockIceFoam's chute2D (about 10 s per run)\n```")
    w("")
    w(f"Machine: {mach['cpu']}, {mach['cores']} cores, load average {mach['loadavg']:.2f} at start "
      "(one core runs the DEM queue). Times: ngfColumn's in-process solve (median of "
      f"{args.repeats} solves, `-benchmark`) and the whole process (median of {args.proc_repeats} runs, "
      f"OpenFOAM start-up included). Study wall time {t_total:.0f} s.")
    w("")
    w("## Method")
    w("")
    w("- Each DEM case gives an ngfColumn case: its theta; H = z_surface - z_bed of the DEM (where the "
      "flowing solid fraction crosses half its peak); d_r = d_S max(R, 1), d_i = d_r/R, rho 2500/1000; "
      "C_i(z) = the DEM's slab values as a table in z/H (slab centres, linear between them); "
      "N = 400 cells, surface-graded mesh, lithostatic pressure.")
    w("- Models: `local` = contact-probability local mu(I) (Eqs. 1-5); `NGF` = the same with the "
      "non-local fluidity (Eqs. 6-9, lambda = 0.4, G(0) = 0, G'(H) = 0); `cw-local` = one species "
      "whose coefficients are concentration-weighted, mu1 = C_i mu1_i + C_r mu1_r (likewise mu2, I0), "
      "local (the older rock-ice models' approach; granularProperties `mixture concentrationWeighted`), with "
      "the DEM's layer C_i(z), and `cw-local bulk` with the case's mean C_i throughout.")
    w("- rockIceFoam: `local chute2D`, `NGF chute2D` = the same scene (granularProperties, theta, H, the "
      "DEM's C_i(z) as cell values) in rockIceFoam's periodic 2D chute (tutorials/chute2D/segregated as the "
      "template: 40 cells across the layer, 20 % air above, no-slip base, from rest to 30 s), u sampled "
      "at the end (`rockice.modelcases.run_chute2D`); its time is rockIceFoam's wall time. The local "
      "model runs as the local tutorials do (chute2D rock, wellMixed): `faceViscosity faceRheology` "
      "and `PIMPLE { consistent yes; }`; NGF as the segregated tutorial (harmonic face viscosity, "
      "interFoam's pressure coupling).")
    w("- Pressure: `phi0.6` = P = 0.6 g cos(theta) int rho (the paper); `phiDEM` = P = g cos(theta) "
      "int phi(z) rho with the DEM's measured slab phi(z) (ngfColumnDict `solidFraction`).")
    w("- Coefficient sets: `table1` = Table 1 (gravity-driven) by contact friction; `own` = our fits "
      "of the pure rock and pure ice DEM cases (mu = tau/P against I per bulk layer, basal and surface "
      "slabs excluded, scipy curve_fit), used for every contact law of that friction; Table 1 where "
      "our set has no single-phase case of a friction (mu_ri 0.05, 0.1) or too few angles (below).")
    w(f"- Errors over the flowing layers j (slab centre inside the layer, DEM u > 0, creeping layers "
      "included), model speed averaged over each slab: RMSLE (Eq. B1, natural log) and Theil's T "
      f"(Eq. B2), u in sqrt(gH). A model speed of exactly 0 enters RMSLE as {metrics.U_FLOOR:g} sqrt(gH) "
      "(column `zero`: how many layers). Pooled rows put all layers of the cases together (Fig. 6j).")
    w("")
    w("## Coefficient sets")
    w("")
    w("| contact friction | from | cases (angles) | layers | mu1 | mu2 | I0 | Table 1 mu1 / mu2 / I0 |")
    w("|---|---|---|---|---|---|---|---|")
    def fit_row(mc, f, label):
        e = f["stderr"]
        law = " | ".join(f"{v:.3f}" + (f" ± {s:.3f}" if math.isfinite(s) else "")
                         for v, s in zip(f["law"], e))
        cs = ", ".join(n + (" (DEM not steady)" if n in f.get("unsteady", []) else "") for n in f["cases"])
        w(f"| {mc:g} ({f['species']}){label} | {f['mode']} | {cs or '-'} "
          f"({', '.join('%g' % a for a in f['angles']) or '-'}) | {f['n_layers']} | {law} | "
          f"{' / '.join('%.3f' % v for v in f['table1'])} |")
    for mc, f in sorted(fits.items(), reverse=True):
        fit_row(mc, f, "")
    for mc, f in sorted(fits.items(), reverse=True):
        if f.get("steady_only"):
            fit_row(mc, f["steady_only"], ", steady cases only (sensitivity; not used)")
    w("")
    w("The fits use every flowing single-phase case of the set, also one that ran to its end time "
      "without meeting the DEM's steadiness test (its bulk mu = tau/P still balances tan(theta), see the "
      "rheology check below); the `steady cases only` row is the same fit without them. Static cases "
      "(below the flowing range) have no shear rate and are not in the fits; they are the flowing-range "
      "check below.")
    w("")
    if sens:
        w("Sensitivity: T against the DEM (phi = 0.6) with the `own` fits of every flowing case (the "
          "study's) and with the steady cases only, per case whose laws differ:")
        w("")
        w("| case | T local, all flowing | T local, steady only | T NGF, all flowing | T NGF, steady only |")
        w("|---|---|---|---|---|")
        for name, o in sens.items():
            get = lambda m: next((r for r in rows if r["case"] == name and r["model"] == m and r["set"] == "own"
                                  and r["pressure"] == "phi0.6" and "T" in r), None)
            lo, ng = get("local"), get("NGF")
            w(f"| {name} | {fmt(lo['T'] if lo else None)} | {fmt(o['local'].get('T'))} | "
              f"{fmt(ng['T'] if ng else None)} | {fmt(o['NGF'].get('T'))} |")
        mixs = [n for n in sens if cases[n].species == "mixture"]
        if mixs:
            ta = [r for r in rows if r["case"] in mixs and r["model"] == "NGF" and r["set"] == "own"
                  and r["pressure"] == "phi0.6" and "u_pred" in r]
            w("")
            w(f"Worst mixture T, NGF: {max(r['T'] for r in ta):.3f} (all flowing) against "
              f"{max(sens[n]['NGF'].get('T', float('nan')) for n in mixs):.3f} (steady only).")
        w("")
    w("## Per case")
    w("")
    w("| case | DEM | model | coefficients | pressure | outcome | layers | zero | RMSLE | T | "
      "solve [us] | process [ms] |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        c = cases[r["case"]]
        dem_case = c.describe() + ("; DEM static" if c.static else "") + ("" if c.steady else "; DEM not steady")
        out = r["status"]
        if r["status"] == "noSteadyState":
            out = "no steady state"
        w(f"| {r['case']} | {dem_case} | {r['model']} | {r['set']} | {r['pressure']} | {out} | "
          f"{r.get('n', '-')} | {r.get('n_zero', '-')} | {fmt(r.get('RMSLE'))} | {fmt(r.get('T'))} | "
          f"{fmt(r.get('solve_s', float('nan'))*1e6 if r.get('solve_s') else None, '%.0f')} | "
          f"{fmt(r.get('process_s', float('nan'))*1e3 if r.get('process_s') else None, '%.0f')} |")
    notes = sorted({n for r in rows for n in r.get("notes", [])})
    if notes:
        w("")
        w("Fallbacks in the `own` set: " + "; ".join(notes) + ".")
    skipped = sorted({r["message"] for r in rows if r["status"] == "skipped"})
    for s in skipped:
        w("")
        w(f"rockIceFoam: {s}.")
    w("")
    w("## Over all cases (pooled layers)")
    w("")
    w("| group | model | coefficients | pressure | cases | layers | RMSLE | T | worst case T |")
    w("|---|---|---|---|---|---|---|---|---|")
    for (grp, model, cset, pr), m in pools.items():
        if m:
            w(f"| {grp} | {model} | {cset} | {pr} | {m['cases']} | {m['n']} | {fmt(m['RMSLE'])} | "
              f"{fmt(m['T'])} | {fmt(m['max_T'])} |")
    mixp = [m for (g, mo, cs, pr), m in pools.items() if g == "mixtures" and mo == "NGF" and m]
    w("")
    if not mixp:
        w("Target (T <= 0.1 over all mixture cases for NGF with DEM C_i(z)): **not testable "
          "yet: no mixture case in the DEM data**.")
    else:
        best = min(mixp, key=lambda m: m["max_T"])
        nq = len([n for n in dem.queued_cases() if n.startswith("mix")])
        unsteady = [n for n, c in cases.items() if c.species == "mixture" and not c.steady]
        w(f"Target (T <= 0.1 over all mixture cases, NGF with DEM C_i(z)): best worst-case "
          f"T = {best['max_T']:.3f} over the {best['cases']} mixture case(s) in so far (of {nq} queued): "
          + ("**met so far**" if best["max_T"] <= 0.1 else "**not met** (gap measured above)")
          + (f"; DEM not steady by its criterion: {', '.join(unsteady)}" if unsteady else "") + ".")
    w("")
    w("## Flowing range: does the model flow where the DEM does?")
    w("")
    w("Every DEM case against every model run (ngfColumn: its own outcome, `static` when "
      "tan(theta) <= mu1bar in every node, the zero profile; rockIceFoam chute2D: `static` when its top "
      f"speed stays below {dem.U_STATIC:g} sqrt(gH), the DEM's criterion, after 30 s from rest). A DEM case "
      f"is `static` (does not flow) when its surface speed u_s stays below {dem.U_STATIC:g} sqrt(gH) (the DEM "
      "study's criterion, validation/dem/analyse.py): below the flowing range, the flowing-range checks of "
      "the DEM queue, started from rest; such a layer may still creep intermittently (u_s in the table). "
      "Cells: outcome of each contact-probability model at phi = 0.6, `flows` or `static`, with the top "
      "speed u_s/sqrt(gH); a mismatch with the DEM is in bold. The counts include every run (also DEM "
      "phi(z) and the concentration-weighted models), in results.json `flowing_range`.")
    w("")
    combos = []      # columns: the contact-probability models at phi = 0.6 (the counts: every run)
    for r in rows:
        k = (r["model"], r["set"], r["pressure"])
        if (k not in combos and r["status"] not in ("skipped", "error") and r["pressure"] == "phi0.6"
                and not r["model"].startswith("cw")):
            combos.append(k)
    combos.sort(key=lambda k: (k[1] != "table1", "chute2D" in k[0], k[0]))
    st = [n for n, d in frange.items() if d["dem"] == "static"]
    tot = sum(d["n_runs"] for d in frange.values())
    ok = sum(d["n_agree"] for d in frange.values())
    w(f"Static DEM cases: {', '.join(st) if st else 'none in the data yet'}. Runs whose outcome matches the "
      f"DEM's: {ok} of {tot}" + (f"; on the static cases: {sum(frange[n]['n_agree'] for n in st)} of "
                                  f"{sum(frange[n]['n_runs'] for n in st)}" if st else "") + ".")
    w("")
    w("| case | DEM | DEM u_s/sqrt(gH) | tan theta | mu1 Table 1 / own | "
      + " | ".join(f"{m}, {cs}" for m, cs, pr in combos) + " |")
    w("|---|---|---|---|---|" + "---|"*len(combos))
    for name, d in frange.items():
        cells = []
        for k in combos:
            x = next((x for x in d["runs"] if (x["model"], x["set"], x["pressure"]) == k), None)
            if x is None:
                cells.append("-")
                continue
            o = ("flows" if x["status"] == "flowing" else x["status"]) + f" {x['u_surface']:.2g}"
            cells.append(o if x["agree"] else f"**{o}**")
        mu1 = " / ".join(f"{d['mu1'][cs]:.3f}" for cs in SETS if cs in d["mu1"]) or "(mixture)"
        w(f"| {name} | {d['dem']} | {d['u_surface_dem']:.3g} | {d['tan_theta']:.3f} | {mu1} | "
          + " | ".join(cells) + " |")
    w("")
    bad = [(n, x) for n, d in frange.items() for x in d["runs"] if not x["agree"]]
    w("Runs whose outcome differs from the DEM's: " + ("none." if not bad else "; ".join(
        f"{n} {x['model']} {x['set']} {x['pressure']}: {x['status']} (u_s {x['u_surface']:.2g} sqrt(gH))"
        for n, x in bad) + "."))
    w("")
    w("## Creeping layers: where the local model fails")
    w("")
    w("Layers whose tan(theta) <= mu1bar of their own C_i (the paper's creep criterion, Fig. 6a), "
      "per mixture case and coefficient set; phi = 0.6. `zero` = layers where the model speed is "
      "exactly 0; ratio = geometric mean of u_model/u_DEM there.")
    w("")
    w("| case | coefficients | creeping layers | top z/H | DEM u/sqrt(gH) there | local: zero, ratio | "
      "NGF: zero, ratio, RMSLE there | cw-local: zero, ratio |")
    w("|---|---|---|---|---|---|---|---|")
    anyc = False
    for name, d in creep.items():
        for cset, o in d.items():
            if not o.get("n"):
                continue
            anyc = True
            cell = lambda k, extra=False: (f"{o[k]['zero_layers']}, {o[k]['geo_ratio']:.2g}"
                                           + (f", {o[k]['RMSLE']:.2f}" if extra else "")) if k in o else "-"
            w(f"| {name} | {cset} | {o['n']} | {o['zeta_max']:.2f} | {o['u_dem_min']:.2g} - "
              f"{o['u_dem_max']:.2g} | {cell('local')} | {cell('NGF', True)} | {cell('cw-local')} |")
    if not anyc:
        w("| (none yet: no DEM case has layers below their yield) | | | | | | | |")
    w("")
    w("## Fast flows: NGF against local, and the base condition of G")
    w("")
    w("Per flowing case (own coefficients, phi = 0.6): T of local and NGF, the ratio u_model/u_DEM in "
      "the lowest flowing layer, and NGF under the three base conditions of ngfColumn "
      "(ngfColumnDict `baseFluidity`; in rockIceFoam the base patch of 0/G): G(0) = 0 (`zero`, the "
      "paper's), G(0) = G_loc(0) (`local`: the local fluidity at the wall) and G'(0) = 0 "
      "(`zeroGradient`: no fluidity flux through the wall). `bvp` = G(0) = 0 solved independently "
      "with scipy's solve_bvp (validation/rockice/reference.py, tol 1e-4), the paper's method.")
    w("")
    w("| case | T local | T NGF | basal ratio local | basal ratio NGF | T G(0)=0 (bvp) | "
      "T G(0)=G_loc | T G'(0)=0 | basal ratio G(0)=G_loc / G'(0)=0 |")
    w("|---|---|---|---|---|---|---|---|---|")
    for name, b in basal.items():
        rl = [r for r in rows if r["case"] == name and r["set"] == "own" and r["pressure"] == "phi0.6"
              and "u_pred" in r]
        get = lambda m: next((r for r in rl if r["model"] == m), None)
        lo, ng = get("local"), get("NGF")
        ul = cases[name].u_layers[0]
        if b is None:
            bz = bl = bg = {"T": float("nan"), "basal_ratio": float("nan")}
        else:
            bz, bl, bg = b["bvp_zero"], b["local"], b["zeroGradient"]
        w(f"| {name} | {fmt(lo['T'] if lo else None)} | {fmt(ng['T'] if ng else None)} | "
          f"{fmt(lo['u_pred'][0]/ul if lo else None, '%.2f')} | {fmt(ng['u_pred'][0]/ul if ng else None, '%.2f')} | "
          f"{fmt(bz['T'])} | {fmt(bl['T'])} | {fmt(bg['T'])} | "
          f"{fmt(bl['basal_ratio'], '%.2f')} / {fmt(bg['basal_ratio'], '%.2f')} |")
    if not basal:
        w("| (not run: --ci) | | | | | | | | |")
    w("")
    w("## Pressure model: phi = 0.6 against the DEM's phi(z)")
    w("")
    w("`P_DEM / weight`: the DEM's P = s_zz against the weight of the DEM's own solids above each slab "
      "centre, g cos(theta) sum phi rho dz (1 in a steady uniform layer; a check of the DEM data).")
    w("")
    w("| case | DEM phi (core) | DEM mu = tau/P (core) | tan theta | P_DEM / weight (core) | "
      "rms (P_model - P_DEM)/P_DEM, phi 0.6 | same, DEM phi(z) | T NGF own phi 0.6 | T NGF own DEM phi |")
    w("|---|---|---|---|---|---|---|---|---|")
    for c in cases.values():
        if not c.flowing:
            continue
        d = {}
        for pr in PRESSURES:
            r = next((r for r in rows if r["case"] == c.name and r["model"] == "NGF" and r["set"] == "own"
                      and r["pressure"] == pr and "profile" in r), None)
            if r is None:
                d[pr] = (float("nan"), float("nan"))
                continue
            m = c.core & np.isfinite(c.p["P"]) & (c.p["P"] > 0)
            Pm = np.interp(c.zeta[m], r["profile"]["zOverH"], r["profile"]["P"])
            Pd = c.p["P"][m]
            d[pr] = (float(np.sqrt(np.mean(((Pm - Pd)/Pd)**2))), r.get("T", float("nan")))
        wgt = np.nan_to_num(c.p["phi"]*c.p["rho"])*c.g*math.cos(math.radians(c.theta))*c.h
        above = np.cumsum(wgt[::-1])[::-1] - 0.5*wgt
        mm = c.core & np.isfinite(c.p["P"]) & (above > 0)
        ratio = float(np.mean(c.p["P"][mm]/above[mm])) if mm.any() else float("nan")
        w(f"| {c.name} | {c.core_mean('phi'):.3f} | {c.core_mean('mu'):.3f} | "
          f"{math.tan(math.radians(c.theta)):.3f} | {fmt(ratio)} | {fmt(d['phi0.6'][0])} | {fmt(d['phiDEM'][0])} | "
          f"{fmt(d['phi0.6'][1])} | {fmt(d['phiDEM'][1])} |")
    w("")
    w("## Single-phase rheology check")
    w("")
    w("mu(I) of the pure DEM cases (bulk layers) against Table 1: see the coefficient table above and "
      "`plots/muI_single_phase.png`. Per case: the bulk mean of I against Table 1's I at "
      "mu = tan(theta), and the bulk mean of mu = tau/P against tan(theta) (momentum balance).")
    w("")
    w("| case | theta | DEM I (core) | Table 1 I(tan theta) | own-fit I(tan theta) | DEM mu (core) | tan theta |")
    w("|---|---|---|---|---|---|---|")
    for c in cases.values():
        if c.species == "mixture" or not c.flowing:
            continue
        mc = c.mu_con["rr" if c.species == "rock" else "ii"]
        f = fits.get(mc)
        mu = math.tan(math.radians(c.theta))
        inv = lambda law: reference.inertial_number(mu, *law) if law[0] < mu < law[1] else float("nan")
        w(f"| {c.name} | {c.theta:g} | {c.core_mean('I'):.3f} | {inv(reference.TABLE1[mc]):.3f} | "
          f"{fmt(inv(f['law']) if f and f['fitted'] else None)} | {c.core_mean('mu'):.3f} | {mu:.3f} |")
    w("")
    w("Contact fractions measured in DEM (fraction of rock-rock, ice-ice, rock-ice contacts per slab) "
      "against Eqs. 3-5 at the slab's C_i (`plots/contact_fractions.png`):")
    w("")
    if contacts:
        w("| case | layers | rms f_rr - p_rr | rms f_ii - p_ii | rms f_ri - p_ri | mean f_ri - p_ri |")
        w("|---|---|---|---|---|---|")
        for name, o in contacts.items():
            w(f"| {name} | {o['n']} | {o['f_rr']['rms']:.3f} | {o['f_ii']['rms']:.3f} | "
              f"{o['f_ri']['rms']:.3f} | {o['f_ri']['mean_diff']:+.3f} |")
    else:
        w("(no mixture case in the DEM data yet)")
    w("")
    w("## Not there yet")
    w("")
    have = set(cases)
    missing = [n for n in dem.queued_cases() if n not in have]
    if missing:
        w("DEM cases queued in `validation/dem/queue/reference.txt` but not in `validation/dem/data/` yet: "
          + ", ".join(f"`{n}`" for n in missing) + ". Re-run `validation/profiles/run` when they land.")
    else:
        w("Every queued DEM case is in.")
    ok, why = modelcases.chute2D_available()
    w("")
    if not ok:
        w(f"rockIceFoam chute2D: {why}; `validation/profiles/run` includes it once it is there.")
    elif not args.chute2D:
        w("rockIceFoam chute2D: available, not run here (--ci or --no-chute2D).")
    else:
        w("rockIceFoam chute2D: run for every case (rows `local chute2D`, `NGF chute2D`).")
    w("")
    w("## Plots")
    w("")
    for p in plots:
        w(f"- `{p}`")
    w("")
    open(path, "w").write("\n".join(L) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ci", action="store_true",
                    help="reduced: no timing repeats, no base-condition study, DEM phi(z) with Table 1 only")
    ap.add_argument("--out", default=HERE, help="output folder (default: validation/profiles)")
    ap.add_argument("--data", default=dem.DEM_DATA, help="DEM data folder")
    ap.add_argument("--cases", default="*", help="case names: comma-separated globs")
    ap.add_argument("--repeats", type=int, default=None, help="in-process solve repeats (default 200; ci 1)")
    ap.add_argument("--proc-repeats", type=int, default=None, help="whole-process repeats (default 3; ci 0)")
    ap.add_argument("--chute2D", action="store_true", default=None,
                    help="also rockIceFoam's chute2D, 40 cells (default: on, off with --ci)")
    ap.add_argument("--no-chute2D", dest="chute2D", action="store_false")
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args()
    if args.repeats is None:
        args.repeats = 1 if args.ci else 200
    if args.proc_repeats is None:
        args.proc_repeats = 0 if args.ci else 3
    if args.chute2D is None:
        args.chute2D = not args.ci
    t_start = time.perf_counter()
    mach = study.machine()
    cl = dem.load_cases(args.data, args.cases)
    if not cl:
        sys.exit(f"no DEM cases in {args.data}")
    cases = {c.name: c for c in cl}
    allcases = dem.load_cases(args.data)       # fits use every pure case
    fits = dem.own_fits(allcases)
    os.makedirs(args.out, exist_ok=True)
    plotdir = os.path.join(args.out, "plots")
    os.makedirs(plotdir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="profiles.")
    rows = []
    try:
        for c in cl:
            print(f"{c.name}: {c.describe()}" + (" (DEM static)" if c.static else ""), flush=True)
            rr = run_models(c, fits, tmp, args.repeats, args.proc_repeats, args.chute2D, args.ci)
            for r in rr:
                if "T" in r:
                    print(f"    {r['model']:14s} {r['set']:6s} {r['pressure']:6s} T {r['T']:.3f} "
                          f"RMSLE {r['RMSLE']:.3f}", flush=True)
                else:
                    print(f"    {r['model']:14s} {r['set']:6s} {r['pressure']:6s} {r['status']}", flush=True)
            rows += rr
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    groups = {"mixtures": lambda c: c.species == "mixture", "pure": lambda c: c.species != "mixture",
              "all": lambda c: True}
    pools = {}
    for g, f in groups.items():
        for model in ("local", "NGF", "cw-local", "cw-local bulk", "local chute2D", "NGF chute2D"):
            for cset in SETS:
                for pr in PRESSURES:
                    pools[(g, model, cset, pr)] = pooled(rows, cases, model, cset, pr, f)
    creep = {c.name: creeping(c, rows) for c in cl if c.species == "mixture" and c.flowing}
    basal = {}
    if not args.ci:
        tmp = tempfile.mkdtemp(prefix="profiles.base.")
        try:
            for c in cl:
                if c.flowing:
                    try:
                        basal[c.name] = base_condition_study(c, fits, tmp)
                        b = basal[c.name]
                        print(f"    base condition {c.name}: T zero {b['zero']['T']:.3f} (bvp "
                              f"{b['bvp_zero']['T']:.3f}) local {b['local']['T']:.3f} zeroGradient "
                              f"{b['zeroGradient']['T']:.3f}", flush=True)
                    except Exception as e:  # a solve_bvp failure is a result, not a crash
                        print(f"    base-condition study failed on {c.name}: {e}")
                        basal[c.name] = None
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    contacts = contact_fractions(cases)
    sens = fit_sensitivity(cl, fits)

    plots = []
    if not args.no_plots:
        for c in cl:
            p = os.path.join(plotdir, f"profile_{c.name}.png")
            plot_case(c, rows, p)
            plots.append(p)
        if any(c.flowing for c in cl):
            for cset in SETS:
                p = os.path.join(plotdir, f"scatter_{cset}.png")
                plot_scatter(cases, rows, cset, p)
                plots.append(p)
        p = os.path.join(plotdir, "pressure.png")
        if plot_pressure(cases, rows, p):
            plots.append(p)
        p = os.path.join(plotdir, "muI_single_phase.png")
        plot_rheology({c.name: c for c in allcases}, fits, p)
        plots.append(p)
        p = os.path.join(plotdir, "contact_fractions.png")
        if plot_contacts(cases, p):
            plots.append(p)
    plots = [os.path.relpath(p, args.out) for p in plots]
    t_total = time.perf_counter() - t_start
    frange = flowing_range(cases, rows)
    write_readme(os.path.join(args.out, "README.md"), args, cases, rows, fits, pools, creep, basal,
                 contacts, mach, plots, t_total, frange, sens)

    def fit_json(f):
        d = {kk: (vv.tolist() if isinstance(vv, np.ndarray) else vv)
             for kk, vv in f.items() if kk not in ("I", "mu", "steady_only")}
        d["steady_only"] = fit_json(f["steady_only"]) if f.get("steady_only") else None
        return d

    def clean(r):
        d = {k: v for k, v in r.items() if k not in ("profile", "u_pred")}
        return d
    res = {"machine": mach, "ci": args.ci, "cases": {n: {"describe": c.describe(), "static": c.static,
                                                          "H_m": c.H, "dem_wall_s": c.wall_s,
                                                          "zeta_layers": c.zeta_layers.tolist(),
                                                          "u_layers": c.u_layers.tolist()}
                                                      for n, c in cases.items()},
           "fits": {str(k): fit_json(f) for k, f in fits.items()},
           "flowing_range": frange, "fit_sensitivity": sens,
           "rows": [clean(r) for r in rows],
           "pooled": {" | ".join(k): v for k, v in pools.items() if v},
           "creeping": creep, "contacts": contacts,
           "base_condition": {n: ({b: {k: v for k, v in m.items() if k != "u_pred"} for b, m in d.items()}
                                  if d else None) for n, d in basal.items()}}
    json.dump(res, open(os.path.join(args.out, "results.json"), "w"), indent=1,
              default=lambda o: o.tolist() if isinstance(o, np.ndarray) else float(o))
    print(f"wrote {dem.rel(os.path.join(args.out, 'README.md'))} ({t_total:.1f} s)")


if __name__ == "__main__":
    main()
