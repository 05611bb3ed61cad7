#!/usr/bin/python3
"""Segregation in rockIceFoam's 2D periodic chute against the DEM.

For each DEM chute mixture chosen (default: the layers below the rocks'
stopping angle, theta < 18 deg, where the base creeps), rockIceFoam runs
tutorials/chute2D/segregating (one cyclic column, NGF, segregation
sizeDensity) rebuilt for that case: its theta, H, species, contact laws,
the well-mixed start at the DEM's mean C_i, from rest, for the DEM's
simulated time. Unlike segregatingColumn, the shear that drives segregation
is the transient 2D solution's (acceleration from rest included).

Closure coefficients per case, out of sample: the leave-one-out fit of
calibration.json when it has one for the case, else the joint fit when the
case was not in it (a prediction made before the case entered any fit);
a case that is only in the joint fit is run with it and marked in-sample.

The same measures and targets as segregation.py: final Delta COM / Delta
COM_fin (target |error| <= 0.15), t_seg (within 30 %), final C_i(z) and
u(z) over the DEM's flowing slabs (Theil's T <= 0.15).

Writes chute2D.md, chute2D.json and plots/chute2D_<case>.png beside this
script (or into --out DIR).

    chute2D.py [--out DIR] [--work DIR] [--cases GLOB] [--cells N]
               [--calibration FILE] [--variant joint|joint5|shearRate|...]
               [--compare FIT]
"""
import argparse
import fnmatch
import glob
import json
import math
import os
import re
import time

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import segregation as seg  # noqa: E402  (this folder's study module)
from rockice import foam, study  # noqa: E402
from rockice.dem import segregation_case  # noqa: E402
from rockice.reference import table1_law  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(study.ROOT, "validation", "dem", "data")
CREEPING_BELOW_DEG = 18.0      # below the lowest steady DEM rock chute (rock_t18 creeps)
TARGETS = {"dCOM": 0.15, "t_seg": 0.30, "T": 0.15}


def closure_for(case, calibration, variant):
    """(closure dict, source) for a case: the variant's leave-one-out fit,
    else its joint fit (variant joint5: the fit over the earlier cases)"""
    j = calibration["variants"][variant] if variant in calibration.get("variants", {}) else calibration[variant]
    for lo in j.get("loo") or []:
        if lo["left_out"] == case:
            return dict(lo["closure"]), "leave-one-out"
    if case not in j["cases"]:
        return dict(j["closure"]), "joint fit without the case (prediction before fit)"
    return dict(j["closure"]), "joint fit (in sample)"


