#!/usr/bin/python3
"""ngfColumn against scipy's solve_bvp (the paper's method), side by side.

Run through ./run (which sources etc/bashrc). For each case: a converged
reference (ngfColumn, N = 32000), then ngfColumn at N = 400 and 4000 timed
in-process (-benchmark: median of many solves) and as a whole process
(hyperfine), and solve_bvp over a range of tolerances, each timed (median of
repeats) and scored by its max error in u against the reference. The speed
ratio is taken at matched accuracy: the loosest solve_bvp tolerance whose
error is no larger than ngfColumn's at N = 400.

Strictly matched accuracy (the other direction): for the loosest converged
solve_bvp tolerance, the cheapest ngfColumn setting whose error is no
larger than solve_bvp's, from a ladder of N, plain and with -richardson
(Richardson extrapolation of N and 2N, granularCore::richardsonColumn; its
time includes both solves). Errors against the same reference, times
in-process medians in the same run. The reference's own error is estimated
as its difference from the Richardson extrapolation of 16000 and 32000.
The ladder runs as one ngfColumn -batch process per case (one HDF5 file,
one group per N); its in-process times are the solve of a set-up column
(the solver's tables built once) and, beside it, a new solver's set-up with
its solve.

Before and after: the in-process solve time per cell against the numbers of
resultsBefore.json (ngfColumn before its solve was tabulated, the same
benchmark in an earlier run). Process against batch: the whole-process cost
of one column (hyperfine, N = 400) against the cost per column of one
-batch process over a sweep of SWEEP_COLUMNS slopes at N = 400 (hyperfine,
with and without writing its HDF5 file), and the marginal cost of a column
in a batch (the difference of SWEEP_COLUMNS_LARGE and SWEEP_COLUMNS slopes).
"""
import argparse
import csv
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import tempfile
import time
import warnings

import numpy as np
from rockice.reference import ICE_ICE, ROCK_ROCK, Column

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TUTORIAL = os.path.join(ROOT, "tutorials", "ngfColumn", "segregatedCreep")
# copies a case as committed, without what a user's run left in it
COPY_CASE = os.path.join(ROOT, "applications", "utilities", "scripts", "rockIceCopyCase")

CASES = {
    # name: (foamDictionary edits, Column arguments)
    "segregatedCreep": (
        [],
        dict(theta_deg=16, H=0.1, rock=(0.005, 2500), ice=(0.0071429, 1000),
             step=(0.05, 0.3, 0.95)),
    ),
    "wellMixed": (
        [("constant/granularProperties", "species/ice/d", "0.005"),
         ("system/ngfColumnDict", "theta", "20"),
         ("system/ngfColumnDict", "concentration/type", "uniform"),
         ("system/ngfColumnDict", "concentration/value", "0.5")],
        dict(theta_deg=20, H=0.1, rock=(0.005, 2500), ice=(0.005, 1000), Ci=0.5),
    ),
}


def sh(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw).stdout


def make_case(tmp, name, edits):
    dst = os.path.join(tmp, name)
    subprocess.run([COPY_CASE, TUTORIAL, dst], check=True)
    for f, key, value in edits:
        sh(["foamDictionary", "-entry", key, "-set", value, os.path.join(dst, f)])
    return dst


def read_profile(case, sub="postProcessing/ngfColumn"):
    path = os.path.join(case, sub, "profile.csv")
    rows = [r for r in open(path) if not r.startswith("#")]
    t = list(csv.DictReader(rows))
    return np.array([float(r["z"]) for r in t]), np.array([float(r["u"]) for r in t])


def max_error(z, u, zref, uref):
    return float(np.max(np.abs(u - np.interp(z, zref, uref)))/uref[-1])


def ngf_inprocess_both(case, N, repeats, extra=()):
    """In-process medians [s]: the solve, and a new solver's set-up with
    its solve"""
    out = sh(["ngfColumn", "-case", case, "-nCells", str(N), "-benchmark", str(repeats),
              "-noWrite", "-quiet", *extra])
    solve = float(re.search(r"Solve time: ([0-9.eE+-]+) us", out).group(1))*1e-6
    setup = re.search(r"Set-up and solve time: ([0-9.eE+-]+) us", out)
    return solve, float(setup.group(1))*1e-6 if setup else None


