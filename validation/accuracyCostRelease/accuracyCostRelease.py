#!/usr/bin/env python3
"""What accuracy costs for a run-out: the 2D releases of tutorials/release2D
against the DEM releases of validation/dem/data/releases, per scene, rheology
and cell size, against the solver's time.

    validation/accuracyCostRelease/run [--scenes rock,ice] [--cells 0.02,0.01,0.005]
                                       [--rheologies local,nonLocal] [--segregations sizeDensity,none]
                                       [--extra rock:local:0.005,wellMixed:local:0.005:sizeDensity,...]
                                       [--work DIR] [--out DIR] [--rerun]

For each scene with a DEM reference (rock: rel_rock_t30, ice: rel_ice_t30,
layered: rel_layered_C0.5_t30, wellMixed: rel_mix_R0.7_C0.5_t30) it copies the
tutorial as committed (rockIceCopyCase), sets the rheology, runs Allrun with
-cell (every scene x rheology x cell, and the --extra
scene:rheology:cell[:segregation] runs, for a finer cell on one scene only)
and compares with compareRelease.py: the front's rms error while the DEM
flows, its error when the DEM stops and at the end (the run-out), the tip's
error, the L2 error of the deposit, the ice in the front 10 %, and the
solver's execution time, also against the DEM's wall time. A scene whose
granularProperties selects a segregation model (wellMixed) is run with each
of --segregations ('none' switches it off); the others have none. A finished
run in --work (default validation/accuracyCostRelease/work, git-ignored) is
reused unless --rerun. Writes README.md (the tables and the command),
results.json, accuracyCost.png and, per scene, compare_<scene>.png (deposit
and front of the runs at 1 cm against the DEM) in --out (default: here).
Progress: one line per run.
"""
import argparse
import json
import os
import sys
import time

from rockice import foam, runout, study

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = HERE  # where the README, results.json and plots go (--out)
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

SCENES = {"rock": "rel_rock_t30", "ice": "rel_ice_t30", "layered": "rel_layered_C0.5_t30",
          "wellMixed": "rel_mix_R0.7_C0.5_t30"}


def scene_segregation(scene):
    """The segregation model the committed scene selects."""
    gp = os.path.join(ROOT, "tutorials", "release2D", scene, "constant", "granularProperties")
    return foam.dictionary_entry(gp, "segregation", str, default="none")


