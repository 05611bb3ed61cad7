#!/usr/bin/env python3
"""Granular column collapse over aspect ratios, against the published scaling
of the run-out and of the final height, and rock against ice.

    validation/columnCollapse/run [--aspect 0.5,1,2,3.3,5,7] [--cell 0.01]
                                  [--materials rock,ice,iceOverRock] [--work DIR] [--rerun]

Part 1: tutorials/columnCollapse/column (local mu(I), its glass-bead-like
material) with the column width L0 = 0.06 m and heights a L0, in a box long
and high enough for the deposit (Lx = L0 (2 + 3 a), Ly = 1.5 a L0 + 0.05 m),
square cells of --cell. Per run (collapse.py): (x_tip - L0)/L0, H_inf/L0, the
film beyond the tip, steps and time. The power laws fitted over a >= 2 are set
beside the published ones: for the run-out, exponent 2/3 for a > 3 in 2D
experiments (Lube et al. 2005; Lajeunesse et al. 2005) and 0.9 +- 0.1 in wide
channels, 0.65 +- 0.05 in narrow slots (Balmforth and Kerswell 2005); for the
final height, H0/H_inf ~ a^0.6 in wide channels, a^0.5 in narrow slots
(Balmforth and Kerswell 2005), i.e. H_inf/L0 ~ a^0.4 to a^0.5. The prefactors
of all these laws depend on the material, so only the exponents are compared.

Part 2: the same column (a = 2) of the DEM's rock, of its ice and of ice over
rock (tutorials/release2D's materials: the project's own fits, contact-
probability mixture), to show how much further the ice-rich masses run.

Writes README.md, results.json and collapse.png here; runs are kept in --work
(default validation/columnCollapse/work, git-ignored) and reused unless --rerun.
"""
import argparse
import glob
import json
import os
import shutil
import time

import numpy as np
from rockice import foam, runout, study

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = HERE  # where the README, results.json and plots go (--out)
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

L0 = 0.06


set_entry = foam.set_dictionary_entry


def material(case, name, L0, H0):
    """Turn the tutorial's material into tutorials/release2D's: its
    granularProperties, transportProperties, fvSchemes and fvSolution (the
    same free-surface settings, with the C_i solver); ice over rock: C_i 1
    above half the column height, 0 below."""
    src = {"rock": "rock", "ice": "ice", "iceOverRock": "layered"}[name]
    rel = os.path.join(ROOT, "tutorials", "release2D", src)
    for f in ("constant/granularProperties", "constant/transportProperties", "system/fvSchemes",
              "system/fvSolution"):
        shutil.copy(os.path.join(rel, f), os.path.join(case, f))
    if name != "iceOverRock":
        return
    text = open(os.path.join(rel, "0.orig", "Ci")).read().replace('"(bed|back|end)"', "walls")
    open(os.path.join(case, "0.orig", "Ci"), "w").write(text)
    open(os.path.join(case, "system", "setFieldsDict"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object setFieldsDict; }\n"
        "defaultFieldValues ( volScalarFieldValue alpha.granular 0 volScalarFieldValue Ci 1 );\n"
        "regions\n(\n"
        "    boxToCell { box (0 0 -1) (%.10g %.10g 1); fieldValues ( volScalarFieldValue alpha.granular 1 ); }\n"
        "    boxToCell { box (0 0 -1) (%.10g %.10g 1); fieldValues ( volScalarFieldValue Ci 0 ); }\n);\n"
        % (L0, H0, L0, 0.5 * H0))


def material_phi(mat):
    """The solid fraction phi of a material's granularProperties."""
    if mat == "glassBeads":
        path = os.path.join(ROOT, "tutorials", "columnCollapse", "column", "constant", "granularProperties")
    else:
        path = os.path.join(ROOT, "tutorials", "release2D", {"rock": "rock", "ice": "ice", "iceOverRock": "layered"}[mat],
                            "constant", "granularProperties")
    return foam.dictionary_entry(path, "phi", tool="columnCollapse.py")


def non_local(case):
    """Switch a release2D material to rheology nonLocal (NGF, its
    nonLocalCoeffs): the fluidity G as in tutorials/release2D, 0 at the
    walls (Cui et al. 3.3: G = 0 at the bed), zero gradient at the top."""
    foam.set_dictionary_entry(os.path.join(case, "constant", "granularProperties"), "rheology", "nonLocal")
    g = open(os.path.join(ROOT, "tutorials", "release2D", "rock", "0.orig", "G")).read()
    g = g.replace("    bed\n", "    walls\n").replace('"(atmosphere|back|end)"', "atmosphere")
    open(os.path.join(case, "0.orig", "G"), "w").write(g)