def ngf_inprocess(case, N, repeats, extra=()):
    """In-process median of the solve [s]"""
    return ngf_inprocess_both(case, N, repeats, extra)[0]


def hyperfine_median(command, runs, js):
    """Median wall time [s] of a command (hyperfine), or None without it"""
    if not shutil.which("hyperfine"):
        return None
    sh(["hyperfine", "--runs", str(runs), "--warmup", "3", "-N", "--export-json", js, command])
    return json.load(open(js))["results"][0]["median"]


def ngf_process(case, N, runs):
    return hyperfine_median(f"ngfColumn -case {case} -nCells {N} -noWrite -quiet", runs,
                            os.path.join(case, f"hyperfine{N}.json"))


def write_batch(case, name, entries):
    """system/<name> of the case: a batch dictionary of entries
    (group -> {key: value or list})"""
    def value(v):
        return "(" + " ".join(str(x) for x in v) + ")" if isinstance(v, (list, tuple)) else str(v)
    lines = ["FoamFile { version 2.0; format ascii; class dictionary; object %s; }" % name,
             'output "postProcessing/%s.h5";' % name, "columns", "{"]
    for group, keys in entries.items():
        lines.append("    %s { %s }" % (group, " ".join(f"{k} {value(v)};" for k, v in keys.items())))
    lines.append("}")
    open(os.path.join(case, "system", name), "w").write("\n".join(lines) + "\n")
    return f"system/{name}"


def read_batch(case, name):
    """Groups of a batch file: name -> (z, u, attributes)"""
    import h5py
    out = {}
    with h5py.File(os.path.join(case, "postProcessing", name + ".h5")) as f:
        for g in f:
            attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f[g].attrs.items()}
            out[g] = (f[g]["z"][:], f[g]["u"][:], attrs) if "z" in f[g] else (None, None, attrs)
    return out


# Slopes of the process-against-batch sweeps (N = 400): two sizes, so that
# the cost of one more column in a batch shows apart from the start-up
SWEEP_COLUMNS = 100
SWEEP_COLUMNS_LARGE = 1000


