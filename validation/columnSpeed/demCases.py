#!/usr/bin/python3
"""ngfColumn against scipy's solve_bvp on the DEM validation cases: the
protocol of benchmark.py (a converged ngfColumn reference at
N = 32000; ngfColumn at N = 400 and 4000 timed in-process and as a whole
process; solve_bvp from loose to tight tolerance, timed and scored by its
max error in u against the reference; the speed ratio at matched accuracy),
on

- every flowing DEM reference case in validation/dem/data, with the DEM's
  own C_i(z) table, theta, species and H (validation/rockice/modelcases.py
  writes the ngfColumn case; the own coefficient set, phi = 0.6, uniform mesh);
- sharp concentration profiles where solve_bvp struggles: a one-slab
  transition (the synthetic segregated creeping layer of the validation
  test) and a sharp step with large rocks (R = 2).

Each case also reports both solvers' Theil's T against the DEM where there
is DEM data, so that "matched accuracy" can be read against the model
error that matters, and the strictly matched comparison of benchmark.py
(the cheapest ngfColumn, plain or -richardson, at least as accurate as
solve_bvp's loosest converged tolerance).

    validation/columnSpeed/runDem [--quick] [--cases GLOB]

Writes resultsDem.md and resultsDem.json beside this script (not with --quick).
"""
import argparse
import json
import os
import shutil
import tempfile

import numpy as np

import benchmark as bm
from rockice import dem, metrics, modelcases
from rockice.reference import Column

HERE = os.path.dirname(os.path.abspath(__file__))


class _Synthetic:
    """Enough of a DemCase for write_case and the solve_bvp column."""

    def __init__(self, name, theta, R, zeta, Ci, H=0.1, dS=0.005):
        self.name, self.theta, self.R, self.H, self.dS = name, theta, R, H, dS
        self.d_r = dS*max(R, 1)
        self.d_i = self.d_r/R
        self.rho_r, self.rho_i, self.g = 2500.0, 1000.0, 9.81
        self.Ci = float(np.mean(Ci))
        self.mu_con = {"rr": 0.6, "ii": 0.01, "ri": 0.01}
        self._table = (np.asarray(zeta, float), np.asarray(Ci, float))
        self.species = "mixture"
        self.flowing = False            # no DEM data to score against

    def table(self, key, positive=False):
        assert key == "C_i"
        return self._table

    def describe(self):
        return f"synthetic, theta {self.theta:g}, R {self.R:g}"


def synthetic_cases():
    z = np.array([0.065, 0.165, 0.265, 0.365, 0.465, 0.565, 0.665, 0.765, 0.865, 0.965])
    creep = np.where(z < 0.45, 0.3, 0.95)
    creep[4] = 0.625
    # a step over 1e-3 H (a near-discontinuity in a table) with large rocks
    zs = np.array([0.0, 0.4995, 0.5005, 1.0])
    return [_Synthetic("synCreepOneSlab", 16, 0.7, z, creep),
            _Synthetic("synStepR2", 20, 2.0, zs, [0.2, 0.2, 0.9, 0.9])]


