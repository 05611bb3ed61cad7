#!/usr/bin/python3
"""What accuracy costs in time.

For every flowing DEM case in validation/dem/data, the price of each step of
fidelity, measured on this machine:

- model: one-species local mu(I) with concentration-weighted coefficients
  (the older rock-ice models; mixtures only), contact-probability local
  mu(I), contact-probability NGF;
- resolution: ngfColumn with N = 10 ... 10^4 cells, uniform and
  surface-graded meshes; rockIceFoam's chute2D with 10-80 cells across the
  layer (--chute2D-sweep: 10-160);
- solver: ngfColumn, rockIceFoam 2D (hook), and the DEM itself (its wall
  time from the reference data's metadata).

Error: Theil's T and RMSLE against the DEM (over the flowing layers,
validation/rockice/metrics.py) and against the finest continuum
solution (the same model and mesh at N = 10^4). Time: ngfColumn's
in-process solve (median of repeats, -benchmark) and the whole process
(median of repeated runs, OpenFOAM start-up included). Outputs README.md
(table, cost-growth exponent, cheapest setting with T <= 0.1 and its
speed-up over DEM), results.json and plots/pareto.png.

    validation/accuracyCost/run                 # full study (chute2D 10-80 cells)
    validation/accuracyCost/run --chute2D-sweep # and rockIceFoam 10, 20, 40, 80, 160 cells (slow)
    validation/accuracyCost/run --ci --out DIR  # reduced: N = 10, 100, 1000, no timing repeats
"""
import argparse
import json
import math
import os
import shutil
import statistics
import sys
import tempfile
import time

import numpy as np
from rockice import dem, metrics, modelcases, study

HERE = os.path.dirname(os.path.abspath(__file__))

N_FULL = [10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000]
N_CI = [10, 100, 1000]
MESHES = ("uniform", "surfaceGraded")
COLORS = {"cw-local": "tab:green", "local": "tab:blue", "NGF": "tab:red",
          "local chute2D": "tab:cyan", "NGF chute2D": "tab:purple", "cw-local chute2D": "tab:olive"}
MARK = {"uniform": "o", "surfaceGraded": "s", "chute2D": "D", "chute2D 10 s": "v"}


def repeats_for(N, ci):
    return 1 if ci else int(max(5, min(2000, 2e5/N)))


def study_case(case, fits, cset, Ns, tmp, ci, proc_repeats):
    laws, notes = dem.coefficient_set(case, cset, fits)
    models = (["cw-local"] if case.species == "mixture" else []) + ["local", "NGF"]
    rows = []
    for model in models:
        for mesh in MESHES:
            fine = None
            runs = []
            for N in sorted(Ns, reverse=True):      # finest first: the reference of the rest
                d = os.path.join(tmp, f"{case.name}_{model}_{mesh}_{N}")
                modelcases.write_case(d, case, laws, model, "phi0.6", N=N, mesh=mesh)
                r = modelcases.run_ngf(d, repeats=repeats_for(N, ci), process_repeats=proc_repeats)
                if r["status"] == "error":
                    raise RuntimeError(f"ngfColumn failed on {d}:\n{r['message']}")
                row = {"case": case.name, "solver": "ngfColumn", "model": model, "mesh": mesh, "N": N,
                       "set": cset, "status": r["status"], "solve_s": r["solve_s"],
                       "process_s": r["process_s"], "repeats": repeats_for(N, ci)}
                if "profile" in r:
                    up = metrics.slab_average(case, r["profile"]["z"], r["profile"]["u"])
                    row["u_pred"] = up
                    row.update({k: v for k, v in metrics.rmsle_theil(case.u_layers, up).items()})
                    if fine is None:
                        fine = up
                    fm = metrics.rmsle_theil(fine, up)
                    row["T_fine"], row["RMSLE_fine"] = fm["T"], fm["RMSLE"]
                    row["maxrel_fine"] = float(np.max(np.abs(up - fine))/np.max(np.abs(fine))) \
                        if np.max(np.abs(fine)) > 0 else float("nan")
                runs.append(row)
            rows += sorted(runs, key=lambda r: r["N"])
    return rows, notes


