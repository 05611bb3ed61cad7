"""ngfColumn and rockIceFoam cases made from a DEM reference case
(rockice.dem.DemCase): the case dictionaries (constant/granularProperties,
system/ngfColumnDict), ngfColumn's run and profile, and rockIceFoam's steady
periodic 2D chute (tutorials/chute2D/segregated as the template). The
models: local mu(I) and NGF with the contact-probability mixture (Cui et al.
Eqs. 1-9), and one species with concentration-weighted coefficients.
"""
import math
import os
import re
import shutil
import statistics
import subprocess
import time

import numpy as np

from rockice.foam import read_csv

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
LAMBDA = 0.4
PHI_PAPER = 0.6

MODELS = {
    # name: (rheology, granularProperties mixture of a mixture case, description)
    "local": ("local", "contactProbability", "contact-probability local mu(I) (Eqs. 1-5)"),
    "NGF": ("nonLocal", "contactProbability", "contact-probability NGF (Eqs. 1-9, lambda 0.4)"),
    "cw-local": ("local", "concentrationWeighted",
                 "one species, concentration-weighted coefficients, local mu(I)"),
}

_HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      {};
}}
"""


def write_case(path, case, laws, model="NGF", pressure="phi0.6", N=400, mesh="surfaceGraded",
               concentration="layers", base="zero"):
    """An ngfColumn case for a DEM case: its theta, H, species, contact laws,
    C_i(z) ('layers': the DEM's slab table; 'bulk': uniform params.Ci) and
    pressure ('phi0.6': the paper's constant; 'phiDEM': the DEM's phi(z)) and
    base condition of the fluidity (ngfColumnDict baseFluidity)."""
    rheology, mixture, _ = MODELS[model]
    for sub in ("constant", "system"):
        os.makedirs(os.path.join(path, sub), exist_ok=True)
    one = case.species != "mixture"
    open(os.path.join(path, "constant", "granularProperties"), "w").write(
        granular_properties(case, laws, rheology, mixture))
    cd = _HEADER.format("ngfColumnDict") + f"""
theta       {case.theta:.10g};
H           {case.H:.10g};
g           {case.g:.10g};
nCells      {int(N)};
mesh        {mesh};
pressure    lithostatic;
baseFluidity {base};
"""
    if not one:
        if concentration == "bulk":
            cd += f"concentration {{ type uniform; value {case.Ci:.10g}; }}\n"
        else:
            zt, ct = case.table("C_i")
            np.savetxt(os.path.join(path, "constant", "CiProfile"), np.c_[zt, ct], fmt="%.10g",
                       header=f"z/H C_i: DEM slab centres of {case.name}")
            cd += 'concentration { type table; file "constant/CiProfile"; normalised true; }\n'
    if pressure == "phiDEM":
        zt, pt = case.table("phi", positive=True)
        np.savetxt(os.path.join(path, "constant", "phiProfile"), np.c_[zt, pt], fmt="%.10g",
                   header=f"z/H phi: DEM slab centres of {case.name}")
        cd += 'solidFraction { type table; file "constant/phiProfile"; normalised true; }\n'
    open(os.path.join(path, "system", "ngfColumnDict"), "w").write(cd)
    return path


def granular_properties(case, laws, rheology, mixture="contactProbability"):
    """constant/granularProperties of a DEM case (ngfColumn and rockIceFoam);
    mixture: contactProbability | concentrationWeighted (mixture cases)"""
    one = case.species != "mixture"
    lw = lambda k: "{ mu1 %.10g; mu2 %.10g; I0 %.10g; }" % laws[k]
    return _HEADER.format("granularProperties") + f"""
// made by validation/rockice/modelcases.py for DEM case {case.name}
rheology    {rheology};
mixture     {"oneSpecies" if one else mixture};
segregation none;
phi         {PHI_PAPER};
species
{{
    rock {{ d {case.d_r:.10g}; rho {case.rho_r:.10g}; }}
    ice  {{ d {case.d_i:.10g}; rho {case.rho_i:.10g}; }}
}}
muI
{{
    rockRock {lw("rr")}
    iceIce   {lw("ii")}
    rockIce  {lw("ri")}
}}
oneSpeciesCoeffs {{ species {case.species if one else "rock"}; }}
nonLocalCoeffs {{ lambda {LAMBDA}; }}
"""


def run_ngf(path, repeats=1, process_repeats=0):
    """Run ngfColumn on a case: writes the profile, returns status, the
    in-process solve time (median of `repeats` solves, -benchmark), the
    whole-process wall time (median of `process_repeats` extra runs without
    writing; 0: the writing run's own time) and the profile."""
    cmd = ["ngfColumn", "-case", path, "-quiet", "-benchmark", str(max(1, repeats))]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    t_proc = time.perf_counter() - t0
    out = r.stdout + r.stderr
    res = {"rc": r.returncode, "message": ""}
    m = re.search(r"ngfColumn: (.*)", r.stdout)
    lines = out.strip().splitlines()
    res["message"] = m.group(1).strip() if m else (lines[-1] if lines else "")
    if r.returncode == 2 or "no steady state" in res["message"]:
        res["status"] = "noSteadyState"
    elif r.returncode != 0:
        res["status"] = "error"
        res["message"] = out[-2000:]
        return res
    elif "static layer" in res["message"]:
        res["status"] = "static"
    else:
        res["status"] = "flowing"
    ms = re.search(r"Solve time: ([0-9.eE+-]+) us", r.stdout)
    res["solve_s"] = float(ms.group(1))*1e-6 if ms else float("nan")
    if process_repeats > 0:
        ts = []
        for _ in range(process_repeats):
            t0 = time.perf_counter()
            subprocess.run(cmd[:-2] + ["-noWrite"], capture_output=True)
            ts.append(time.perf_counter() - t0)
        res["process_s"] = statistics.median(ts)
    else:
        res["process_s"] = t_proc
    if res["status"] != "noSteadyState":
        res["profile"] = read_csv(os.path.join(path, "postProcessing", "ngfColumn", "profile.csv"))
    return res



CHUTE2D = os.path.join(ROOT, "tutorials", "chute2D", "segregated")
# copies a case as committed, without what a user's run left in it
COPY_CASE = os.path.join(ROOT, "applications", "utilities", "scripts", "rockIceCopyCase")


def chute2D_available():
    """(True, '') when rockIceFoam is built and tutorials/chute2D is
    committed; otherwise (False, why)."""
    if shutil.which("rockIceFoam") is None:
        return False, "rockIceFoam is not built: chute2D comparison skipped"
    tracked = subprocess.run(["git", "-C", ROOT, "ls-files", "tutorials/chute2D/segregated"],
                             capture_output=True, text=True).stdout.strip()
    if not os.path.isdir(CHUTE2D) or not tracked:
        return False, "tutorials/chute2D is not committed yet: chute2D comparison skipped"
    return True, ""


def _sub(path, pattern, repl, count=1):
    import re as _re
    text = open(path).read()
    new, n = _re.subn(pattern, repl, text, count=count)
    if n == 0:
        raise RuntimeError(f"chute2D driver: '{pattern}' not found in {path}")
    open(path, "w").write(new)


def run_chute2D(case, laws, model, workdir, cells=40, end_time=30.0, max_dt=0.02):
    """rockIceFoam's steady periodic 2D chute (tutorials/chute2D/segregated
    as the template) for a DEM case: its theta, H, species, contact laws and
    C_i(z) (cell values from the DEM's slab table, held by segregation
    none), `cells` cells across the layer plus 20 % air, run from rest to
    end_time; u(z) sampled at the last time (the column set). Returns
    (result, '') with status, process_s (rockIceFoam wall time), profile
    {z, u} (z from the base, with the wall point u(0) = 0) and the relative
    change of the granular-mean velocity over the last 20 % of the run and
    the range of alpha.granular in the layer's cells; or
    (None, why) when the solver or the tutorial is not there."""
    ok, why = chute2D_available()
    if not ok:
        return None, why
    rheology, mixture, _ = MODELS[model]         # local, NGF or cw-local
    d = os.path.join(workdir, f"{case.name}_chute2D_{model}_{cells}_{end_time:g}")
    shutil.rmtree(d, ignore_errors=True)
    subprocess.run([COPY_CASE, CHUTE2D, d], check=True)
    shutil.rmtree(os.path.join(d, "0"), ignore_errors=True)
    one = case.species != "mixture"
    th = math.radians(case.theta)
    gp = granular_properties(case, laws, rheology, mixture)
    if rheology == "local":
        # The local models run as the local tutorials do (chute2D rock and
        # wellMixed): mu(I) evaluated on the faces and the SIMPLEC pressure
        # coefficient. With interpolated face viscosity and interFoam's
        # coupling the static zones at nuMax lose continuity on fine meshes
        # (alpha.granular 0.3-1.6 at 80-160 cells).
        gp += "faceViscosity faceRheology;\n"
        _sub(os.path.join(d, "system", "fvSolution"), r"(PIMPLE\s*\{)", r"\g<1>\n    consistent          yes;")
    open(os.path.join(d, "constant", "granularProperties"), "w").write(gp)
    _sub(os.path.join(d, "constant", "g"), r"value\s+\([^)]*\);",
         f"value           ({case.g*math.sin(th):.10g} 0 {-case.g*math.cos(th):.10g});")
    rho = PHI_PAPER*(case.rho_i if case.species == "ice" else case.rho_r)
    _sub(os.path.join(d, "constant", "transportProperties"), r"(granular\s*\{[^}]*?rho\s+)[0-9.eE+-]+;",
         rf"\g<1>{rho:.10g};")
    n_air = max(2, cells//5)
    top = case.H*(cells + n_air)/cells
    bm = os.path.join(d, "system", "blockMeshDict")
    text = open(bm).read()
    text = text.replace(" 0.12)", f" {top:.10g})")
    open(bm, "w").write(text)
    _sub(bm, r"\(1 1 48\)", f"(1 1 {cells + n_air})")
    _sub(os.path.join(d, "system", "setFieldsDict"), r"regions\s*\((.|\n)*\);\s*\n",
         "regions\n(\n    boxToCell\n    {\n        box (-1 -1 -1) (1 1 %.10g);\n"
         "        fieldValues ( volScalarFieldValue alpha.granular 1 );\n    }\n);\n" % case.H)
    cdict = os.path.join(d, "system", "controlDict")
    _sub(cdict, r"endTime\s+[0-9.eE+-]+;", f"endTime         {end_time:g};")
    _sub(cdict, r"maxDeltaT\s+[0-9.eE+-]+;", f"maxDeltaT       {max_dt:g};")
    _sub(cdict, r"end\s+\(0\.025 0\.005 [0-9.eE+-]+\);", f"end     (0.025 0.005 {top:.10g});")
    _sub(cdict, r"writeInterval\s+1;", f"writeInterval   {end_time/5:g};")
    _sub(os.path.join(d, "system", "fvSchemes"), r"interpolate\(nu1\)\s+\w+;",
         "interpolate(nu1) " + ("harmonic;" if model == "NGF" else "linear;"))
    env = dict(os.environ)
    run = lambda app: subprocess.run([app, "-case", d], capture_output=True, text=True, env=env)
    shutil.copytree(os.path.join(d, "0.orig"), os.path.join(d, "0"))
    for app in ("blockMesh", "setFields"):
        r = run(app)
        if r.returncode != 0:
            return {"status": "error", "message": f"{app}: " + (r.stdout + r.stderr)[-1500:]}, ""
    if not one:
        dz = case.H/cells
        zc = (np.arange(cells + n_air) + 0.5)*dz
        zt, ct = case.table("C_i")
        C = np.interp(zc/case.H, zt, ct)
        _sub(os.path.join(d, "0", "Ci"), r"internalField\s+uniform\s+[0-9.eE+-]+;",
             "internalField   nonuniform List<scalar> %d\n(\n%s\n);" % (C.size, "\n".join("%.10g" % x for x in C)))
    t0 = time.perf_counter()
    r = run("rockIceFoam")
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        return {"status": "error", "message": "rockIceFoam: " + (r.stdout + r.stderr)[-1500:]}, ""
    col = os.path.join(d, "postProcessing", "column")
    last = max(os.listdir(col), key=float)
    U = read_csv(os.path.join(col, last, "column_U.csv"))
    zc, u = U["z"], U["U_0"]
    keep = zc < case.H
    prof = {"z": np.concatenate([[0.0], zc[keep], [case.H]]),
            "u": np.concatenate([[0.0], u[keep], [np.interp(case.H, zc, u)]])}
    alpha = float("nan"), float("nan")
    for f in os.listdir(os.path.join(col, last)):
        if "alpha.granular" in f:
            A = read_csv(os.path.join(col, last, f))
            a = A["alpha.granular"][A["z"] < case.H]
            alpha = float(a.min()), float(a.max())
    prof["zOverH"] = prof["z"]/case.H
    prof["uOverSqrtGH"] = prof["u"]/math.sqrt(case.g*case.H)
    hist = os.path.join(d, "postProcessing", "history", "0", "volFieldValue.dat")
    change = float("nan")
    try:
        rows = [l.split() for l in open(hist) if not l.startswith("#")]
        t = np.array([float(x[0]) for x in rows])
        ux = np.array([float(x[1].strip("(")) for x in rows])
        a = ux[t >= 0.8*t[-1]]
        change = float((a.max() - a.min())/abs(a[-1])) if a.size and a[-1] != 0 else float("nan")
    except (OSError, ValueError, IndexError):
        pass
    steps = len([l for l in r.stdout.splitlines() if l.startswith("Time = ")])
    return {"status": "flowing", "message": f"rockIceFoam {cells} cells, {end_time:g} s, {steps} steps",
            "process_s": wall, "solve_s": float("nan"), "profile": prof, "steady_change": change,
            "steps": steps, "cells": cells, "end_time": end_time, "alpha_range": alpha}, ""