def column_for(case, laws):
    zt, ct = case.table("C_i")
    kw = dict(theta_deg=case.theta, H=case.H, rock=(case.d_r, case.rho_r), ice=(case.d_i, case.rho_i),
              laws=laws, lam=modelcases.LAMBDA, phi=modelcases.PHI_PAPER, g=case.g)
    if case.species == "mixture":
        kw["table"] = (zt*case.H, ct)
    else:
        kw["Ci"] = case.Ci
    return Column(**kw)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run), nothing written")
    ap.add_argument("--cases", default="*", help="DEM case names: comma-separated globs")
    ap.add_argument("--no-synthetic", action="store_true")
    args = ap.parse_args()
    rep400, rep4000, runs, bvp_rep = (20000, 2000, 30, 5) if not args.quick else (500, 50, 3, 1)
    tols = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
    allc = dem.load_cases()
    fits = dem.own_fits(allc)
    cases = [c for c in dem.load_cases(pattern=args.cases) if c.flowing]
    if not args.no_synthetic:
        cases += synthetic_cases()
    results = {"machine": bm.machine(), "cases": {}}
    print("machine:", results["machine"]["cpu"], flush=True)
    tmp = tempfile.mkdtemp()
    bm.snapshot_build(tmp)
    try:
        for c in cases:
            print(f"case {c.name}: {c.describe()}", flush=True)
            laws, notes = dem.coefficient_set(c, "table1" if isinstance(c, _Synthetic) else "own", fits)
            case = modelcases.write_case(os.path.join(tmp, c.name), c, laws, "NGF", "phi0.6", N=400, mesh="uniform")
            bm.sh(["ngfColumn", "-case", case, "-nCells", "32000", "-quiet"])
            zref, uref = bm.read_profile(case)
            r = {"reference": "ngfColumn N = 32000", "describe": c.describe(), "ngfColumn": {},
                 "laws": laws, "notes": notes}
            for N, rep in ((400, rep400), (4000, rep4000)):
                bm.sh(["ngfColumn", "-case", case, "-nCells", str(N), "-quiet",
                       "-output", f"postProcessing/N{N}"])
                z, u = bm.read_profile(case, f"postProcessing/N{N}")
                e = bm.max_error(z, u, zref, uref)
                t_in = bm.ngf_inprocess(case, N, rep)
                t_proc = bm.ngf_process(case, N, runs)
                v = {"error": e, "solve_s": t_in, "process_s": t_proc, "repeats": rep}
                if c.flowing:
                    v["T_dem"] = metrics.rmsle_theil(c.u_layers, metrics.slab_average(c, z, u))["T"]
                r["ngfColumn"][N] = v
                print(f"    ngfColumn N {N}: solve {t_in*1e6:.1f} us, process "
                      f"{t_proc*1e3 if t_proc else float('nan'):.1f} ms, error {e:.2e}", flush=True)
            col = column_for(c, laws)
            target = r["ngfColumn"][400]["error"]
            # every tolerance (target -1: never 'matched' inside bvp_study), so
            # that the failures at tight tolerances are on record
            r["solve_bvp"] = bm.bvp_study(col, zref, uref, tols, bvp_rep, -1.0)
            if c.flowing:
                # matched in what the validation needs: T against the DEM within
                # 1e-3 of the converged T (ngfColumn N = 32000)
                T_ref = metrics.rmsle_theil(c.u_layers, metrics.slab_average(c, zref, uref))["T"]
                zz = np.linspace(0, c.H, 4001)
                for b in r["solve_bvp"]:
                    sol = col.solve(b["tol"])
                    b["T_dem"] = metrics.rmsle_theil(c.u_layers, metrics.slab_average(c, zz, sol.sol(zz)[2]))["T"]
                coarse = {}
                for N in (10, 20, 50, 100, 200, 400):
                    bm.sh(["ngfColumn", "-case", case, "-nCells", str(N), "-quiet",
                           "-output", f"postProcessing/N{N}"])
                    z, u = bm.read_profile(case, f"postProcessing/N{N}")
                    T = metrics.rmsle_theil(c.u_layers, metrics.slab_average(c, z, u))["T"]
                    if abs(T - T_ref) < 1e-3:
                        coarse = {"N": N, "T_dem": T, "solve_s": bm.ngf_inprocess(case, N, rep400)}
                        break
                okT = [b for b in r["solve_bvp"] if b["status"] == 0 and abs(b["T_dem"] - T_ref) < 1e-3]
                r["T_ref"] = T_ref
                r["matched_T"] = None if not (coarse and okT) else {
                    "N": coarse["N"], "ngf_s": coarse["solve_s"], "tol": okT[0]["tol"], "bvp_s": okT[0]["time_s"],
                    "ratio": okT[0]["time_s"]/coarse["solve_s"]}
            ok = [b for b in r["solve_bvp"] if b["status"] == 0 and b["error"] <= target]
            n400 = r["ngfColumn"][400]
            r["matched"] = None if not ok else {
                "tol": ok[0]["tol"], "bvp_s": ok[0]["time_s"], "ratio_vs_solve": ok[0]["time_s"]/n400["solve_s"],
                "ratio_vs_process": ok[0]["time_s"]/n400["process_s"] if n400["process_s"] else None}
            r["failed_tols"] = [b["tol"] for b in r["solve_bvp"] if b["status"] != 0]
            # strictly matched: the cheapest ngfColumn (plain, -richardson)
            # as accurate as solve_bvp's loosest converged tolerance
            r["reference_error"] = bm.reference_error(case, uref)
            r["ladder"] = bm.ngf_ladder(case, zref, uref, args.quick)
            r["strict"] = bm.strictly_matched(r["ladder"], r["solve_bvp"])
            results["cases"][c.name] = r
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    m = results["machine"]
    L = ["# ngfColumn against solve_bvp on the DEM validation cases", "",
         "Generated by `validation/columnSpeed/runDem` (`demCases.py`, the protocol of `benchmark.py`): "
         "reference ngfColumn N = 32000; error = max |u - u_ref| / u_ref(H); ngfColumn times are the "
         "in-process solve (median of 20000 / 2000 solves) and the whole process (hyperfine median); "
         "solve_bvp times are medians of 5 solves (a failed solve is not repeated); ratio at matched "
         "accuracy = the loosest converged solve_bvp tolerance whose error is at most ngfColumn's at "
         "N = 400. T vs DEM: Theil's T of the profile against the DEM case (blank for synthetic cases); "
         "'T vs DEM matched': the coarsest ngfColumn N (of 10 ... 400) and the loosest converged solve_bvp "
         "tolerance whose T is within 1e-3 of the converged T, i.e. equally accurate for the validation. "
         "Every tolerance 1e-2 ... 1e-8 is run, so that solve_bvp's failures are on record.", "",
         f"Machine: {m['cpu']}, {m['cores']} cores; load average at start {m['loadavg_at_start'][0]:.2f} "
         "(one core runs the DEM queue).", "",
         "| case | solver | setting | max error of u / u_s | T vs DEM | time |",
         "|---|---|---|---|---|---|"]
    for name, r in results["cases"].items():
        for N, v in r["ngfColumn"].items():
            proc = f", process {v['process_s']*1e3:.1f} ms" if v["process_s"] else ""
            L.append(f"| {name} | ngfColumn | N = {N} | {v['error']:.2e} | "
                     f"{v.get('T_dem', float('nan')):.4f} | solve {v['solve_s']*1e6:.1f} us{proc} |"
                     .replace("| nan |", "| |"))
        for b in r["solve_bvp"]:
            err = f"{b['error']:.2e}" + ("" if b["status"] == 0 else f" (failed: {b['message']})")
            L.append(f"| {name} | solve_bvp | tol = {b['tol']:.0e} | {err} | "
                     f"{b.get('T_dem', float('nan')):.4f} | {b['time_s']*1e3:.1f} ms |".replace("| nan |", "| |"))
        mm = r["matched"]
        if mm:
            L.append(f"| {name} | **ratio** | solve_bvp tol {mm['tol']:.0e} vs ngfColumn N = 400 | matched | | "
                     f"**{mm['ratio_vs_solve']:.0f}x** (solve), "
                     + (f"{mm['ratio_vs_process']:.1f}x (whole process) |" if mm["ratio_vs_process"] else "|"))
        else:
            L.append(f"| {name} | ratio | no converged solve_bvp tolerance reached ngfColumn's N = 400 error "
                     f"(failed at {', '.join('%.0e' % t for t in r['failed_tols']) or 'none'}); ngfColumn "
                     f"converges (N = 400 -> 4000: error {r['ngfColumn'][400]['error']:.1e} -> "
                     f"{r['ngfColumn'][4000]['error']:.1e}) | | | |")
        if r["failed_tols"] and mm:
            L.append(f"| {name} | solve_bvp failures | tol {', '.join('%.0e' % t for t in r['failed_tols'])} | "
                     "see rows above | | |")
        mt = r.get("matched_T")
        if mt:
            L.append(f"| {name} | **ratio, T vs DEM matched** | ngfColumn N = {mt['N']} ({mt['ngf_s']*1e6:.1f} us) "
                     f"vs solve_bvp tol {mt['tol']:.0e} ({mt['bvp_s']*1e3:.1f} ms): both within 1e-3 of the "
                     f"converged T = {r['T_ref']:.4f} | | | **{mt['ratio']:.0f}x** |")
    L += bm.strict_lines(results["cases"])
    text = "\n".join(L) + "\n"
    print(text)
    if not args.quick:
        json.dump(results, open(os.path.join(HERE, "resultsDem.json"), "w"), indent=1,
                  default=lambda o: o.tolist() if isinstance(o, np.ndarray) else float(o))
        open(os.path.join(HERE, "resultsDem.md"), "w").write(text)


if __name__ == "__main__":
    main()