def run_case(name, geo, cell, mat, work, rerun, endTime=None, rheology="local"):
    """One collapse of the column geo (L0, H0, Lx, Ly [m]) in material mat
    (rheology local, or nonLocal for the release2D materials), square cells
    of cell; returns collapse.py's measures and how they came."""
    top = os.path.join(work, name)
    case = os.path.join(top, "columnCollapse", "column")
    out = os.path.join(case, "collapse.json")
    if os.path.exists(out) and not rerun:
        return json.load(open(out)), "reused"
    study.copy_tutorial("columnCollapse", top)
    L0, H0 = geo["L0"], geo["H0"]
    # cells of about the size asked for, with the column a whole number of
    # them each way: setFields fills whole cells, so a column edge inside a
    # cell would change the released volume by up to half a cell
    dx = L0 / max(1, round(L0 / cell))
    dy = H0 / max(1, round(H0 / cell))
    nx, ny = int(np.ceil(geo["Lx"] / dx - 1e-6)), int(np.ceil(geo["Ly"] / dy - 1e-6))
    cd = os.path.join(case, "system", "columnDict")
    for k, v in (("L0", L0), ("H0", H0), ("Lx", nx * dx), ("Ly", ny * dy), ("nx", nx), ("ny", ny)):
        set_entry(cd, k, "%.10g" % v)
    # the end time: four free-fall times of the column top and 1 s to come to rest
    set_entry(os.path.join(case, "system", "controlDict"), "endTime",
              "%.3g" % (endTime or max(1.5, 4 * (2 * H0 / 9.81) ** 0.5 + 1.0)))
    if mat != "glassBeads":
        material(case, mat, L0, H0)
        if rheology == "nonLocal":
            non_local(case)
    t0 = time.time()
    if study.shell("./Allrun", case, os.path.join(case, "log.Allrun")) or not os.path.exists(out):
        print("  %s: Allrun failed (%s/log.Allrun)" % (name, case), flush=True)
        return None, "failed"
    return json.load(open(out)), "ran in %.0f s" % (time.time() - t0)


def sweep_geometry(a):
    """Part 1's column of aspect ratio a and its box."""
    return {"L0": L0, "H0": a * L0, "Lx": L0 * (2 + 6 * a), "Ly": 1.5 * a * L0 + 0.05}


def deposit_measures(x, h_solid, L0, phi, tip_depth):
    """Run-out and height of a deposit given as solid depth per column: the
    tip where the solid depth falls below tip_depth (rockice.runout.tip_from_deepest), the 0.95
    and 0.99 volume quantiles, each as (x - L0)/L0, and H_inf/L0 from the
    largest solid depth at the model's phi."""
    x, h = np.asarray(x), np.asarray(h_solid)
    return {"runout_tip": (runout.tip_from_deepest(x, h, tip_depth) - L0) / L0,
            "runout_95": (runout.quantile(x, h, 0.95) - L0) / L0,
            "runout_99": (runout.quantile(x, h, 0.99) - L0) / L0,
            "H_inf_over_L0": float(h.max()) / phi / L0}