CHUTE_CELLS = [10, 20, 40, 80]
CHUTE_SWEEP = [10, 20, 40, 80, 160]     # --chute2D-sweep (slow: 160 cells)


ALPHA_BOUNDS = (0.99, 1.001)    # a run is bounded when the layer's alpha.granular stays in this range
STEADY_TOL = 0.1                # ... and steady when its granular-mean velocity changed by at most
                                # this fraction over the last 20 % of the run


def bounded(r):
    """The layer's alpha.granular stayed at 1 (within ALPHA_BOUNDS): an
    incompressible granular phase that neither drained nor over-packed. A
    run outside (alpha out of [0, 1]) is broken: reported, never the finest
    reference, not in the cost exponent or the cheapest setting. So is a
    bounded run that is still not steady at its end (velocity change above
    STEADY_TOL): its time step collapsed or its profile wanders, and its u(z)
    is not the model's steady solution."""
    steady = math.isfinite(r["steady_change"]) and r["steady_change"] <= STEADY_TOL
    return ALPHA_BOUNDS[0] <= r["alpha_min"] and r["alpha_max"] <= ALPHA_BOUNDS[1] and steady


def study_chute2D(case, fits, cset, tmp, cells, ngf_rows, short_end=10.0, models=("NGF", "local")):
    """rockIceFoam's 2D chute for a DEM case: cells across the layer (run to
    30 s), and at 40 cells a shorter run (short_end s: the time-to-steady
    setting). Time = rockIceFoam's wall time. Two references for the
    discretisation error: ngfColumn's solution of the same model at the
    largest N (surface-graded; T_fine), and rockIceFoam's own finest bounded
    run of this sweep (30 s; T_fine2D; a broken run, see bounded(), is never
    the reference). The local models run with face rheology and the SIMPLEC
    coupling (rockice.modelcases.run_chute2D), which keeps them bounded on fine
    meshes."""
    laws, _ = dem.coefficient_set(case, cset, fits)
    rows = []
    for model in models:
        if model == "cw-local" and case.species != "mixture":
            continue                        # one species: the local model itself
        runs = []
        settings = [(n, 30.0) for n in sorted(cells, reverse=True)] + [(40, short_end)]
        ref = [r for r in ngf_rows if r["model"] == model and r["mesh"] == "surfaceGraded" and "u_pred" in r]
        fine = max(ref, key=lambda r: r["N"])["u_pred"] if ref else None
        for n, end in settings:
            res, why = modelcases.run_chute2D(case, laws, model, tmp, cells=n, end_time=end)
            if res is None:
                return [], why
            if res["status"] == "error":
                raise RuntimeError(f"chute2D failed on {case.name}:\n{res['message']}")
            up = metrics.slab_average(case, res["profile"]["z"], res["profile"]["u"])
            if fine is None:
                fine = up
            row = {"case": case.name, "solver": "rockIceFoam", "model": f"{model} chute2D",
                   "mesh": "chute2D" if end == 30.0 else f"chute2D {end:g} s", "N": n, "set": cset,
                   "status": res["status"], "solve_s": res["process_s"], "process_s": res["process_s"],
                   "steady_change": res["steady_change"], "steps": res["steps"], "u_pred": up,
                   "alpha_min": res["alpha_range"][0], "alpha_max": res["alpha_range"][1]}
            row["bounded"] = bounded(row)
            row.update(metrics.rmsle_theil(case.u_layers, up))
            fm = metrics.rmsle_theil(fine, up)
            row["T_fine"], row["RMSLE_fine"] = fm["T"], fm["RMSLE"]
            runs.append(row)
            print(f"    {row['model']:13s} {row['mesh']:13s} cells {n:4d}: T {row['T']:.4f} "
                  f"T_fine {row['T_fine']:.2e} wall {res['process_s']:.1f} s, "
                  f"alpha {row['alpha_min']:.3f}-{row['alpha_max']:.3f}"
                  + ("" if row["bounded"] else " BROKEN (alpha out of bounds or not steady)"), flush=True)
        # rockIceFoam's own finest bounded 30 s run: the reference of the rest
        ok = [r for r in runs if r["mesh"] == "chute2D" and r["bounded"]]
        f2 = max(ok, key=lambda r: r["N"]) if ok else None
        for r in runs:
            r["finest2D_cells"] = f2["N"] if f2 else None
            m = metrics.rmsle_theil(f2["u_pred"], r["u_pred"]) if f2 else {"T": float("nan"), "RMSLE": float("nan")}
            r["T_fine2D"], r["RMSLE_fine2D"] = m["T"], m["RMSLE"]
        rows += sorted(runs, key=lambda r: (r["mesh"], r["N"]))
    return rows, ""