def run_case(scene, rheology, segregation, cell, work, rerun):
    committed = scene_segregation(scene)
    name = "%s_%s_%g" % (scene, rheology, cell) + ("" if segregation == committed else "_" + segregation)
    top = os.path.join(work, name)
    case = os.path.join(top, "release2D", scene)
    out = os.path.join(case, "release.json")
    if os.path.exists(out) and not rerun:
        return out, "reused"
    study.copy_tutorial("release2D", top)
    gp = os.path.join(case, "constant", "granularProperties")
    foam.set_dictionary_entry(gp, "rheology", rheology)
    foam.set_dictionary_entry(gp, "segregation", segregation)
    t0 = time.time()
    rc = study.shell("./Allrun -cell %g" % cell, case, os.path.join(case, "log.Allrun"))
    if rc or not os.path.exists(out):
        print("  %s: Allrun failed (%s/log.Allrun)" % (name, case), flush=True)
        return None, "failed"
    return out, "ran in %.0f s" % (time.time() - t0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--cells", default="0.02,0.01,0.005")
    ap.add_argument("--rheologies", default="local,nonLocal")
    ap.add_argument("--segregations", default="sizeDensity,none",
                    help="segregation models of the scenes that select one")
    ap.add_argument("--extra", default="", help="more runs, scene:rheology:cell[:segregation], comma-separated "
                    "(without a segregation: each of --segregations)")
    study.add_run_options(ap, HERE)
    a = ap.parse_args()
    global OUT
    OUT = a.out
    os.makedirs(OUT, exist_ok=True)
    cells = [float(c) for c in a.cells.split(",")]
    rheologies = a.rheologies.split(",")
    results = []
    segregations = [x for x in a.segregations.split(",") if x]
    plan = [(sc, rh, c, segregations) for sc in a.scenes.split(",") for rh in rheologies for c in cells]
    for x in [x for x in a.extra.split(",") if x]:
        w = x.split(":")
        try:
            plan.append((w[0], w[1], float(w[2]), [w[3]] if len(w) == 4 else segregations))
            if len(w) not in (3, 4):
                raise ValueError
        except (ValueError, IndexError):
            sys.exit("run: --extra wants scene:rheology:cell[:segregation], not '%s'" % x)
    dems, run_paths = {}, {}
    for scene, rh, cell, segs in plan:
        if scene not in SCENES:
            sys.exit("run: unknown scene '%s' (one of %s)" % (scene, ", ".join(SCENES)))
        dem_path = os.path.join(ROOT, "validation", "dem", "data", "releases", SCENES[scene] + ".h5")
        if not os.path.exists(dem_path):
            print("%s: no DEM reference %s yet; skipped" % (scene, os.path.relpath(dem_path, ROOT)), flush=True)
            continue
        dem = dems.setdefault(scene, runout.read_dem_release(dem_path))
        committed = scene_segregation(scene)
        for seg in [committed] if committed == "none" else segs:
            print("%s, %s, segregation %s, %g m cells ..." % (scene, rh, seg, cell), flush=True)
            path, how = run_case(scene, rh, seg, cell, a.work, a.rerun)
            if path is None:
                continue
            c = runout.compare(dem, [runout.read_run(path)])
            r = c["runs"][0]
            run_paths.setdefault(scene, []).append(
                ("%s%s, %g m" % (rh, "" if seg == "none" else " " + seg, cell), cell, path))
            results.append({
                "scene": scene, "dem": SCENES[scene], "rheology": rh, "segregation": seg, "cell_m": cell,
                "cells": r["cells"], "execution_s": r["execution_s"],
                "front_rms_flowing": r["front_rms_rel_flowing"], "front_err_at_stop": r["front_err_rel_at_stop"],
                "runout_err": r["runout_err_rel"], "tip_err": r["tip_err_rel"], "deposit_L2": r["deposit_L2_rel"],
                "Ci_front10": r.get("Ci_front10"), "dem_Ci_front10": c["dem"]["Ci_front10"] if "Ci_front10" in r else None,
                "dem_wall_s": c["dem"]["wall_s"], "dem_t_stop_s": c["dem"]["t_stop_s"],
                "dem_runout_m": c["dem"]["runout_m"]})
            print("  %s; front rms %.1f %% while the DEM flows, %+.1f %% at its stop, run-out %+.1f %%, tip %+.1f %%, "
                  "deposit L2 %.1f %%, solver %.0f s" % (how, 100 * r["front_rms_rel_flowing"],
                                                         100 * r["front_err_rel_at_stop"], 100 * r["runout_err_rel"],
                                                         100 * r["tip_err_rel"], 100 * r["deposit_L2_rel"],
                                                         r["execution_s"] or float("nan")), flush=True)
    json.dump(results, open(os.path.join(OUT, "results.json"), "w"), indent=1)
    plots = plot_scenes(dems, run_paths)
    write_readme(results, a, plots)
    plot(results)


def plot_scenes(dems, run_paths, cell=0.01):
    """Per scene, compare_<scene>.png: the deposit and the front of every
    run at the tutorials' cell size against the DEM's. Returns the files."""
    out = []
    for scene, runs in sorted(run_paths.items()):
        runs = [r for r in runs if abs(r[1] - cell) < 1e-12] or runs
        c = runout.compare(dems[scene], [runout.read_run(p) for _, _, p in runs])
        name = "compare_%s.png" % scene
        runout.plot(c, [lab for lab, _, _ in runs], os.path.join(OUT, name),
                            "%s against DEM %s (run-out %.3f m)" % (scene, SCENES[scene], c["dem"]["runout_m"]))
        out.append(name)
    return out


def write_readme(results, a, scene_plots=()):
    cpu = study.cpu_model()
    lines = ["# What accuracy costs for a run-out (2D releases against DEM)", "",
             "Generated by `validation/accuracyCostRelease/run --scenes %s --cells %s --rheologies %s "
             "--segregations %s%s` "
             "(this file, results.json, accuracyCost.png). Machine: %s, %d cores; solver times are rockIceFoam's "
             "ExecutionTime on one core, DEM wall times those of its run record (one core); neither is an idle-machine "
             "benchmark (in the committed run a DEM case, at times also a build, ran beside them), so the ratios "
             "are indicative within a factor of about 2."
             % (a.scenes, a.cells, a.rheologies, a.segregations, " --extra " + a.extra if a.extra else "", cpu,
                os.cpu_count() or 0), "",
             "Scenes: tutorials/release2D (bed-following 2D mesh, no-slip bed, the project's own single-phase "
             "fits) against the DEM releases of the same geometry (validation/dem/templates/release.in). "
             "Errors relative to the DEM front's travel; the front is the 0.95 quantile of the solid volume "
             "along x, on 2 cm columns, for both (compareRelease.py). 'While the DEM flows': up to the time "
             "its front has covered 99 % of its travel. The tip: the end of the deposit at least half a grain deep "
             "(solid depth), relative to the DEM tip's travel.", "",
             "| scene | rheology | segregation | cell [m] | cells | solver [s] | DEM wall [s] | front rms while "
             "flowing | front at DEM stop | run-out (end) | tip | deposit L2 | ice in the front 10 % (DEM) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        ice = "%.2f (%.2f)" % (r["Ci_front10"], r["dem_Ci_front10"]) if r.get("Ci_front10") is not None else "-"
        lines.append("| %s | %s | %s | %g | %d | %.0f | %.0f | %.1f %% | %+.1f %% | %+.1f %% | %+.1f %% | %.1f %% | %s |"
                     % (r["scene"], r["rheology"], r["segregation"], r["cell_m"], r["cells"],
                        r["execution_s"] or float("nan"), r["dem_wall_s"], 100 * r["front_rms_flowing"],
                        100 * r["front_err_at_stop"], 100 * r["runout_err"], 100 * r["tip_err"],
                        100 * r["deposit_L2"], ice))
    import numpy as np
    lines += ["", "Per scene, rheology and segregation: the run-out against the finest continuum run, the cost growth with "
              "the number of cells (exponent of solver time ~ cells^k), and the cheapest run within 5 % of the "
              "DEM's run-out:", "",
              "| scene | rheology | segregation | finest cell [m] | run-out of the others against the finest | k | "
              "cheapest within 5 % of the DEM | solver [s] | times cheaper than the DEM |",
              "|---|---|---|---|---|---|---|---|---|"]
    for sc, rh, sg in sorted({(r["scene"], r["rheology"], r["segregation"]) for r in results}):
        rs = sorted([r for r in results if (r["scene"], r["rheology"], r["segregation"]) == (sc, rh, sg)],
                    key=lambda r: r["cell_m"])
        fin = rs[0]
        others = ", ".join("%g m: %+.1f %%" % (r["cell_m"], 100 * (r["runout_err"] - fin["runout_err"]))
                           for r in rs[1:]) or "-"
        k = (np.polyfit(np.log([r["cells"] for r in rs]), np.log([r["execution_s"] for r in rs]), 1)[0]
             if len(rs) > 1 else float("nan"))
        ok = [r for r in rs if abs(r["runout_err"]) <= 0.05]
        best = min(ok, key=lambda r: r["execution_s"]) if ok else None
        lines.append("| %s | %s | %s | %g | %s | %.2f | %s | %s | %s |" % (
            sc, rh, sg, fin["cell_m"], others, k, "%g m" % best["cell_m"] if best else "none",
            "%.0f" % best["execution_s"] if best else "-",
            "%.0f" % (best["dem_wall_s"] / best["execution_s"]) if best else "-"))
    lines += ["", "![accuracy against cost](accuracyCost.png)", ""]
    for name in scene_plots:
        lines += ["![%s](%s)" % (name[:-4], name), ""]
    open(os.path.join(OUT, "README.md"), "w").write("\n".join(lines))


def plot(results):
    if not results:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    keys = sorted({(r["scene"], r["rheology"], r["segregation"]) for r in results})
    for sc, rh, sg in keys:
        rs = sorted([r for r in results if (r["scene"], r["rheology"], r["segregation"]) == (sc, rh, sg)],
                    key=lambda r: r["execution_s"])
        t = [r["execution_s"] for r in rs]
        lab = "%s %s" % (sc, rh) + ("" if sg == "none" else " " + sg)
        ax[0].loglog(t, [100 * r["front_rms_flowing"] for r in rs], "o-", label=lab)
        ax[1].loglog(t, [100 * abs(r["runout_err"]) for r in rs], "o-", label=lab)
    for s in sorted({r["scene"] for r in results}):
        w = [r["dem_wall_s"] for r in results if r["scene"] == s][0]
        for x in ax:
            x.axvline(w, color="0.6", ls=":")
    ax[0].set_ylabel("front rms error while the DEM flows [% of travel]")
    ax[1].set_ylabel("|run-out error| at the end [% of travel]")
    for x in ax:
        x.set_xlabel("solver time [s] (dotted: the DEM's wall time)")
        x.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "accuracyCost.png"), dpi=120)


if __name__ == "__main__":
    main()