def dem_comparison(paths, cells, work, rerun, rheologies=("local",)):
    """Part 3: each DEM collapse against rockIceFoam on the same column (the
    DEM's width, the height that holds its solid volume at the model's phi,
    the DEM's box length) at each cell size and rheology, both measured on
    the DEM's columns."""
    out = []
    for path, cell, rh in [(p, c, r) for p in paths for c in cells for r in rheologies]:
        d = runout.read_dem_collapse(path)
        if d is None:
            continue
        phi = material_phi(d["material"])
        V = float(d["h0"].sum() * d["bin"])        # solid volume per unit width
        H0 = V / (phi * d["L0"])
        geo = {"L0": d["L0"], "H0": H0, "Lx": d["Lx"], "Ly": 1.5 * H0 + 0.05}
        print("%s (%s, a = %.2f), %s, %g m cells ..." % (d["name"], d["material"], H0 / d["L0"], rh, cell),
              flush=True)
        m, how = run_case("dem_%s_c%g" % (d["name"], cell) + ("" if rh == "local" else "_" + rh), geo, cell,
                          d["material"], work, rerun, endTime=max(d["t_rest_s"], 4 * (2 * H0 / 9.81) ** 0.5 + 1.0),
                          rheology=rh)
        if m is None:
            continue
        n = int(round(min(d["x"][-1] + 0.5 * d["bin"], m["x"][-1] + 0.5 * (m["x"][1] - m["x"][0])) / d["bin"]))
        xc = (np.arange(n) + 0.5) * d["bin"]
        hd = runout.regrid(d["x"], d["h"], d["bin"], n)[0]
        hc = runout.regrid(np.array(m["x"]), phi * np.array(m["frames"][-1]["h"]), d["bin"], n)[0]
        tip_depth = 0.5 * d["dS"]
        md = deposit_measures(xc, hd, d["L0"], phi, tip_depth)
        mc = deposit_measures(xc, hc, d["L0"], phi, tip_depth)
        r = {"name": d["name"], "material": d["material"], "a": H0 / d["L0"], "L0": d["L0"], "H0": H0,
             "cell_m": cell, "rheology": rh, "tip_depth_m": tip_depth, "dem": md, "continuum": mc,
             "deposit_L2_rel": float(np.linalg.norm(hc - hd) / np.linalg.norm(hd)),
             "dem_wall_s": d["wall_s"], "dem_at_rest": d["at_rest"], "execution_s": m["execution_s"],
             "x": xc.tolist(), "h_dem": hd.tolist(), "h_continuum": hc.tolist()}
        print("  %s: run-out (tip) DEM %.2f, rockIceFoam %.2f; H_inf/L0 DEM %.2f, rockIceFoam %.2f" % (
            how, md["runout_tip"], mc["runout_tip"], md["H_inf_over_L0"], mc["H_inf_over_L0"]), flush=True)
        out.append(r)
    return out