def pooled(rows, cases, model, mesh, N, sel, key="u_pred", ref=None):
    rr = [r for r in rows if r["model"] == model and r["mesh"] == mesh and r["N"] == N
          and key in r and sel(cases[r["case"]])]
    if not rr:
        return None
    u = np.concatenate([cases[r["case"]].u_layers for r in rr])
    up = np.concatenate([r[key] for r in rr])
    m = metrics.rmsle_theil(u, up)
    m["max_T"] = max(r["T"] for r in rr)
    m["max_T_fine"] = max(r["T_fine"] for r in rr)
    m["cases"] = len(rr)
    m["solve_s"] = statistics.mean(r["solve_s"] for r in rr)
    m["process_s"] = statistics.mean(r["process_s"] for r in rr)
    return m


def exponent(Ns, ts, Nmin=100):
    x = np.array([n for n, t in zip(Ns, ts) if n >= Nmin and t > 0], dtype=float)
    y = np.array([t for n, t in zip(Ns, ts) if n >= Nmin and t > 0], dtype=float)
    if x.size < 2:
        return float("nan")
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def pareto(points):
    """Non-dominated (time, error) points, sorted by time."""
    pts = sorted(points, key=lambda p: (p[0], p[1]))
    front, best = [], float("inf")
    for p in pts:
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def plot(settings, dem_wall, path, group_label):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.6))
    for ax, tkey, ekey, title in ((axs[0], "solve_s", "T", "T against DEM, in-process solve time"),
                                  (axs[1], "process_s", "T", "T against DEM, whole-process time"),
                                  (axs[2], "solve_s", "T_fine", "T against the finest solution of the same solver")):
        pts = []
        for (model, mesh, N), m in settings.items():
            # T against the finest solution of the same solver: ngfColumn at
            # N = 1e4, rockIceFoam its own finest chute2D run
            e = m[ekey if ekey == "T" else ("T_fine2D_pooled" if "T_fine2D_pooled" in m else "T_fine_pooled")]
            if ekey != "T" and e == 0:
                continue            # the reference itself
            if not (e == e):
                continue
            if not m.get("bounded", True):
                # broken run (see bounded()): shown, not on the front
                ax.plot(m[tkey], max(e, 1e-7), "x", color=COLORS[model], ms=6)
                continue
            ax.plot(m[tkey], max(e, 1e-7), MARK[mesh], color=COLORS[model], mfc="none" if mesh == "uniform" else None,
                    ms=5)
            pts.append((m[tkey], max(e, 1e-7), f"{model} {mesh} N={N}"))
        if ekey == "T":
            fr = pareto(pts)
            ax.plot([p[0] for p in fr], [p[1] for p in fr], "k-", lw=1, alpha=0.6, label="Pareto front")
            if dem_wall:
                ax.axvline(dem_wall, color="0.3", ls="--", lw=1)
                ax.text(dem_wall, 0.5, "DEM wall time (the reference, T = 0) ", fontsize=7,
                        va="center", ha="right", rotation=90, transform=ax.get_xaxis_transform())
            ax.axhline(0.1, color="0.5", ls=":", lw=1, label="T = 0.1")
            ax.set_ylim(0.01, 1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time per case [s]")
        ax.set_ylabel(ekey.replace("_fine", " (vs finest)"))
        ax.set_title(title, fontsize=9)
    for model, c in COLORS.items():
        if any(k[0] == model for k in settings):
            axs[0].plot([], [], "s", color=c, label=model)
    axs[0].plot([], [], "o", mfc="none", color="k", label="ngfColumn, uniform mesh")
    axs[0].plot([], [], "s", color="k", label="ngfColumn, surface-graded mesh")
    if any("chute2D" in k[0] for k in settings):
        axs[0].plot([], [], "D", color="k", label="rockIceFoam chute2D, 30 s")
        axs[0].plot([], [], "v", color="k", label="rockIceFoam chute2D, 10 s")
        axs[0].plot([], [], "x", color="k", label="rockIceFoam broken (alpha out of bounds or not steady)")
    h, l = axs[0].get_legend_handles_labels()
    fig.legend(h, l, fontsize=7, loc="lower center", ncol=6, frameon=False)
    fig.suptitle(f"Accuracy against cost: ngfColumn N = 10 ... 1e4, rockIceFoam chute2D 10 ... "
                 f"{max([k[2] for k in settings if 'chute2D' in k[0]] or [0])} cells ({group_label}); "
                 "DEM wall time from the reference data", fontsize=10)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_cases(rows, cases, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = sorted({r["case"] for r in rows})
    nc = min(4, len(names))
    nr = (len(names) + nc - 1)//nc
    fig, axs = plt.subplots(nr, nc, figsize=(3.6*nc, 3.2*nr), squeeze=False)
    for ax, n in zip(axs.flat, names):
        for model in COLORS:
            for mesh in MARK:
                rr = sorted([r for r in rows if r["case"] == n and r["model"] == model and r["mesh"] == mesh
                             and "T" in r], key=lambda r: r["N"])
                if rr:
                    ax.plot([r["solve_s"] for r in rr], [max(r["T"], 1e-7) for r in rr],
                            "-" + MARK[mesh], color=COLORS[model], ms=3, lw=0.8,
                            mfc="none" if mesh == "uniform" else None)
        ax.axhline(0.1, color="0.5", ls=":", lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{n} (DEM {cases[n].wall_s:.0f} s)", fontsize=8)
        ax.set_xlabel("solve time [s]", fontsize=8)
        ax.set_ylabel("T vs DEM", fontsize=8)
    for ax in list(axs.flat)[len(names):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ci", action="store_true")
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--data", default=dem.DEM_DATA)
    ap.add_argument("--cases", default="*", help="case names: comma-separated globs")
    ap.add_argument("--set", default="own", choices=("own", "table1"), help="coefficient set (default own)")
    ap.add_argument("--proc-repeats", type=int, default=None, help="whole-process repeats (default 3; ci 0)")
    ap.add_argument("--chute2D", action="store_true", default=None,
                    help="also rockIceFoam's chute2D, 10-80 cells (default: on, off with --ci)")
    ap.add_argument("--no-chute2D", dest="chute2D", action="store_false")
    ap.add_argument("--chute2D-sweep", "--chute2D-fine", dest="chute2D_sweep", action="store_true",
                    help="chute2D resolution sweep 10, 20, 40, 80, 160 cells (slow: the 160-cell runs); "
                         "implies --chute2D")
    ap.add_argument("--chute2D-models", default="NGF,local",
                    help="chute2D models, in run order (default NGF,local; also cw-local: "
                         "mixture concentrationWeighted)")
    args = ap.parse_args()
    if args.proc_repeats is None:
        args.proc_repeats = 0 if args.ci else 3
    if args.chute2D is None:
        args.chute2D = args.chute2D_sweep or not args.ci
    chute_models = tuple(m for m in args.chute2D_models.split(",") if m)
    if any(m not in ("NGF", "local", "cw-local") for m in chute_models):
        sys.exit(f"--chute2D-models: NGF, local and/or cw-local, got {args.chute2D_models}")
    t0 = time.perf_counter()
    mach = study.machine()
    allc = dem.load_cases(args.data)
    fits = dem.own_fits(allc)
    cl = [c for c in dem.load_cases(args.data, args.cases) if c.flowing]
    if not cl:
        sys.exit(f"no flowing DEM case in {args.data}")
    cases = {c.name: c for c in cl}
    Ns = N_CI if args.ci else N_FULL
    tmp = tempfile.mkdtemp(prefix="accuracyCost.")
    rows, notes = [], set()
    try:
        for c in cl:
            print(f"{c.name}: {c.describe()}", flush=True)
            rr, nn = study_case(c, fits, args.set, Ns, tmp, args.ci, args.proc_repeats)
            notes |= set(nn)
            for r in rr:
                if "T" in r:
                    print(f"    {r['model']:8s} {r['mesh']:13s} N {r['N']:6d}: T {r['T']:.4f} "
                          f"T_fine {r['T_fine']:.2e} solve {r['solve_s']*1e6:9.1f} us", flush=True)
            rows += rr
            if args.chute2D and modelcases.chute2D_available()[0]:
                cc, _ = study_chute2D(c, fits, args.set, tmp,
                                      CHUTE_SWEEP if args.chute2D_sweep else CHUTE_CELLS, rr,
                                      models=chute_models)
                rows += cc
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    chute = modelcases.chute2D_available()
    Nsets = {}
    for r in rows:
        Nsets.setdefault((r["model"], r["mesh"]), set()).add(r["N"])

    mix = [c for c in cl if c.species == "mixture"]
    sel, group = ((lambda c: c.species == "mixture"), f"{len(mix)} mixture cases") if mix else \
        ((lambda c: True), f"{len(cl)} flowing cases, no mixture yet")
    settings = {}
    for (model, mesh), nset in Nsets.items():
        for N in sorted(nset):
            m = pooled(rows, cases, model, mesh, N, sel)
            if m:
                # pooled T against the finest solution (rows carry T_fine
                # against their own model's finest setting)
                rr = [r for r in rows if r["model"] == model and r["mesh"] == mesh and r["N"] == N
                      and "u_pred" in r and sel(cases[r["case"]])]
                m["T_fine_pooled"] = max(r["T_fine"] for r in rr)
                m["RMSLE_fine_pooled"] = max(r["RMSLE_fine"] for r in rr)
                m["bounded"] = all(r.get("bounded", True) for r in rr)
                if all("T_fine2D" in r for r in rr):
                    # rockIceFoam against its own finest run (worst case)
                    m["T_fine2D_pooled"] = max(r["T_fine2D"] for r in rr)
                    m["RMSLE_fine2D_pooled"] = max(r["RMSLE_fine2D"] for r in rr)
                settings[(model, mesh, N)] = m
    dem_walls = [c.wall_s for c in cl if sel(c) and math.isfinite(c.wall_s)]
    dem_wall = statistics.mean(dem_walls) if dem_walls else float("nan")
    dem_core_s = statistics.mean([c.wall_s*c.cores for c in cl if sel(c)]) if dem_walls else float("nan")

    # cost growth exponents (median over cases of the solve time)
    expo = {}
    for (model, mesh), nset in Nsets.items():
        nn = sorted(nset)
        if len(nn) < 3:
            continue
        # broken runs (see bounded()) are left out: their time is not the
        # cost of a solution
        nn = [N for N in nn if any(r.get("bounded", True) for r in rows if r["model"] == model
                                   and r["mesh"] == mesh and r["N"] == N)]
        if len(nn) < 3:
            continue
        ts = [statistics.median([r["solve_s"] for r in rows if r["model"] == model and r["mesh"] == mesh
                                 and r["N"] == N and r.get("bounded", True)]) for N in nn]
        if all(math.isfinite(t) for t in ts):
            lo = 100 if "chute2D" not in model else 20
            expo[(model, mesh)] = {"Ns": nn, "solve_s": ts, "exponent_N>=100": exponent(nn, ts, lo),
                                   "exponent_all": exponent(nn, ts, 0), "from_N": lo}

    # cheapest setting reaching T <= 0.1 (pooled, and in every case)
    def cheapest(key, crit):
        ok = [(m[key], k, m) for k, m in settings.items() if crit(m) and m.get("bounded", True)]
        return min(ok, key=lambda x: x[0]) if ok else None
    ch = {
        "pooled_solve": cheapest("solve_s", lambda m: m["T"] <= 0.1),
        "pooled_process": cheapest("process_s", lambda m: m["T"] <= 0.1),
        "every_case_solve": cheapest("solve_s", lambda m: m["max_T"] <= 0.1),
        "every_case_process": cheapest("process_s", lambda m: m["max_T"] <= 0.1),
    }
    os.makedirs(os.path.join(args.out, "plots"), exist_ok=True)
    plot(settings, dem_wall, os.path.join(args.out, "plots", "pareto.png"), group)
    plot_cases(rows, cases, os.path.join(args.out, "plots", "cases.png"))

    L = []
    w = L.append
    w("# validation/accuracyCost: what accuracy costs in time")
    w("")
    w("Generated by `validation/accuracyCost/run` (`accuracyCost.py`; do not edit by hand) from the "
      f"flowing DEM cases in `validation/dem/data/` ({len(cl)} now: {', '.join(cases)}). Re-run after "
      "new DEM cases land. `--ci --out DIR` is the reduced check (N = 10, 100, 1000, no repeats).")
    w("")
    w(f"Machine: {mach['cpu']}, {mach['cores']} cores (lscpu), load average {mach['loadavg']:.2f} at start "
      "(the DEM queue keeps one core busy). Times: ngfColumn's in-process solve, median of "
      "max(5, min(2000, 2e5/N)) solves (`-benchmark`), and the whole process (median of "
      f"{args.proc_repeats} runs, OpenFOAM start-up included); DEM: `wall_total_s` of the reference data "
      f"(serial LIGGGHTS runs, cores = 1). Study wall time {time.perf_counter() - t0:.0f} s.")
    w("")
    w(f"Coefficients: `{args.set}` set of validation/profiles"
      + (" (fallbacks: " + "; ".join(sorted(notes)) + ")" if notes else "") + "; phi = 0.6; the DEM's C_i(z).")
    w("")
    w(f"## Error against cost ({group}; errors pooled over their flowing layers)")
    w("")
    w("N is ngfColumn's cells or rockIceFoam's cells across the layer; `chute2D` runs to 30 s, "
      "`chute2D 10 s` is the shorter run (time to steady state as the setting); the chute2D time is "
      "rockIceFoam's wall time (in both time columns). T vs finest: against the finest continuum solution "
      "of the same model, ngfColumn at N = 1e4 (for ngfColumn its own mesh, for chute2D surface-graded), "
      "worst case over the cases.")
    w("")
    w("| model | mesh | N | T vs DEM | RMSLE vs DEM | worst-case T | T vs finest | RMSLE vs finest | "
      "solve [us] | process [ms] | DEM / solve | DEM / process |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (model, mesh, N), m in settings.items():
        w(f"| {model} | {mesh} | {N} | {m['T']:.4f} | {m['RMSLE']:.3f} | {m['max_T']:.4f} | "
          f"{m['T_fine_pooled']:.2e} | {m['RMSLE_fine_pooled']:.2e} | {m['solve_s']*1e6:.1f} | "
          f"{m['process_s']*1e3:.0f} | {dem_wall/m['solve_s']:.2e} | {dem_wall/m['process_s']:.2e} |")
    w(f"| DEM (reference) | - | {len(dem_walls)} runs | 0 | 0 | 0 | - | - | {dem_wall*1e6:.3g} | "
      f"{dem_wall*1e3:.3g} | 1 | 1 |")
    w("")
    w(f"DEM: mean wall time {dem_wall:.0f} s per case ({dem_core_s:.0f} core-seconds). rockIceFoam 2D: "
      + (chute[1] if not chute[0] else ("run (rows `* chute2D`)" if args.chute2D else
                                          "available, not run here (--ci or --no-chute2D)")) + ".")
    w("")
    w("## Cost growth with N (median time over the cases)")
    w("")
    w("| solver | model | mesh | times (N: time) | exponent (N >= 100; chute2D: cells >= 20) | exponent (all N) |")
    w("|---|---|---|---|---|---|")
    for (model, mesh), e in expo.items():
        solver = "rockIceFoam" if "chute2D" in model else "ngfColumn"
        unit = (lambda t: f"{t:.2f} s") if solver == "rockIceFoam" else (lambda t: f"{t*1e6:.1f} us")
        w(f"| {solver} | {model} | {mesh} | " + ", ".join(f"{N}: {unit(t)}" for N, t in zip(e["Ns"], e["solve_s"]))
          + f" | {e['exponent_N>=100']:.2f} | {e['exponent_all']:.2f} |")
    w("")
    w("The exponent is the slope of log(solve time) against log(N) (least squares); below N ~ 100 the "
      "fixed cost of a solve (reading the concentration table, the mixture law per C_i) dominates. "
      "The whole-process time is nearly flat in N: OpenFOAM's start-up dominates it.")
    w("")
    ch2 = [r for r in rows if r.get("solver") == "rockIceFoam"]
    if ch2:
        w("## rockIceFoam chute2D runs")
        w("")
        w("Per run: wall time, steps, the range of alpha.granular over the layer's cells (1 for an "
          "incompressible granular phase) and the relative change of the granular-mean velocity over the "
          "last 20 % of the run (steadiness).")
        w("")
        w("T vs finest chute2D: against rockIceFoam's own bounded 30 s run with the most cells of the "
          "same case and model (`ref` column). A run is bounded when the layer's alpha.granular stays in "
          f"[{ALPHA_BOUNDS[0]}, {ALPHA_BOUNDS[1]}] and its velocity change is at most {STEADY_TOL:g}; one "
          "outside (alpha out of [0, 1], or still not steady at its end) is **broken**: "
          "reported as measured, never the reference, left out of the cost exponent and of the cheapest "
          "setting. The local models run with `faceViscosity faceRheology` and `consistent yes` (as the "
          "local tutorials); with interpolated face viscosity and interFoam's coupling they broke at 80-160 "
          "cells (alpha.granular 0.3-1.6).")
        w("")
        w("| case | model | setting | cells | T vs DEM | RMSLE vs DEM | T vs ngfColumn (same model) | "
          "T vs finest chute2D | RMSLE vs finest chute2D | ref | wall [s] | steps | alpha min - max | "
          "velocity change |")
        w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in ch2:
            w(f"| {r['case']} | {r['model']} | {r['mesh']} | {r['N']} | {r['T']:.4f} | {r['RMSLE']:.3f} | "
              f"{r['T_fine']:.2e} | {r['T_fine2D']:.2e} | {r['RMSLE_fine2D']:.2e} | {r['finest2D_cells']} | "
              f"{r['solve_s']:.1f} | {r['steps']} | {r['alpha_min']:.3f} - {r['alpha_max']:.3f}"
              + ("" if r["bounded"] else " **broken**") + f" | {r['steady_change']:.1e} |")
        w("")
        w(f"Pooled over the {group} (the error table's settings): rockIceFoam against wall time, "
          "30 s runs.")
        w("")
        w("| model | cells | T vs DEM | RMSLE vs DEM | T vs finest chute2D | T vs finest ngfColumn | "
          "wall [s] (mean) | bounded |")
        w("|---|---|---|---|---|---|---|---|")
        for (model, mesh, N), m in settings.items():
            if mesh == "chute2D":
                w(f"| {model} | {N} | {m['T']:.4f} | {m['RMSLE']:.3f} | {m.get('T_fine2D_pooled', float('nan')):.2e} | "
                  f"{m['T_fine_pooled']:.2e} | {m['process_s']:.1f} | {'yes' if m['bounded'] else '**no**'} |")
        w("")
    w("## Cheapest setting reaching T <= 0.1")
    w("")
    for key, lab in (("pooled_solve", "pooled T, by in-process solve time"),
                     ("pooled_process", "pooled T, by whole-process time"),
                     ("every_case_solve", "T in every case, by in-process solve time"),
                     ("every_case_process", "T in every case, by whole-process time")):
        c = ch[key]
        if c is None:
            ek = "T" if "pooled" in key else "max_T"
            tk = "solve_s" if "solve" in key else "process_s"
            # the cheapest of the settings within 1 % of the best error
            emin = min(m[ek] for m in settings.values())
            best = min(((k, m) for k, m in settings.items() if m[ek] <= 1.01*emin), key=lambda kv: kv[1][tk])
            w(f"- {lab}: **no setting reaches it**; the cheapest within 1 % of the best error: "
              f"{best[0][0]} {best[0][1]} N = {best[0][2]} with T = {best[1][ek]:.3f} "
              "(the gap is the model's or the coefficients', not the resolution's: see T vs finest).")
        else:
            t, (model, mesh, N), m = c
            tt = f"{t*1e6:.0f} us" if "solve" in key else f"{t*1e3:.0f} ms"
            w(f"- {lab}: **{model}, {mesh}, N = {N}**: T = {m['T']:.3f} (worst case {m['max_T']:.3f}), "
              f"{tt}, **{dem_wall/t:.2g} times cheaper than the DEM** ({dem_wall:.0f} s).")
    w("")
    w("Per case (each case's own T; times of that case):")
    w("")
    w("| case | DEM wall [s] | cheapest by solve time | T | solve | DEM / solve | cheapest by process time | T | "
      "process | DEM / process |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for name, c in cases.items():
        rr = [r for r in rows if r["case"] == name and "T" in r and r["T"] <= 0.1 and r.get("bounded", True)]
        cell = []
        for tk in ("solve_s", "process_s"):
            if rr:
                b = min(rr, key=lambda r: r[tk])
                tt = f"{b[tk]*1e6:.1f} us" if tk == "solve_s" and b["solver"] == "ngfColumn" else f"{b[tk]:.3g} s"
                cell.append(f"{b['model']} {b['mesh']} N = {b['N']} | {b['T']:.3f} | {tt} | {c.wall_s/b[tk]:.2g}")
            else:
                best = min((r for r in rows if r["case"] == name and "T" in r), key=lambda r: r["T"])
                cell.append(f"none reaches T <= 0.1 (best {best['model']} {best['mesh']} N = {best['N']}) | "
                            f"{best['T']:.3f} | - | -")
        w(f"| {name} | {c.wall_s:.0f} | {cell[0]} | {cell[1]} |")
    w("")
    w("## Plots")
    w("")
    w("- `plots/pareto.png`: T against wall time of every setting (pooled), the Pareto front, T = 0.1 and "
      "the DEM's wall time; right: T against the finest solution (discretisation error).")
    w("- `plots/cases.png`: T against solve time per case.")
    w("")
    open(os.path.join(args.out, "README.md"), "w").write("\n".join(L) + "\n")
    res = {"machine": mach, "ci": args.ci, "set": args.set, "group": group, "dem_wall_mean_s": dem_wall,
           "rows": [{k: v for k, v in r.items() if k != "u_pred"} for r in rows],
           "settings": {f"{k[0]} | {k[1]} | {k[2]}": v for k, v in settings.items()},
           "exponents": {f"{k[0]} | {k[1]}": v for k, v in expo.items()},
           "cheapest": {k: (None if v is None else {"time_s": v[0], "setting": list(v[1]),
                                                    "T": v[2]["T"], "max_T": v[2]["max_T"],
                                                    "dem_over_time": dem_wall/v[0]})
                        for k, v in ch.items()}}
    json.dump(res, open(os.path.join(args.out, "results.json"), "w"), indent=1,
              default=lambda o: o.tolist() if isinstance(o, np.ndarray) else float(o))
    print(f"wrote {os.path.join(dem.rel(args.out), 'README.md')} ({time.perf_counter() - t0:.1f} s)")


if __name__ == "__main__":
    main()