def sweep_cost(case, theta_deg, runs):
    """Cost per column [s] of one process per column against one -batch
    process over SWEEP_COLUMNS slopes about theta_deg (hyperfine medians),
    and the marginal cost of a column from SWEEP_COLUMNS_LARGE slopes"""
    res = {"columns": SWEEP_COLUMNS, "columns_large": SWEEP_COLUMNS_LARGE, "nCells": 400,
           "theta_deg": [theta_deg - 1, theta_deg + 1], "process_s": ngf_process(case, 400, runs)}
    total = {}
    for n in (SWEEP_COLUMNS, SWEEP_COLUMNS_LARGE):
        thetas = [round(theta_deg - 1 + 2*k/(n - 1), 5) for k in range(n)]
        batch = write_batch(case, f"sweepBatch{n}", {"sweep": {"theta": thetas, "nCells": 400}})
        for key, extra in (("noWrite", " -noWrite"), ("write", "")):
            total[n, key] = hyperfine_median(f"ngfColumn -case {case} -batch {batch} -quiet{extra}",
                                             max(3, runs//3), os.path.join(case, f"hyperfine_{n}{key}.json"))
    for key in ("noWrite", "write"):
        t, tl = total[SWEEP_COLUMNS, key], total[SWEEP_COLUMNS_LARGE, key]
        res[f"batch_{key}_s"] = t/SWEEP_COLUMNS if t else None
        res[f"marginal_{key}_s"] = (tl - t)/(SWEEP_COLUMNS_LARGE - SWEEP_COLUMNS) if t and tl else None
    return res


def bvp_study(col, zref, uref, tols, repeats, target):
    """solve_bvp from loose to tight tolerance, until one tolerance beyond
    the first that matches the target error (or the list ends)."""
    rows = []
    matched = False
    for tol in tols:
        if matched:
            break
        times, sol = [], None
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for _ in range(repeats):
                t0 = time.perf_counter()
                sol = col.solve(tol)
                times.append(time.perf_counter() - t0)
                if not sol.success:
                    break   # a failure is not repeated
        row = {"tol": tol, "time_s": statistics.median(times), "status": int(sol.status),
               "message": sol.message, "nodes": int(sol.x.size)}
        # scored even when solve_bvp reports failure (it stops at max_nodes
        # on a C_i step while its profile is already accurate); only a
        # converged solve counts for the matched-accuracy ratio
        row["error"] = max_error(zref, sol.sol(zref)[2], zref, uref)
        matched = sol.success and row["error"] <= target
        rows.append(row)
        print(f"    solve_bvp tol {tol:.0e}: {row['time_s']*1e3:9.2f} ms, "
              f"error {row['error']:.2e}" + ("" if sol.success else " FAILED: " + sol.message),
              flush=True)
    return rows


# N in steps of sqrt(2) (the matched N is at most 1.41x the needed one)
LADDER = {"plain": ((), [int(round(100*2**(k/2))) for k in range(13)]),        # 100 ... 6400
          "richardson": (("-richardson",), [int(round(20*2**(k/2))) for k in range(11)])}   # 20 ... 640


def ladder_repeats(quick):
    """In-process repeats of every ladder setting (one -batch process)"""
    return 20 if quick else 5000


def ngf_ladder(case, zref, uref, quick):
    """ngfColumn over LADDER (plain and -richardson), one -batch process:
    error against the reference and in-process times of each N"""
    entries = {method: dict({"nCells": Ns}, **({"richardson": "true"} if extra else {}))
               for method, (extra, Ns) in LADDER.items()}
    batch = write_batch(case, "ladderBatch", entries)
    sh(["ngfColumn", "-case", case, "-batch", batch, "-benchmark", str(ladder_repeats(quick)),
        "-quiet"])
    groups = read_batch(case, "ladderBatch")
    out = {}
    for method, (extra, Ns) in LADDER.items():
        rows = []
        for k, N in enumerate(Ns):
            z, u, a = groups[f"{method}_{k:0{len(str(len(Ns) - 1))}d}"]
            assert int(a["nCells"]) == N
            rows.append({"N": N, "error": max_error(z, u, zref, uref),
                         "solve_s": float(a["solveTime_us"])*1e-6,
                         "setup_solve_s": float(a["setupSolveTime_us"])*1e-6})
        out[method] = rows
    return out


def strictly_matched(ladder, bvp_rows):
    """For the loosest converged solve_bvp tolerance: the cheapest ladder
    setting of each method with an error no larger than solve_bvp's"""
    conv = [b for b in bvp_rows if b["status"] == 0]
    if not conv:
        return None
    b = conv[0]
    res = {"tol": b["tol"], "bvp_error": b["error"], "bvp_s": b["time_s"]}
    for method, rows in ladder.items():
        ok = [r for r in rows if r["error"] <= b["error"]]
        if ok:
            m = min(ok, key=lambda r: r["solve_s"])
            res[method] = dict(m, ratio=b["time_s"]/m["solve_s"],
                               ratio_setup=b["time_s"]/m["setup_solve_s"])
        else:
            res[method] = None
    return res


def reference_error(case, uref):
    """max |u_32000 - u_R(16000, 32000)| / u(H): the reference's own error"""
    sh(["ngfColumn", "-case", case, "-nCells", "16000", "-quiet", "-richardson",
        "-output", "postProcessing/refRichardson"])
    z, u = read_profile(case, "postProcessing/refRichardson")
    return float(np.max(np.abs(u - uref[::2]))/uref[-1])


def strict_lines(cases):
    """Markdown lines of the strictly matched comparison (plain ngfColumn
    and -richardson against solve_bvp) and of the error ladder; cases:
    name -> result with 'strict', 'ladder' and 'reference_error'."""
    lines = []
    lines += ["", "Strictly matched accuracy: the loosest converged solve_bvp tolerance against the cheapest "
              "ngfColumn setting whose max error is no larger (N from "
              + ", ".join(str(n) for n in LADDER["plain"][1]) + "; with -richardson N from "
              + ", ".join(str(n) for n in LADDER["richardson"][1]) + ", the extrapolation of N and 2N, "
              "timed with both solves). In-process medians, the same run, errors against the same reference "
              "(ngfColumn N = 32000; its own error, estimated against the Richardson extrapolation of 16000 "
              "and 32000, in the last column). Time and ratio: the solve of a set-up column; in brackets, a new "
              "solver's set-up (its tables) with its solve.", "",
              "| case | solve_bvp tol | solve_bvp error | solve_bvp time | ngfColumn N (error, time) | ratio | "
              "ngfColumn -richardson N (error, time) | ratio | reference error |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name, r in cases.items():
        m = r["strict"]
        if not m:
            best = {k: min(v, key=lambda x: x["error"]) for k, v in r["ladder"].items()}
            lines.append(f"| {name} | none converged | | | plain N = {best['plain']['N']}: "
                         f"{best['plain']['error']:.1e} | - | N = {best['richardson']['N']}: "
                         f"{best['richardson']['error']:.1e} | - | {r['reference_error']:.1e} |")
            continue
        cell = lambda x: ("none in the ladder | -" if x is None else
                          f"{x['N']} ({x['error']:.1e}, {x['solve_s']*1e6:.1f} us [{x['setup_solve_s']*1e6:.1f} us]) | "
                          f"**{x['ratio']:.0f}x** [{x['ratio_setup']:.0f}x]")
        lines.append(f"| {name} | {m['tol']:.0e} | {m['bvp_error']:.1e} | {m['bvp_s']*1e3:.1f} ms | "
                     f"{cell(m['plain'])} | {cell(m['richardson'])} | {r['reference_error']:.1e} |")
    allN = sorted({n for v in LADDER.values() for n in v[1]})
    lines += ["", "Error against N (max |u - u_ref| / u_ref(H); in-process solve time):", "",
              "| case | method | " + " | ".join(f"N = {n}" for n in allN) + " |"]
    lines.append("|---|---|" + "---|"*len(allN))
    for name, r in cases.items():
        for method, rows in r["ladder"].items():
            d = {x["N"]: x for x in rows}
            lines.append(f"| {name} | {method} | " + " | ".join(
                f"{d[n]['error']:.1e} ({d[n]['solve_s']*1e6:.1f} us)" if n in d else "" for n in allN) + " |")
    return lines


def before_after_lines(cases, machine):
    """Markdown lines: in-process solve time per cell against
    resultsBefore.json, the matched-accuracy ratio before and after, and
    one process per column against one -batch process"""
    here = os.path.dirname(os.path.abspath(__file__))
    before = json.load(open(os.path.join(here, "resultsBefore.json")))
    bm = before["machine"]
    lines = ["", f"Before and after: in-process solve time per cell (median), this run against "
             f"resultsBefore.json (ngfColumn at commit {before['commit']}, before its solve was tabulated; "
             f"{bm['cpu']}, {bm['cores']} cores, load average {bm['loadavg_at_start'][0]:.2f} at its start; "
             f"this run {machine['loadavg_at_start'][0]:.2f}: the machine is shared, so absolute times of "
             "the two runs differ also by load, and the ratio to solve_bvp of the same run is the fairer "
             "comparison). After: the solve of a set-up column, and a new solver's set-up with its solve.", "",
             "| case | N | before: solve (per cell) | after: solve (per cell) | after: set-up + solve (per cell) | "
             "speed-up of the solve |", "|---|---|---|---|---|---|"]
    for name, r in cases.items():
        old = {x["N"]: x for x in before["cases"][name]["ladder"]["plain"]}
        for x in r["ladder"]["plain"]:
            if x["N"] not in old or x["N"] not in (100, 400, 1131, 6400):
                continue
            o, N = old[x["N"]], x["N"]
            lines.append(f"| {name} | {N} | {o['solve_s']*1e6:.1f} us ({o['solve_s']/N*1e9:.0f} ns) | "
                         f"{x['solve_s']*1e6:.1f} us ({x['solve_s']/N*1e9:.0f} ns) | "
                         f"{x['setup_solve_s']*1e6:.1f} us ({x['setup_solve_s']/N*1e9:.0f} ns) | "
                         f"{o['solve_s']/x['solve_s']:.1f}x |")
    lines += ["", "Strictly matched accuracy, plain ngfColumn (no -richardson), before and after:", "",
              "| case | before: N, ratio | after: N, ratio (solve) | after: ratio (set-up + solve) |",
              "|---|---|---|---|"]
    for name, r in cases.items():
        o, m = before["cases"][name]["strict"], r["strict"]
        if not (o and o.get("plain") and m and m.get("plain")):
            lines.append(f"| {name} | - | - | - |")
            continue
        lines.append(f"| {name} | {o['plain']['N']}, {o['plain']['ratio']:.0f}x | "
                     f"{m['plain']['N']}, **{m['plain']['ratio']:.0f}x** | {m['plain']['ratio_setup']:.0f}x |")
    lines += ["", f"Process against batch: the cost of one column (N = 400) as its own ngfColumn process, "
              f"against one ngfColumn -batch process over {SWEEP_COLUMNS} slopes (hyperfine medians of the "
              "whole process; per column: its time over the number of columns; the batch reads the case once, "
              "sets up and solves every column, and writes one HDF5 file). Marginal: one more column, from "
              f"the difference of the {SWEEP_COLUMNS_LARGE}- and {SWEEP_COLUMNS}-column batches.", "",
              f"| case | slopes [deg] | process per column | batch of {SWEEP_COLUMNS}, per column: no file, "
              "writing | marginal column: no file, writing | process / batch (writing) |",
              "|---|---|---|---|---|---|"]
    for name, r in cases.items():
        c = r.get("sweep")
        if not c or not c["process_s"]:
            continue
        lines.append(f"| {name} | {c['theta_deg'][0]:g}-{c['theta_deg'][1]:g} | {c['process_s']*1e3:.1f} ms | "
                     f"{c['batch_noWrite_s']*1e3:.2f} ms, {c['batch_write_s']*1e3:.2f} ms | "
                     f"{c['marginal_noWrite_s']*1e3:.3f} ms, {c['marginal_write_s']*1e3:.3f} ms | "
                     f"{c['process_s']/c['batch_write_s']:.0f}x |")
    return lines


def snapshot_build(tmp):
    """Run a private copy of ngfColumn and the project's libraries, so that a
    rebuild while the benchmark runs can neither crash nor change it."""
    bindir, libdir = os.path.join(tmp, "bin"), os.path.join(tmp, "lib")
    os.makedirs(bindir)
    shutil.copy2(shutil.which("ngfColumn"), bindir)
    shutil.copytree(os.environ["FOAM_USER_LIBBIN"], libdir)
    os.environ["PATH"] = bindir + os.pathsep + os.environ["PATH"]
    os.environ["LD_LIBRARY_PATH"] = libdir + os.pathsep + os.environ.get("LD_LIBRARY_PATH", "")


def machine():
    model = "unknown"
    for line in sh(["lscpu"]).splitlines():
        if line.startswith("Model name"):
            model = line.split(":", 1)[1].strip()
    return {"cpu": model, "cores": os.cpu_count(), "platform": platform.platform(),
            "loadavg_at_start": os.getloadavg()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    args = ap.parse_args()
    rep400, rep4000, runs, bvp_rep = (20000, 2000, 30, 5) if not args.quick else (500, 50, 3, 1)
    tols = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]

    results = {"machine": machine(), "cases": {}}
    print("machine:", results["machine"]["cpu"], flush=True)
    tmp = tempfile.mkdtemp()
    snapshot_build(tmp)
    try:
        for name, (edits, colargs) in CASES.items():
            print(f"case {name}", flush=True)
            case = make_case(tmp, name, edits)
            sh(["ngfColumn", "-case", case, "-nCells", "32000", "-quiet"])
            zref, uref = read_profile(case)
            r = {"reference": "ngfColumn N = 32000", "ngfColumn": {}}
            for N, rep in ((400, rep400), (4000, rep4000)):
                sh(["ngfColumn", "-case", case, "-nCells", str(N), "-quiet",
                    "-output", f"postProcessing/N{N}"])
                z, u = read_profile(case, f"postProcessing/N{N}")
                e = max_error(z, u, zref, uref)
                t_in, t_setup = ngf_inprocess_both(case, N, rep)
                t_proc = ngf_process(case, N, runs)
                r["ngfColumn"][N] = {"error": e, "solve_s": t_in, "setup_solve_s": t_setup,
                                     "process_s": t_proc, "repeats": rep}
                print(f"    ngfColumn N {N}: solve {t_in*1e6:.1f} us, process "
                      f"{t_proc*1e3 if t_proc else float('nan'):.1f} ms, error {e:.2e}",
                      flush=True)
            col = Column(laws={"rr": ROCK_ROCK, "ii": ICE_ICE, "ri": ICE_ICE}, **colargs)
            target = r["ngfColumn"][400]["error"]
            r["solve_bvp"] = bvp_study(col, zref, uref, tols, bvp_rep, target)
            ok = [b for b in r["solve_bvp"] if b["status"] == 0 and b["error"] <= target]
            if ok:
                m = ok[0]
                r["matched"] = {"tol": m["tol"], "bvp_s": m["time_s"],
                                "ratio_vs_solve": m["time_s"]/r["ngfColumn"][400]["solve_s"],
                                "ratio_vs_process": (m["time_s"]/r["ngfColumn"][400]["process_s"]
                                                     if r["ngfColumn"][400]["process_s"] else None)}
            else:
                r["matched"] = None
            r["reference_error"] = reference_error(case, uref)
            r["ladder"] = ngf_ladder(case, zref, uref, args.quick)
            r["strict"] = strictly_matched(r["ladder"], r["solve_bvp"])
            r["sweep"] = sweep_cost(case, colargs["theta_deg"], runs)
            print(f"    process {r['sweep']['process_s']}, batch per column {r['sweep']['batch_write_s']} s",
                  flush=True)
            for method, rows in r["ladder"].items():
                print(f"    {method}: " + ", ".join(f"N {x['N']} {x['error']:.1e} {x['solve_s']*1e6:.1f} us"
                                                    for x in rows), flush=True)
            results["cases"][name] = r
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    here = os.path.dirname(os.path.abspath(__file__))
    if not args.quick:
        json.dump(results, open(os.path.join(here, "results.json"), "w"), indent=1)
    lines = [f"Machine: {results['machine']['cpu']}, {results['machine']['cores']} cores; "
             f"load average at start {results['machine']['loadavg_at_start'][0]:.2f}", "",
             "| case | solver | setting | max error of u / u_s | time |",
             "|---|---|---|---|---|"]
    for name, r in results["cases"].items():
        for N, v in r["ngfColumn"].items():
            proc = f", process {v['process_s']*1e3:.1f} ms" if v["process_s"] else ""
            lines.append(f"| {name} | ngfColumn | N = {N} | {v['error']:.2e} | "
                         f"solve {v['solve_s']*1e6:.1f} us (set-up + solve {v['setup_solve_s']*1e6:.1f} us)"
                         f"{proc} |")
        for b in r["solve_bvp"]:
            err = f"{b['error']:.2e}" + ("" if b["status"] == 0 else f" (failed: {b['message']})")
            lines.append(f"| {name} | solve_bvp | tol = {b['tol']:.0e} | {err} | "
                         f"{b['time_s']*1e3:.1f} ms |")
        m = r["matched"]
        if m:
            lines.append(f"| {name} | **ratio** | solve_bvp tol {m['tol']:.0e} vs ngfColumn N = 400 | "
                         f"matched | **{m['ratio_vs_solve']:.0f}x** (solve), "
                         f"{m['ratio_vs_process']:.1f}x (whole process) |")
        else:
            lines.append(f"| {name} | ratio | no solve_bvp tolerance reached ngfColumn's N = 400 error | | |")
    lines += strict_lines(results["cases"])
    lines += before_after_lines(results["cases"], results["machine"])
    text = "\n".join(lines) + "\n"
    print(text)
    if not args.quick:
        open(os.path.join(here, "results.md"), "w").write(text)


if __name__ == "__main__":
    main()