def fit(a, y):
    a, y = np.asarray(a), np.asarray(y)
    k = (a >= 2) & (y > 0)
    if k.sum() < 2:
        return float("nan"), float("nan")
    p = np.polyfit(np.log(a[k]), np.log(y[k]), 1)
    return float(p[0]), float(np.exp(p[1]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--aspect", default="0.5,1,2,3.3,5,7")
    ap.add_argument("--cell", type=float, default=0.01)
    ap.add_argument("--materials", default="rock,ice,iceOverRock")
    ap.add_argument("--dem", default=os.path.join("validation", "dem", "data", "releases", "col_*.h5"),
                    help="DEM collapses to compare with (comma-separated paths or globs, relative to the project; "
                         "'' for none)")
    ap.add_argument("--dem-cells", default="0.01", help="cell sizes of the runs against the DEM [m], comma-separated")
    ap.add_argument("--dem-rheologies", default="local", help="rheologies of the runs against the DEM "
                    "(local, nonLocal), comma-separated")
    study.add_run_options(ap, HERE)
    a = ap.parse_args()
    global OUT
    OUT = a.out
    os.makedirs(OUT, exist_ok=True)
    dem_paths = sorted({p for g in a.dem.split(",") if g for p in glob.glob(os.path.join(ROOT, g))})
    t_start = time.time()
    sweep = []
    for asp in [float(x) for x in a.aspect.split(",")]:
        print("a = %g ..." % asp, flush=True)
        m, how = run_case("a%g_c%g" % (asp, a.cell), sweep_geometry(asp), a.cell, "glassBeads", a.work, a.rerun)
        if m is None:
            continue
        print("  %s: run-out %.2f, H_inf/L0 %.2f, film %.1f %%, %d steps, %.0f s" % (
            how, m["runout_tip"], m["H_inf_over_L0"], 100 * m["volume_beyond_tip"], m["steps"], m["execution_s"]),
              flush=True)
        sweep.append({"a": asp, "runout": m["runout_tip"], "runout_99": m["runout_99"],
                      "H_inf_over_L0": m["H_inf_over_L0"], "film": m["volume_beyond_tip"], "steps": m["steps"],
                      "execution_s": m["execution_s"], "volume_out_top": m["volume_out_top"],
                      "h": m["frames"][-1]["h"], "x": m["x"]})
    mats = []
    for mat in [x for x in a.materials.split(",") if x]:
        print("%s, a = 2 ..." % mat, flush=True)
        m, how = run_case("%s_a2_c%g" % (mat, a.cell), sweep_geometry(2.0), a.cell, mat, a.work, a.rerun,
                          endTime=2.0)
        if m is None:
            continue
        print("  %s: run-out %.2f, H_inf/L0 %.2f" % (how, m["runout_tip"], m["H_inf_over_L0"]), flush=True)
        mats.append({"material": mat, "runout": m["runout_tip"], "runout_99": m["runout_99"],
                     "H_inf_over_L0": m["H_inf_over_L0"], "film": m["volume_beyond_tip"],
                     "execution_s": m["execution_s"], "h": m["frames"][-1]["h"], "x": m["x"]})
    dem = dem_comparison(dem_paths, [float(c) for c in a.dem_cells.split(",") if c], a.work, a.rerun,
                         [r for r in a.dem_rheologies.split(",") if r])
    ex_r, c_r = fit([s["a"] for s in sweep], [s["runout"] for s in sweep])
    ex_h, c_h = fit([s["a"] for s in sweep], [s["H_inf_over_L0"] for s in sweep])
    res = {"cell_m": a.cell, "sweep": sweep, "materials": mats, "runout_fit": {"exponent": ex_r, "prefactor": c_r},
           "height_fit": {"exponent": ex_h, "prefactor": c_h}, "dem": dem, "wall_s": time.time() - t_start}
    json.dump(res, open(os.path.join(OUT, "results.json"), "w"), indent=1)
    plot(res)
    write_readme(res, a)


def plot(res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dem = res.get("dem") or []
    fig, ax = plt.subplots(1, 4 if dem else 3, figsize=(19 if dem else 14, 4))
    A = np.array([s["a"] for s in res["sweep"]])
    if len(A):
        ax[0].loglog(A, [s["runout"] for s in res["sweep"]], "o-", label="rockIceFoam (local mu(I))")
        # the published exponents drawn through the first run with a >= 2
        # (the range of the fits), or the largest a when none reaches it
        big = [s for s in res["sweep"] if s["a"] >= 2]
        ref = big[0] if big else max(res["sweep"], key=lambda s: s["a"])
        aa = np.linspace(min(2, ref["a"]) if not big else max(2, A.min()), max(A.max(), ref["a"]), 20)
        for ex, lab, st in ((2 / 3, "a^(2/3) (Lube et al. 2005)", "--"), (0.9, "a^0.9 (Balmforth and Kerswell 2005)", ":")):
            ax[0].loglog(aa, ref["runout"] * (aa / ref["a"]) ** ex, st, label=lab)
        ax[0].set_xlabel("a = H0/L0")
        ax[0].set_ylabel("(x_tip - L0)/L0")
        ax[0].legend(fontsize=7)
        ax[1].loglog(A, [s["H_inf_over_L0"] for s in res["sweep"]], "o-", label="rockIceFoam")
        for ex, lab, st in ((0.4, "a^0.4 (B&K wide)", "--"), (0.5, "a^0.5 (B&K narrow)", ":")):
            ax[1].loglog(aa, ref["H_inf_over_L0"] * (aa / ref["a"]) ** ex, st, label=lab)
        ax[1].set_xlabel("a")
        ax[1].set_ylabel("H_inf / L0")
        ax[1].legend(fontsize=7)
    for m in res["materials"]:
        ax[2].plot(np.array(m["x"]) / L0, np.array(m["h"]) / L0, label="%s: run-out %.2f" % (m["material"], m["runout"]))
    ax[2].set_xlabel("x / L0")
    ax[2].set_ylabel("h / L0 (deposit, a = 2)")
    ax[2].legend(fontsize=7)
    if dem:
        for mat, mk in (("rock", "o"), ("ice", "s"), ("iceOverRock", "^")):
            rr = [r for r in dem if r["material"] == mat]
            if not rr:
                continue
            first = {}
            for r in rr:
                first.setdefault(r["name"], r)
            ax[3].plot([r["a"] for r in first.values()], [r["dem"]["runout_tip"] for r in first.values()],
                       "k" + mk, label="DEM, %s" % mat)
            for cell, rh in sorted({(r["cell_m"], r.get("rheology", "local")) for r in rr}):
                rc = [r for r in rr if r["cell_m"] == cell and r.get("rheology", "local") == rh]
                ax[3].plot([r["a"] for r in rc], [r["continuum"]["runout_tip"] for r in rc], mk, mfc="none",
                           ms=9 if rh == "local" else 5, label="rockIceFoam %s, %s, %g m" % (rh, mat, cell))
        ag = np.linspace(0.3, max(r["a"] for r in dem), 50)
        ax[3].plot(ag, np.where(ag < 2.3, 1.2 * ag, 1.9 * ag ** (2 / 3)), "--", color="0.5",
                   label="Lube et al. 2005 (experiments)")
        ax[3].set_xscale("log")
        ax[3].set_yscale("log")
        ax[3].set_xlabel("a = H0/L0")
        ax[3].set_ylabel("(x_tip - L0)/L0 against the DEM")
        ax[3].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "collapse.png"), dpi=120)


def write_readme(res, a):
    cpu = study.cpu_model()
    L = ["# Granular column collapse: aspect ratios and materials", "",
         "Generated by `validation/columnCollapse/run --aspect %s --cell %g --materials %s --dem '%s' "
         "--dem-cells %s --dem-rheologies %s` (this file, results.json, collapse.png); %.0f s on %s (runs reused "
         "from work/ are not timed again)." % (a.aspect, a.cell, a.materials, a.dem, a.dem_cells, a.dem_rheologies,
                                               res["wall_s"], cpu), "",
         "Case: tutorials/columnCollapse/column (2D, local mu(I): mu1 0.38, mu2 0.65, I0 0.3, d 0.8 mm; the "
         "free-surface settings of its README), column width L0 = 0.06 m, height a L0, box L0 (2 + 6a) long and "
         "1.5 a L0 + 0.05 m high, %g m cells. Run-out: the tip where the depth h(x) (column sum of alpha dy) "
         "falls below 1 mm; the film beyond it is the share of the volume there." % res["cell_m"], "",
         "| a | (x_tip - L0)/L0 | (x_99 - L0)/L0 | H_inf/L0 | film beyond the tip | out through the top | steps | solver [s] |",
         "|---|---|---|---|---|---|---|---|"]
    for s in res["sweep"]:
        L.append("| %g | %.2f | %.2f | %.3f | %.1f %% | %.1e | %d | %.0f |" % (
            s["a"], s["runout"], s["runout_99"], s["H_inf_over_L0"], 100 * s["film"], s["volume_out_top"] or 0,
            s["steps"], s["execution_s"]))
    rf, hf = res["runout_fit"], res["height_fit"]
    L += ["", "Power laws fitted over a >= 2 (prefactors are material-dependent in every published law, so only "
          "the exponents are compared):", "",
          "| quantity | rockIceFoam | published |", "|---|---|---|",
          "| (x_tip - L0)/L0 | %.2f a^%.2f | a^(2/3) for a > 3 in 2D (Lube et al. 2005, Lajeunesse et al. 2005); "
          "a^(0.9 +- 0.1) in wide channels, a^(0.65 +- 0.05) in narrow slots (Balmforth and Kerswell 2005, "
          "J. Fluid Mech. 538) |" % (rf["prefactor"], rf["exponent"]),
          "| H_inf/L0 | %.2f a^%.2f | a^0.4 (wide) to a^0.5 (narrow), from H0/H_inf ~ a^0.6 and a^0.5 (Balmforth "
          "and Kerswell 2005) |" % (hf["prefactor"], hf["exponent"]), ""]
    if res["materials"]:
        L += ["## Rock, ice and ice over rock (a = 2)", "",
              "The materials of tutorials/release2D (the project's own single-phase fits of the DEM chutes, d 5 mm, "
              "rho 2500 and 1000, phi 0.6; ice over rock: the contact-probability mixture, the top half of the "
              "column ice).", "",
              "| column | (x_tip - L0)/L0 | (x_99 - L0)/L0 | H_inf/L0 | film beyond the tip | solver [s] |",
              "|---|---|---|---|---|---|"]
        for m in res["materials"]:
            L.append("| %s | %.2f | %.2f | %.3f | %.1f %% | %.0f |" % (m["material"], m["runout"], m["runout_99"],
                                                                   m["H_inf_over_L0"], 100 * m["film"],
                                                                   m["execution_s"]))
        L.append("")
    if res.get("dem"):
        L += ["## Against the DEM collapses", "",
              "DEM: validation/dem/queue/collapse.txt (templates/release.in with theta 0: a column held by the gate "
              "against the back wall of a flat bed of fixed rock spheres, released; 5 mm spheres, periodic over 10 "
              "diameters across). rockIceFoam: the same column width L0, the height that holds the DEM's solid "
              "volume at the model's phi, the DEM's box length, the materials of tutorials/release2D, cells of %s m, "
              "run to the DEM's rest time or longer. Both are measured on the DEM's 1 cm columns of solid depth: the "
              "tip where the solid depth falls below half a sphere diameter, the 0.99 volume quantile, and H_inf "
              "from the largest solid depth at the model's phi. The experimental law beside them is Lube et al. "
              "(2005, Phys. Rev. E 72, 041301), (x_inf - L0)/L0 = 1.2 a for a < 2.3 and 1.9 a^(2/3) above, for "
              "sand and other natural grains." % ", ".join("%g" % c for c in sorted({r["cell_m"] for r in res["dem"]})), "",
              "| case | material | a | rheology | cell [m] | tip: DEM | tip: rockIceFoam | x_99: DEM | x_99: rockIceFoam | H_inf/L0: DEM "
              "| H_inf/L0: rockIceFoam | deposit L2 | Lube et al. 2005 | DEM wall [s] | solver [s] |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in res["dem"]:
            lube = 1.2 * r["a"] if r["a"] < 2.3 else 1.9 * r["a"] ** (2 / 3)
            L.append("| %s | %s | %.2f | %s | %g | %.2f | %.2f | %.2f | %.2f | %.3f | %.3f | %.0f %% | %.2f | %.0f | %.0f |" % (
                r["name"], r["material"], r["a"], r.get("rheology", "local"), r["cell_m"], r["dem"]["runout_tip"], r["continuum"]["runout_tip"],
                r["dem"]["runout_99"], r["continuum"]["runout_99"], r["dem"]["H_inf_over_L0"],
                r["continuum"]["H_inf_over_L0"], 100 * r["deposit_L2_rel"], lube, r["dem_wall_s"],
                r["execution_s"]))
        L.append("")
        def finest(rh):
            out = {}
            for r in res["dem"]:
                if r.get("rheology", "local") == rh and (r["name"] not in out or r["cell_m"] < out[r["name"]]["cell_m"]):
                    out[r["name"]] = r
            return out
        fine = finest("local")
        big = [r for r in fine.values() if r["material"] == "rock" and r["a"] >= 1.5]
        if big:
            lube = [r["dem"]["runout_tip"] / (1.2 * r["a"] if r["a"] < 2.3 else 1.9 * r["a"] ** (2 / 3)) for r in big]
            L += ["The DEM's rock columns with a >= 1.5 run %.2f-%.2f times as far as Lube et al.'s law (the DEM is "
                  "periodic across the column: no side walls, unlike the experiments' channels). At a = 2 the "
                  "DEM's ice column runs %s." % (
                      min(lube), max(lube),
                      "%.2f times as far as its rock column" % (
                          fine["col_ice_a2"]["dem"]["runout_tip"] / fine["col_rock_a2"]["dem"]["runout_tip"])
                      if "col_ice_a2" in fine and "col_rock_a2" in fine else "(not run)"), ""]
        for rh in sorted({r.get("rheology", "local") for r in res["dem"]}):
            f = finest(rh)
            ratio = [r["continuum"]["runout_tip"] / r["dem"]["runout_tip"] for r in f.values()]
            hr = [r["continuum"]["H_inf_over_L0"] / r["dem"]["H_inf_over_L0"] for r in f.values()]
            L += ["%s, on the finest cells: rockIceFoam's run-out (tip) is %.2f-%.2f times the DEM's (median %.2f) "
                  "and its final height %.2f-%.2f times (median %.2f), over the %d DEM collapses." % (
                      {"local": "Local mu(I)", "nonLocal": "NGF"}.get(rh, rh), min(ratio), max(ratio),
                      float(np.median(ratio)), min(hr), max(hr), float(np.median(hr)), len(f)), ""]
        L += ["Lagree, Staron and Popinet (2011, J. Fluid Mech. 686, 378-408) found, for a mu(I) Navier-Stokes "
              "model against 2D contact-dynamics collapses, the deposit's shape and its evolution in good "
              "agreement but the final run-out systematically under-estimated.", ""]
    L += ["![collapse](collapse.png)", ""]
    open(os.path.join(OUT, "README.md"), "w").write("\n".join(L))


if __name__ == "__main__":
    main()