def build(case, closure, top_dir, cells):
    """The segregating chute for a DEM case; returns the case folder"""
    d = study.copy_tutorial(os.path.join("chute2D", "segregating"), top_dir)
    R, dS = case["R"], case["dS"]
    dr = dS*max(R, 1.0)
    di = dr/R
    gp = os.path.join(d, "constant", "granularProperties")
    text = open(gp).read()
    text = re.sub(r"(rock\s*\{\s*d\s+)[^;]+;(\s*rho\s+)[^;]+;",
                  lambda m: f"{m.group(1)}{dr:.10g};{m.group(2)}{case['rhoR']:.10g};", text, count=1)
    text = re.sub(r"(ice\s*\{\s*d\s+)[^;]+;(\s*rho\s+)[^;]+;",
                  lambda m: f"{m.group(1)}{di:.10g};{m.group(2)}{case['rhoI']:.10g};", text, count=1)
    for key, mu in (("rockRock", case["mu_rr"]), ("iceIce", case["mu_ii"]), ("rockIce", case["mu_ri"])):
        m1, m2, i0 = table1_law(mu)
        text, n = re.subn(r"(%s\s*\{)[^}]*\}" % key,
                          lambda m: f"{m.group(1)} mu1 {m1}; mu2 {m2}; I0 {i0}; }}", text, count=1)
        assert n == 1, key
    body = "\n".join("    " + e.strip() + ";" for e in seg.closure_entries(closure).split(";") if e.strip())
    text, n = re.subn(r"sizeDensityCoeffs\s*\{[^}]*\}", "sizeDensityCoeffs\n{\n%s\n}" % body, text, count=1)
    assert n == 1
    open(gp, "w").write(text)

    th = math.radians(case["theta"])
    g = case["g"]
    foam.set_dictionary_entry(os.path.join(d, "constant", "g"), "value",
                              f"({g*math.sin(th):.10g} 0 {-g*math.cos(th):.10g})")
    tp = os.path.join(d, "constant", "transportProperties")
    text = open(tp).read()
    text, n = re.subn(r"(granular\s*\{[^}]*?rho\s+)[0-9.eE+-]+;", rf"\g<1>{0.6*case['rhoR']:.10g};", text, count=1)
    assert n == 1
    open(tp, "w").write(text)

    H = case["H"]
    n_air = max(2, cells//5)
    top = H*(cells + n_air)/cells
    bm = os.path.join(d, "system", "blockMeshDict")
    text = open(bm).read().replace(" 0.12)", f" {top:.10g})")
    text, n = re.subn(r"\(1 1 48\)", f"(1 1 {cells + n_air})", text)
    assert n == 1
    open(bm, "w").write(text)
    sf = os.path.join(d, "system", "setFieldsDict")
    text = open(sf).read()
    text, n = re.subn(r"box \(-1 -1 -1\) \(1 1 [0-9.eE+-]+\);", f"box (-1 -1 -1) (1 1 {H:.10g});", text)
    assert n == 1
    text, n = re.subn(r"(volScalarFieldValue Ci )[0-9.eE+-]+", rf"\g<1>{case['Ci']:.10g}", text)
    assert n == 1
    open(sf, "w").write(text)
    cd = os.path.join(d, "system", "controlDict")
    t_end = float(case["ts"]["t"][-1])
    foam.set_dictionary_entry(cd, "endTime", f"{t_end:.10g}")
    foam.set_dictionary_entry(cd, "writeInterval", f"{t_end/100:.10g}")
    text = open(cd).read()
    text, n = re.subn(r"end \( 0\.025 0\.005 0\.12 \)", f"end ( 0.025 0.005 {top:.10g} )", text)
    open(cd, "w").write(text)
    return d


def run(case, closure, work, cells):
    top = os.path.join(work, case["name"])
    d = build(case, closure, top, cells)
    t0 = time.time()
    for app in ("restore0Dir", "blockMesh", "setFields", "postProcess -func writeCellCentres -time 0",
                "rockIceFoam"):
        log = os.path.join(d, "log." + app.split()[0])
        cmd = app if app != "restore0Dir" else \
            ". \"$WM_PROJECT_DIR/bin/tools/RunFunctions\" && restore0Dir"
        if study.shell(cmd, d, log):
            return {"ok": False, "message": open(log).read().strip().splitlines()[-3:],
                    "wall_s": time.time() - t0}, d
    wall = time.time() - t0
    z = foam.internal_field(os.path.join(d, "0", "Cz"))
    n = len(z)
    H = case["H"]
    t, ci, cr = foam.species_centres_of_mass(d, z)
    last = foam.time_folders(d, "U")[-1][1]
    ts = {"t": t, "com_ice": ci, "com_rock": cr, "dCOM_over_fin": (ci - cr)/(0.5*H)}
    U = foam.internal_field(os.path.join(d, last, "U"))
    a = foam.internal_field(os.path.join(d, last, "alpha.granular"))*np.ones(n)
    c = foam.internal_field(os.path.join(d, last, "Ci"))*np.ones(n)
    g = a > 0.5
    prof = {"z": np.concatenate([[0.0], z[g]]), "u": np.concatenate([[0.0], U[g, 0]]),
            "Ci": np.concatenate([[c[g][0]], c[g]])}
    steps = sum(1 for l in open(os.path.join(d, "log.rockIceFoam")) if l.startswith("Time = "))
    return {"ok": True, "ts": ts, "prof": prof, "wall_s": wall, "steps": steps}, d


def plot(case, model, res, path):
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    tH = math.sqrt(case["H"]/case["g"])
    ax[0].plot(case["ts"]["t"]/tH, case["ts"]["dCOM_over_fin"], "k-", label="DEM")
    ax[0].plot(model["ts"]["t"]/tH, model["ts"]["dCOM_over_fin"], "r-", label="rockIceFoam 2D")
    ax[0].set_xlabel("t / sqrt(H/g)")
    ax[0].set_ylabel("Delta COM / Delta COM_fin")
    ax[0].legend()
    p = res["_plot"]
    f = p["flowing"]
    ax[1].plot(case["prof"]["C_i"][f], p["zc"][f]/case["H"], "ko", ms=4, label="DEM")
    ax[1].plot(model["prof"]["Ci"], model["prof"]["z"]/case["H"], "r-", label="2D")
    ax[1].set_xlim(0, 1)
    ax[1].set_xlabel("C_i (final)")
    ax[1].set_ylabel("z / H")
    ax[2].semilogx(np.maximum(p["u_dem"][f], 1e-6), p["zc"][f]/case["H"], "ko", ms=4, label="DEM")
    ax[2].semilogx(np.maximum(model["prof"]["u"]/p["uH"], 1e-6), model["prof"]["z"]/case["H"], "r-", label="2D")
    ax[2].set_xlabel("u / sqrt(gH) (final)")
    ax[2].legend()
    fig.suptitle(f"{case['name']}: rockIceFoam 2D chute, segregation sizeDensity ({res['closure_source']})")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def verdicts(r):
    out = {}
    if "model_dCOM" in r:
        out["dCOM"] = abs(r["model_dCOM"] - r["dem_dCOM"]) <= TARGETS["dCOM"]
    if np.isfinite(r.get("model_t_seg", np.nan)) and np.isfinite(r.get("dem_t_seg", np.nan)):
        out["t_seg"] = abs(r["model_t_seg"]/r["dem_t_seg"] - 1) <= TARGETS["t_seg"]
    if "T" in r:
        out["T"] = r["T"] <= TARGETS["T"]
    return out


def write_readme(path, args, rows, t_total, calibration, others=()):
    yn = lambda v: "met" if v else "not met"
    L = ["# validation/segregation: rockIceFoam's 2D chute with segregation against the DEM\n",
         "Generated by `validation/segregation/run --chute2D` (`chute2D.py`; do not edit by hand). ",
         f"{len(rows)} DEM mixtures, rockIceFoam with {args.cells} cells across the layer (tutorials/chute2D/segregating "
         "rebuilt per case: theta, H, species, Table 1 laws by contact friction, NGF lambda 0.4, the well-mixed start at "
         "the DEM's mean C_i, from rest, for the DEM's simulated time). Closure coefficients per case from "
         f"`{os.path.relpath(args.calibration, study.ROOT)}` (fit '{args.variant}'"
         + (f", variant {calibration['default_variant']}" if args.variant == "joint" and "default_variant" in calibration else "")
         + "): the leave-one-out fit when there is one for the case, "
         "else the joint fit when the case was not in it.\n",
         "Targets, each case, out of sample: |Delta COM / Delta COM_fin error| <= 0.15; t_seg within 30 %; "
         "Theil's T of the final u(z) <= 0.15 (the measures of segregation.py; u over the DEM's flowing slabs).\n",
         "| case | R | C_i | theta | closure | dCOM/dCOM_fin DEM / 2D | target | t_seg DEM / 2D [sqrt(H/g)] | "
         "target | RMSLE / T | target T | lower-half C_i DEM / 2D | steps | wall [s] |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if not r["ok"]:
            L.append(f"| {r['case']} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | {r['closure_source']} | "
                     f"failed: {' '.join(r.get('message', []))[:120]} | | | | | | | | |")
            continue
        v = r["verdicts"]
        L.append(f"| {r['case']} | {r['R']:g} | {r['Ci']:g} | {r['theta']:g} | {r['closure_source']} | "
                 f"{r['dem_dCOM']:.3f} / {r['model_dCOM']:.3f} | {yn(v.get('dCOM'))} | "
                 f"{r['dem_t_seg']:.0f} / {r['model_t_seg']:.0f} | {yn(v.get('t_seg'))} | "
                 f"{r.get('RMSLE', float('nan')):.3f} / {r.get('T', float('nan')):.3f} | {yn(v.get('T'))} | "
                 f"{r.get('lowerHalf_Ci_dem', float('nan')):.3f} / {r.get('lowerHalf_Ci_model', float('nan')):.3f} | "
                 f"{r['steps']} | {r['wall_s']:.0f} |")
    L.append("")
    met = {k: sum(1 for r in rows if r["ok"] and r["verdicts"].get(k)) for k in TARGETS}
    L.append("Targets met: " + ", ".join(f"{k} {met[k]} of {len(rows)}" for k in TARGETS) + ".\n")
    if others:
        L.append(f"The same cases with the fit '{args.compare}' (its leave-one-out closures), for comparison:\n")
        L.append("| case | dCOM/dCOM_fin DEM / 2D | t_seg DEM / 2D | T | targets met (dCOM / t_seg / T) |")
        L.append("|---|---|---|---|---|")
        for r in others:
            if r["ok"]:
                v = r["verdicts"]
                L.append(f"| {r['case']} | {r['dem_dCOM']:.3f} / {r['model_dCOM']:.3f} | {r['dem_t_seg']:.0f} / "
                         f"{r['model_t_seg']:.0f} | {r.get('T', float('nan')):.3f} | "
                         + " / ".join("y" if v.get(k) else "n" for k in TARGETS) + " |")
        L.append("")
        L.append(f"All three targets met: {args.variant} "
                 f"{sum(1 for r in rows if r['ok'] and all(r['verdicts'].get(k) for k in TARGETS))} of {len(rows)}, "
                 f"{args.compare} {sum(1 for r in others if r['ok'] and all(r['verdicts'].get(k) for k in TARGETS))} "
                 f"of {len(others)}.\n")
    L.append("What the gaps mean, per case (the 1D column of segregation.py with the same leave-one-out closure, "
             "and NGF solved on the DEM's own final C_i(z), from results.json):\n")
    one_d = {}
    rp = os.path.join(os.path.dirname(os.path.abspath(args.calibration)), "results.json")
    if os.path.isfile(rp):
        one_d = {c["case"]: c for c in json.load(open(rp)).get("cases", [])}
    for r in rows:
        if not r["ok"]:
            continue
        c = one_d.get(r["case"], {})
        lo = c.get("loo") if isinstance(c.get("loo"), dict) else {}
        v = r["verdicts"]
        parts = []
        if lo:
            parts.append(f"1D column dCOM/dCOM_fin {lo['model_dCOM']:.3f}, t_seg {lo['model_t_seg']:.0f}, T {lo['T']:.3f}")
        if "T_ngfDemCi" in c:
            parts.append(f"NGF on the DEM's C_i(z): T {c['T_ngfDemCi']:.3f}")
        why = []
        if not v.get("dCOM"):
            why.append("Delta COM " + ("over" if r["model_dCOM"] > r["dem_dCOM"] else "under")
                       + "-predicted by %.3f" % abs(r["model_dCOM"] - r["dem_dCOM"])
                       + (" (the 1D column misses it too: the closure)" if lo and abs(lo["model_dCOM"] - r["dem_dCOM"]) > TARGETS["dCOM"]
                          else " (the 1D column meets it: the 2D transient shear)" if lo else ""))
        if not v.get("t_seg"):
            why.append("t_seg %+.0f %%" % (100*(r["model_t_seg"]/r["dem_t_seg"] - 1)))
        if not v.get("T"):
            own = c.get("T_ngfDemCi")
            why.append("T %.3f" % r["T"] + (f" (the rheology alone, on the DEM's C_i, gives {own:.3f}: "
                                              + ("most of it is the NGF column's" if own > TARGETS["T"] else
                                                 "the predicted C_i(z) adds it") + ")" if own is not None else ""))
        L.append(f"- {r['case']}: " + ("all three targets met" if not why else "; ".join(why))
                 + (" [" + "; ".join(parts) + "]" if parts else "") + ".")
    L.append("")
    L.append("Closures used:\n")
    for r in rows:
        L.append(f"- {r['case']}: " + ", ".join(f"{k} {v}" if isinstance(v, str) else f"{k} {v:.4g}"
                                                 for k, v in r["closure"].items()))
    L.append("")
    L.append("Plots: " + ", ".join(f"[{r['case']}](plots/chute2D_{r['case']}.png)" for r in rows if r["ok"]) + "\n")
    L.append(f"Study wall time {t_total:.0f} s on {study.cpu_model()}.\n")
    open(path, "w").write("\n".join(L))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--work", default=os.path.join(HERE, "work", "chute2D"))
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--cases", default=None, help="glob of DEM case names (default: theta < 18 deg mixtures)")
    ap.add_argument("--cells", type=int, default=40)
    ap.add_argument("--calibration", default=os.path.join(HERE, "calibration.json"))
    ap.add_argument("--variant", default="joint",
                    help="closure fit of calibration.json: joint (the study's closure), joint5, or a variant name")
    ap.add_argument("--compare", default="shearRate",
                    help="another fit run beside it on the same cases ('' for none)")
    args = ap.parse_args()
    calibration = json.load(open(args.calibration))
    t0 = time.time()
    cases = []
    for p in sorted(glob.glob(os.path.join(args.data, "mix_*.h5"))):
        c = segregation_case(p)
        if not 0 < c["Ci"] < 1:
            continue
        if args.cases:
            if fnmatch.fnmatch(c["name"], args.cases):
                cases.append(c)
        elif c["theta"] < CREEPING_BELOW_DEG:
            cases.append(c)
    if not cases:
        raise SystemExit("chute2D.py: no DEM mixture selected")
    os.makedirs(os.path.join(args.out, "plots"), exist_ok=True)
    rows, others = [], []
    if args.compare:
        for k, case in enumerate(cases):
            closure, source = closure_for(case["name"], calibration, args.compare)
            print(f"[{args.compare} {k + 1}/{len(cases)}] {case['name']} ({source})", flush=True)
            model, d = run(case, closure, os.path.join(args.work, args.compare), args.cells)
            res = seg.compare(case, model)
            res.pop("_plot", None)
            res.update({"closure": closure, "closure_source": source, "wall_s": model["wall_s"]})
            if model["ok"]:
                res["verdicts"] = verdicts(res)
            others.append(res)
    for k, case in enumerate(cases):
        closure, source = closure_for(case["name"], calibration, args.variant)
        print(f"[{k + 1}/{len(cases)}] {case['name']} ({source})", flush=True)
        model, d = run(case, closure, args.work, args.cells)
        res = seg.compare(case, model)
        res.update({"closure": closure, "closure_source": source, "wall_s": model["wall_s"]})
        if model["ok"]:
            res["steps"] = model["steps"]
            res["verdicts"] = verdicts(res)
            plot(case, model, res, os.path.join(args.out, "plots", f"chute2D_{case['name']}.png"))
            print(f"    dCOM/dCOM_fin DEM {res['dem_dCOM']:.3f} 2D {res['model_dCOM']:.3f}, t_seg "
                  f"{res['dem_t_seg']:.0f} / {res['model_t_seg']:.0f}, T {res.get('T', float('nan')):.3f} "
                  f"({model['wall_s']:.0f} s)", flush=True)
        else:
            print("    failed: " + " ".join(model["message"]), flush=True)
        res.pop("_plot", None)
        rows.append(res)
    write_readme(os.path.join(args.out, "chute2D.md"), args, rows, time.time() - t0, calibration, others)
    json.dump({"closure": rows, args.compare or "compare": others},
              open(os.path.join(args.out, "chute2D.json"), "w"), indent=1, default=float)
    print(f"Wrote {os.path.join(args.out, 'chute2D.md')}")


if __name__ == "__main__":
    main()
