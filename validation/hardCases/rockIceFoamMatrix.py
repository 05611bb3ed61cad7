#!/usr/bin/python3
"""Hard-case matrix of the 2D solver (rockIceFoam) on the chute2D tutorials.

Each case is a copy of one of tutorials/chute2D/{rock,ice,wellMixed,
segregated} (chosen by the scene: one species or a mixture, local or NGF),
edited: theta through constant/g, C_i through setFieldsDict, the species'
diameters (R = d_rock/d_ice), the layer thickness and the mesh through
blockMeshDict, the time-step control (maxCo, maxAlphaCo, maxDeltaT) through
controlDict, lambda through granularProperties. The cases sit on the
singular places of the mixture law: slopes just above mu1bar and just below
mu2bar of one species and of a mixture, above mu2bar (accelerating), the
concentration edges C_i = 0, 0.001, 0.5, 0.999, 1, a sharp step and an
inverted step (rock over ice), R = 0.5 and 2, layers of 5 and 10 small
diameters, cells from d/10 to 5 d, time steps near and above the Courant
limit, lambda from 0 to 2, layers of 4 columns, and a DEM mixture's C_i(z)
with the contact laws fitted to our DEM on dz = d/8.

A case starts from rest, or (start = steady) from the ngfColumn profile on
the same dictionaries (u and G at the cell centres): the runs near mu2bar
are fast (u of metres per second, small time steps) and slow to reach
steady state from rest, so the CI matrix checks that the steady state is
kept; the full matrix also runs them from rest.

Every case asserts:
  - rockIceFoam exits 0 (an accelerating case too: nothing crashes or hangs);
  - no NaN or Inf in any written field (every time folder);
  - alpha.granular in [0, 1] (to 1e-6) after every time step (a
    fieldMinMax function object) and C_i in [0, 1] at the written times;
  - G >= 0 in every written G;
  - bounded velocity: max |U| of the granular bulk (alpha >= 0.99) over
    every written time <= 1.2 u_ngf(H) (steady; 1.5 just above mu1bar),
    and in every cell (the air, driven by the same periodic gravity, runs
    faster than the surface) <= |U_0| + g sin(theta) t_end (free fall);
  - granular volume (sum alpha) and ice volume (sum alpha C_i) of every
    written time within 1e-6 relative of the initial ones (uniform meshes);
  - steady: the granular-mean velocity (history function object) changes by
    less than 1e-3 relative over the last 20 % of the run (started from
    ngfColumn's steady state: by less than the case's tolerance over the
    run), and the L2 relative error of u over the granular cells against
    ngfColumn is below the case's tolerance (3 % on the tutorial mesh;
    looser on coarse meshes, near mu1bar and for NGF near mu2bar, each
    stated and explained where the case is made);
  - several columns (x-uniform in exact arithmetic): the largest x-range
    of u in a row of the granular bulk below 1e-4 u_s (NGF; the local law's
    is reported: check());
  - accelerating (tan theta > mu2bar): reported as such, from the history of
    the granular-mean velocity: it grows monotonically over the second half
    of the run at a rate dU/dt within [g (sin - mu2bar cos), g (sin - mu1bar
    cos)] (the base friction lies between mu1bar and mu2bar), and ngfColumn
    on the same dictionaries exits 2 with 'no steady state'.
Prints one line per case with PASS/FAIL and the figure that decided it, and
'N passed, N failed'. Exit status 0 only if every case passes.

    rockIceFoamMatrix.py [--full] [--only SUBSTRING] [--keep]

Without --full: the reduced (CI) matrix, short runs; --full: every case,
the fast ones also from rest.
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from ngfColumnMatrix import CONTACT_LAWS, D_SMALL, mixture_law
from rockice import foam as ff
from rockice import reference

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
TUT = os.path.join(ROOT, "tutorials", "chute2D")
# copies a case as committed, without what a user's run left in it
COPY_CASE = os.path.join(ROOT, "applications", "utilities", "scripts", "rockIceCopyCase")

G0 = 9.81
H_TUT = 0.1          # tutorial layer thickness (20 small diameters)
NUM = re.compile(r"(?<![\w.])[-+]?(nan|inf)(?![\w])", re.I)


def diameters(R):
    return reference.diameters(R, D_SMALL)


def case_laws(c):
    """The contact laws a case runs with: ngfColumnMatrix.CONTACT_LAWS unless
    its muI entry sets a pair (written into granularProperties muI by
    write_case)."""
    laws = dict(CONTACT_LAWS)
    laws.update({k: tuple(v) for k, v in (c.get("muI") or {}).items()})
    return laws


def law_of(c):
    """(mu1bar, mu2bar, I0bar) of a uniform case; for a step the range over
    both layers (min mu1bar, min mu2bar). Eqs. 2-5 with the case's own laws."""
    laws = case_laws(c)
    if c["mixture"] == "oneSpecies":
        return laws["rockRock" if c["species"] == "rock" else "iceIce"]
    cis = (c["ci"][1:] if c["ci"][0] == "step" else tuple(c["ci"][2]) if c["ci"][0] == "table"
           else (c["ci"][1],))
    mix = [mixture_law(x, c["R"], laws) for x in cis]
    return min(l[0] for l in mix), min(l[1] for l in mix), None


def base_tutorial(c):
    mix = c["mixture"] != "oneSpecies"
    ngf = c["lambda"] > 0
    return {(False, False): "rock", (False, True): "ice",
            (True, False): "wellMixed", (True, True): "segregated"}[(mix, ngf)]


def foam_set(path, key, value):
    subprocess.run(["foamDictionary", "-entry", key, "-set", str(value), path],
                   check=True, capture_output=True)


def write_case(folder, c):
    """Copy the base tutorial into folder and edit it for case c."""
    subprocess.run([COPY_CASE, os.path.join(TUT, base_tutorial(c)), folder], check=True)
    shutil.rmtree(os.path.join(folder, "0"), ignore_errors=True)
    shutil.copytree(os.path.join(folder, "0.orig"), os.path.join(folder, "0"))
    H = c["Hd"]*D_SMALL
    top = 1.2*H
    nz = int(round(c["nz"]*1.2))
    c["H"], c["nzTotal"] = H, nz
    th = math.radians(c["theta"])
    # constant/g
    foam_set(os.path.join(folder, "constant", "g"), "value",
             f"({G0*math.sin(th):.12g} 0 {-G0*math.cos(th):.12g})")
    # constant/granularProperties
    gp = os.path.join(folder, "constant", "granularProperties")
    dr, di = diameters(c["R"])
    foam_set(gp, "rheology", "nonLocal" if c["lambda"] > 0 else "local")
    foam_set(gp, "mixture", c["mixture"])
    foam_set(gp, "species/rock/d", f"{dr:.12g}")
    foam_set(gp, "species/ice/d", f"{di:.12g}")
    foam_set(gp, "oneSpeciesCoeffs/species", c["species"])
    foam_set(gp, "nonLocalCoeffs/lambda", max(c["lambda"], 1e-12))
    for pair, law in (c.get("muI") or {}).items():     # contact laws other than Table 1's
        for key, v in zip(("mu1", "mu2", "I0"), law):
            foam_set(gp, f"muI/{pair}/{key}", v)
    # bulk density of the granular phase: phi rho of the species (one
    # species); the tutorials' mixtures keep phi rho_rock
    if c["mixture"] == "oneSpecies":
        foam_set(os.path.join(folder, "constant", "transportProperties"),
                 "granular/rho", 1500 if c["species"] == "rock" else 600)
    # system/blockMeshDict: the domain top at 1.2 H, nx columns, nz cells
    bm = os.path.join(folder, "system", "blockMeshDict")
    text = open(bm).read()
    text = text.replace("0.12)", f"{top:.12g})")
    text = re.sub(r"\(1 1 48\)", f"({c['nx']} 1 {nz})", text)
    text = text.replace("0.05  0", f"{0.05*c['nx']:.12g}  0")
    open(bm, "w").write(text)
    # system/setFieldsDict
    ci = c["ci"]
    fields = "volScalarFieldValue alpha.granular 0"
    regions = f"""    boxToCell {{ box (-1 -1 -1) (10 1 {H:.12g});
        fieldValues (volScalarFieldValue alpha.granular 1); }}
"""
    mix = c["mixture"] != "oneSpecies"
    if mix:
        if ci[0] == "uniform":
            fields += f" volScalarFieldValue Ci {ci[1]}"
        elif ci[0] == "table":
            # C_i(z/H) at points, linear between them (the cells: set_table_ci;
            # ngfColumn: the same table)
            np.savetxt(os.path.join(folder, "constant", "CiProfile"), np.c_[ci[1], ci[2]],
                       fmt="%.10g", header="z/H C_i")
        else:
            fields += f" volScalarFieldValue Ci {ci[2]}"
            regions += f"""    boxToCell {{ box (-1 -1 -1) (10 1 {0.5*H:.12g});
        fieldValues (volScalarFieldValue Ci {ci[1]}); }}
"""
    open(os.path.join(folder, "system", "setFieldsDict"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object setFieldsDict; }\n"
        f"defaultFieldValues ({fields});\nregions\n(\n{regions});\n")
    # system/ngfColumnDict
    nd = os.path.join(folder, "system", "ngfColumnDict")
    conc = (f"type uniform; value {ci[1]};" if ci[0] == "uniform" or not mix
            else 'type table; file "constant/CiProfile"; normalised true;' if ci[0] == "table"
            else f"type step; zStep {0.5*H:.12g}; below {ci[1]}; above {ci[2]};")
    if not mix:
        conc = "type uniform; value 0;"
    open(nd, "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object ngfColumnDict; }\n"
        f"H {H:.12g};\nnCells 400;\nmesh uniform;\npressure lithostatic;\n"
        f"concentration {{ {conc} }}\n")
    # system/controlDict
    cd = os.path.join(folder, "system", "controlDict")
    for k, v in (("endTime", c["endTime"]), ("writeInterval", c["endTime"]/4),
                 ("maxCo", c["maxCo"]), ("maxAlphaCo", c["maxCo"]),
                 ("maxDeltaT", c["maxDeltaT"])):
        foam_set(cd, k, f"{v:.12g}")
    text = open(cd).read()   # the column sample line: first column, up to the top
    text = text.replace("(0.025 0.005 0.12)", f"(0.025 0.005 {top:.12g})")
    # the bounds of alpha.granular after every time step (alpha_bounds),
    # not only at the written times
    text = re.sub(r"^functions\s*\{", "functions\n{\n" + ALPHA_BOUNDS_FO, text, count=1, flags=re.M)
    open(cd, "w").write(text)


ALPHA_BOUNDS_FO = """    alphaBounds
    {
        type            fieldMinMax;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.granular);
        writeControl    timeStep;
        writeInterval   1;
        log             false;
    }
"""


def alpha_bounds(folder):
    """(min, max, number of steps) of alpha.granular over every time step,
    from the alphaBounds function object (fieldMinMax); None if absent."""
    return ff.min_max_history(folder, "alphaBounds")


def sh(folder, *cmd, log):
    with open(os.path.join(folder, log), "w") as f:
        return subprocess.run(list(cmd), cwd=folder, stdout=f, stderr=subprocess.STDOUT).returncode


def ngf_profile(folder):
    rc = sh(folder, "ngfColumn", log="log.ngfColumn")
    path = os.path.join(folder, "postProcessing", "ngfColumn", "profile.csv")
    if rc != 0 or not os.path.isfile(path):
        return rc, None
    rows = [r for r in open(path) if not r.startswith("#")]
    t = list(csv.DictReader(rows))
    return rc, {k: np.array([float(r[k]) for r in t]) for k in t[0]}


def cell_z(c):
    dz = 1.2*c["H"]/c["nzTotal"]
    k = np.arange(c["nzTotal"]*c["nx"])//c["nx"]
    return (k + 0.5)*dz


def set_table_ci(folder, c):
    """C_i of a table case at the cell centres (linear in z/H, held at the
    end values beyond the table, as ngfColumn's table)."""
    z = cell_z(c)
    ff.write_internal_field(os.path.join(folder, "0", "Ci"),
                            np.interp(z/c["H"], c["ci"][1], c["ci"][2]))


def set_steady_start(folder, c, prof):
    """u (and G, NGF) of the ngfColumn profile at the cell centres."""
    z = cell_z(c)
    u = np.interp(np.minimum(z, c["H"]), prof["z"], prof["u"])
    U = np.zeros((len(z), 3))
    U[:, 0] = u
    ff.write_internal_field(os.path.join(folder, "0", "U"), U)
    if os.path.isfile(os.path.join(folder, "0", "G")):
        G = np.where(z < c["H"], np.interp(z, prof["z"], prof["G"]), 0.0)
        ff.write_internal_field(os.path.join(folder, "0", "G"), G)


def times(folder):
    out = []
    for d in os.listdir(folder):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


def history(folder):
    path = os.path.join(folder, "postProcessing", "history", "0", "volFieldValue.dat")
    t, u = [], []
    if os.path.isfile(path):
        for line in open(path):
            if line.startswith("#"):
                continue
            p = line.replace("(", " ").replace(")", " ").split()
            t.append(float(p[0]))
            u.append(float(p[1]))
    return np.array(t), np.array(u)


INLINE = re.compile(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;", re.S)


def field(folder, t, name):
    """internalField of a written field; also the one-line lists OpenFOAM
    writes for fewer than 11 cells (the 5 d meshes)."""
    p = os.path.join(folder, t, name)
    if not os.path.isfile(p):
        return None
    try:
        return ff.internal_field(p)
    except ValueError:
        m = INLINE.search(open(p).read())
        if not m:
            raise
        v = np.array([float(x) for x in m.group(3).replace("(", " ").replace(")", " ").split()])
        return v.reshape(int(m.group(2)), -1) if m.group(1) == "vector" else v


def check(folder, c):
    """Run case c in folder; returns (passed, figure)."""
    if sh(folder, "blockMesh", log="log.blockMesh") or sh(folder, "setFields", log="log.setFields"):
        return False, "blockMesh/setFields failed"
    if c["ci"][0] == "table" and c["mixture"] != "oneSpecies":
        set_table_ci(folder, c)
    rcN, prof = ngf_profile(folder)
    accel = c["expect"] == "accelerating"
    if accel:
        ngfLog = open(os.path.join(folder, "log.ngfColumn")).read()
        if rcN != 2 or "no steady state" not in ngfLog:
            return False, f"ngfColumn exit {rcN}, expected 2 'no steady state'"
    elif prof is None:
        return False, f"ngfColumn exit {rcN}"
    if c["start"] == "steady":
        set_steady_start(folder, c, prof)
    rc = sh(folder, "rockIceFoam", log="log.rockIceFoam")
    if rc != 0:
        log = open(os.path.join(folder, "log.rockIceFoam")).read().strip().splitlines()
        fatal = [l for l in log if l.strip() and "FOAM" not in l][-3:]
        return False, f"rockIceFoam exit {rc}: {' | '.join(fatal)}"
    ts = times(folder)
    if len(ts) < 2 or float(ts[-1]) < c["endTime"]*(1 - 1e-9):
        return False, f"last time {ts[-1] if ts else None} < endTime {c['endTime']}"
    # no NaN/Inf in any written field
    for t in ts:
        for name in os.listdir(os.path.join(folder, t)):
            p = os.path.join(folder, t, name)
            if os.path.isfile(p) and NUM.search(open(p, errors="replace").read()):
                return False, f"NaN/Inf in {t}/{name}"
    # G >= 0, velocity bound, conservation
    a0, ci0 = field(folder, ts[0], "alpha.granular"), field(folder, ts[0], "Ci")
    mix = c["mixture"] != "oneSpecies"
    vol0 = a0.sum()
    ice0 = (a0*ci0).sum() if mix else None
    gMin, uMax, uAir, dVol, dIce = math.inf, 0.0, 0.0, 0.0, 0.0
    aLo, aHi = math.inf, -math.inf
    uInit = float(np.max(np.linalg.norm(np.atleast_2d(field(folder, ts[0], "U")), axis=1)))
    for t in ts:
        G = field(folder, t, "G")
        if G is not None:
            gMin = min(gMin, float(np.min(G)))
        U = field(folder, t, "U")
        a = field(folder, t, "alpha.granular")
        aLo, aHi = min(aLo, float(a.min())), max(aHi, float(a.max()))
        mag = np.linalg.norm(np.atleast_2d(U), axis=1)*np.ones_like(a)
        # the granular bulk (alpha >= 0.99); the air above is driven by the
        # same periodic gravity and sheared only by the surface and the
        # open top, so it runs faster than the surface (1.8 m/s above a
        # 0.54 m/s layer of 10 d) and drags the interface cells: the air and
        # the interface are bounded by free fall from the initial speed
        uMax = max(uMax, float(np.max(mag[a >= 0.99])))
        uAir = max(uAir, float(np.max(mag)))
        dVol = max(dVol, abs(a.sum() - vol0)/vol0)
        if mix:
            ci = field(folder, t, "Ci")
            dIce = max(dIce, abs((a*ci).sum() - ice0)/max(ice0, 1e-300) if ice0 > 0
                       else abs((a*ci).sum()))
            if ci.min() < 0 or ci.max() > 1:
                return False, f"C_i outside [0, 1] at {t}: {ci.min():.3g} .. {ci.max():.3g}"
    if aLo < -1e-6 or aHi > 1 + 1e-6:
        return False, f"alpha.granular outside [0, 1] (1e-6): {aLo:.3g} .. {aHi:.8g}"
    steps = alpha_bounds(folder)
    if steps is None:
        return False, "no alphaBounds output (postProcessing/alphaBounds)"
    if steps[0] < -1e-6 or steps[1] > 1 + 1e-6:
        return False, (f"alpha.granular outside [0, 1] (1e-6) between the written times: "
                       f"{steps[0]:.3g} .. {steps[1]:.8g} over {steps[2]} steps")
    if gMin < 0:
        return False, f"min G = {gMin:.3e} < 0"
    if dVol > 1e-6 or dIce > 1e-6:
        return False, f"volume change granular {dVol:.1e}, ice {dIce:.1e} > 1e-6"
    cons = (f"dV {dVol:.0e}" + (f" dVi {dIce:.0e}" if mix else "")
            + f", alpha over {steps[2]} steps {steps[0]:.0e} .. 1{steps[1] - 1:+.0e}")
    th = math.radians(c["theta"])
    tH, uH = history(folder)
    bound = uInit + G0*math.sin(th)*c["endTime"]
    if uAir > bound:
        return False, f"max|U| (air) {uAir:.3g} > |U_0| + g sin theta t_end {bound:.3g}"
    if accel:
        mu1, mu2, _ = law_of(c)
        aMin = G0*(math.sin(th) - mu2*math.cos(th))
        aMax = G0*(math.sin(th) - mu1*math.cos(th))
        half = tH >= 0.5*tH[-1]
        slope = np.polyfit(tH[half], uH[half], 1)[0]
        mono = bool(np.all(np.diff(uH[half]) > 0))
        ok = mono and aMin <= slope <= aMax
        return ok, (f"accelerating: dU/dt {slope:.3f} in [{aMin:.3f}, {aMax:.3f}] m/s2"
                    f"{'' if mono else ' NOT monotone'}, ngfColumn: no steady state; {cons}")
    uRef = float(prof["u"][-1])
    if uMax > c["uBound"]*uRef + 1e-9:
        return False, f"max|U| (granular) {uMax:.3g} > {c['uBound']} u_ngf(H) {c['uBound']*uRef:.3g}"
    k = int(np.searchsorted(tH, 0.8*tH[-1]))
    rate = abs(uH[-1] - uH[k])/max(abs(uH[-1]), 1e-300)
    steadyTol = 1e-3
    if c["start"] == "steady":
        # started from ngfColumn's steady state: it must be kept. rockIceFoam's
        # own steady state differs by the air and the 40 cells (up to 3 %),
        # and near mu2bar the relaxation to it takes minutes: the mean
        # velocity may move by at most tol over the run
        k = 0
        rate = abs(uH[-1] - uH[0])/max(abs(uH[-1]), 1e-300)
        steadyTol = c["tol"]
    # u of the last time against ngfColumn over the granular cells (1st column)
    U = np.atleast_2d(field(folder, ts[-1], "U"))[::c["nx"], 0]
    z = cell_z(c)[::c["nx"]]
    lay = z < c["H"]
    uExp = np.interp(z[lay], prof["z"], prof["u"])
    err = math.sqrt(np.sum((U[lay] - uExp)**2)/np.sum(uExp**2)) if np.any(uExp > 0) else 0.0
    ok = rate < steadyTol and err < c["tol"]
    xs = ""
    if c["nx"] > 1:
        # x-uniform in exact arithmetic: the largest x-range of u in a row of
        # the granular bulk, over u_s. Asserted for NGF (below 1e-4); the
        # local mu(I) law is linearly ill-posed as I -> 0 (Barker, Schaeffer,
        # Bohorquez and Gray 2015, J. Fluid Mech. 779: short waves grow
        # without bound in 2D), so its x-range at the yield surface is
        # reported, not asserted
        Ua = np.atleast_2d(field(folder, ts[-1], "U"))[:, 0].reshape(-1, c["nx"])
        aa = field(folder, ts[-1], "alpha.granular").reshape(-1, c["nx"])
        rows = np.all(aa >= 0.99, axis=1)
        xr = float(np.max(np.ptp(Ua[rows], axis=1)))/uRef if uRef > 0 and rows.any() else 0.0
        xTol = 1e-4 if c["lambda"] > 0 else math.inf
        ok = ok and xr < xTol
        xs = f", x-range/u_s {xr:.0e}" + (f" (< {xTol:.0e})" if xTol < math.inf else " (local: reported)")
    return ok, (f"L2(u - ngf) {100*err:.2f} % (< {100*c['tol']:.0f} %){xs}, "
                f"dUmean/Umean {'over the run' if k == 0 else 'last 20 %'} {rate:.0e}"
                f" (< {steadyTol:.0e}), u_s {uRef:.3g} m/s, "
                f"max|U|/u_s {uMax/uRef if uRef > 0 else 0:.3f}, {cons}")


def cases(full):
    out = []
    deg = math.degrees

    def add(name, inCI=True, **kw):
        kw.setdefault("mixture", "contactProbability")
        kw.setdefault("species", "rock")
        kw.setdefault("R", 0.7)
        kw.setdefault("ci", ("uniform", 0.5))
        kw.setdefault("lambda", 0.4)
        kw.setdefault("Hd", 20)
        kw.setdefault("nz", 40)
        kw.setdefault("nx", 1)
        kw.setdefault("maxCo", 0.5)
        kw.setdefault("maxDeltaT", 0.02)
        kw.setdefault("start", "rest")
        kw.setdefault("endTime", 20)
        kw.setdefault("expect", "steady")
        kw.setdefault("tol", 0.03)
        kw.setdefault("uBound", 1.2)
        if inCI or full:
            out.append((name, kw))

    # One species and mixtures: just above mu1bar, just below mu2bar, above mu2bar
    for label, sc in (
        ("rock", dict(mixture="oneSpecies", species="rock", ci=("uniform", 0.0))),
        ("ice", dict(mixture="oneSpecies", species="ice", ci=("uniform", 1.0))),
        ("mix R0.7 Ci0.5", dict(ci=("uniform", 0.5))),
    ):
        mu1, mu2, _ = law_of({"R": 0.7, **{"mixture": "contactProbability",
                                            "species": "rock", "ci": ("uniform", 0.5)}, **sc})
        for lam in (0, 0.4):
            # just above mu1bar: u ~ tan theta - mu1bar, so the drag of the
            # air on the surface (absent from ngfColumn) is amplified: 11-14 %
            # for ice NGF on 40, 80 and 160 cells (not discretisation);
            # tolerance 20 %, velocity bound 1.5 u_s
            # Time step: the viscosity is updated once per step; for ice,
            # local, the mean velocity keeps a 2-step cycle of 0.5 % at
            # maxDeltaT 0.02 (0.3 % at 0.01, none at 0.005): 0.005 here
            add(f"{label} tan=1.02 mu1bar lambda {lam}", theta=deg(math.atan(1.02*mu1)),
                inCI=(label.startswith("mix") and lam > 0),
                **{**sc, "lambda": lam}, endTime=60, tol=0.2, uBound=1.5,
                maxDeltaT=0.005 if lam == 0 else 0.02)
            # just below mu2bar: I = 4 I0 (u_s of m/s): from the steady state
            t2 = deg(math.atan(mu1 + 0.8*(mu2 - mu1)))
            # (NGF: rockIceFoam's own steady state is 3.1 % from ngfColumn for
            # ice from rest, steady to 3e-4: the air sheared by a surface
            # at metres per second; tolerance 5 %)
            add(f"{label} tan=mu1+0.8(mu2-mu1) lambda {lam} steady start", theta=t2,
                **{**sc, "lambda": lam}, start="steady", endTime=3, maxDeltaT=0.02,
                tol=0.05 if lam > 0 else 0.03)
        # from rest (full matrix only): the approach to the steady state
        # near mu2bar is slow (rock, u_s 15 m/s: 5 % off and 3e-2 of change
        # over the last 12 s at 60 s; not run): ice to 60 s, the mixture to
        # 200 s at maxCo 1
        if label != "rock":
            for lam in (0, 0.4):
                add(f"{label} tan=mu1+0.8(mu2-mu1) lambda {lam} from rest", inCI=False,
                    theta=t2, **{**sc, "lambda": lam}, endTime=60 if label == "ice" else 200,
                    maxCo=1.0, maxDeltaT=0.05, tol=0.05 if lam > 0 else 0.03)
        add(f"{label} tan=mu2bar+0.05 accelerating", theta=deg(math.atan(mu2 + 0.05)),
            **sc, expect="accelerating", endTime=1)

    # Concentration edges and steps (R 0.7, NGF 0.4)
    for Ci in (0.0, 0.001, 0.5, 0.999, 1.0):
        th = 25 if Ci < 0.01 else 16
        add(f"C_i = {Ci} uniform, {th} deg", theta=th, ci=("uniform", Ci))
    add("step 0.3/0.95 (tutorial segregated), 16 deg", theta=16, ci=("step", 0.3, 0.95))
    add("sharp step 0/1 (rock under ice), 16 deg", theta=16, ci=("step", 0.0, 1.0))
    # the ice base at 22 deg is at I = 7 I0 (u_s 6.9 m/s): from the steady state
    add("inverted step 1/0 (rock over ice), 22 deg", theta=22, ci=("step", 1.0, 0.0),
        start="steady", endTime=3)
    add("inverted step 0.95/0.3, 16 deg", inCI=False, theta=16, ci=("step", 0.95, 0.3))
    # local with a static rock-rich base (mu1bar 0.305 > tan 16 deg): the
    # yield surface at the step. With the face viscosity interpolated from
    # the cells, the cell strain rate (central differences straddling the
    # yield surface) made the cells below it creep: 15.5 % from ngfColumn
    # on 40 cells (linear; harmonic 3.7 %; linear bounded by the series
    # resistance of a rigid and a flowing half cell 6.3 %), 2.4 % on 200
    # cells and drifting 2e-3; with the local law at the faces
    # (granularProperties faceViscosity faceRheology, the local tutorials)
    # 1.6 % and 1.1 % (steady to 2e-4 and 2e-5)
    add("step 0.3/0.95 local, 16 deg", theta=16, ci=("step", 0.3, 0.95), **{"lambda": 0})
    add("step 0.3/0.95 local, 16 deg, dz = d/10", inCI=False, theta=16, nz=200,
        ci=("step", 0.3, 0.95), **{"lambda": 0})

    # Size ratios at the ends of the range
    for R in (0.5, 2):
        add(f"R = {R} step 0.2/0.9, 18 deg", theta=18, R=R, ci=("step", 0.2, 0.9))
        add(f"R = {R} C_i 0.5 local, 20 deg", inCI=R == 2, theta=20, R=R, endTime=40,
            **{"lambda": 0})

    # Thin layers: 5 and 10 small diameters (40 cells across)
    # (layer 10 d, rock local: alpha.granular reached 1.16 with interFoam's
    # 1/A pressure coefficient, p +-1e12 Pa; in CI as the local alpha-bound
    # case, with R = 2 local below)
    for Hd in (5, 10):
        add(f"layer {Hd} d, rock local 25 deg", theta=25, Hd=Hd, mixture="oneSpecies",
            ci=("uniform", 0.0), **{"lambda": 0})
        add(f"layer {Hd} d, step 0.3/0.95 16 deg", theta=16, Hd=Hd, ci=("step", 0.3, 0.95))

    # Cells from d/10 to 5 d on the 20 d layer (d = 5 mm)
    # tolerances: first-order error of the step and the surface on dz = d
    # (6.7 %) and dz = 5 d (4 granular cells)
    for nz, label, tol in ((200, "d/10", 0.03), (80, "d/4", 0.03), (20, "d", 0.10),
                           (4, "5 d", 0.25)):
        add(f"dz = {label}, step 0.3/0.95 16 deg", theta=16, nz=nz, ci=("step", 0.3, 0.95),
            tol=tol, inCI=label in ("d/10", "5 d"))
    # (local, faceViscosity faceRheology: 3.2 %, interpolated 9.4 %; the
    # faces of the free surface keep the interpolated viscosity, else the
    # mean velocity drifts 4e-3 over the last 20 %: localMuI.C)
    add("dz = 5 d, rock local 25 deg", theta=25, nz=4, mixture="oneSpecies",
        ci=("uniform", 0.0), tol=0.25, **{"lambda": 0})

    # Time steps near and above the Courant limit (the x Courant number
    # of the 0.05 m column; the segregated tutorial's u_s 0.41 m/s)
    # (maxCo 5: dt 0.6 s. The viscosity is updated once per step, so the
    # layer fluidises from rest (G = 0, nuMax) step by step: from the
    # hydrostatic initial p_rgh the mean velocity rises monotonically and is
    # still changing by 1e-2 over the last 20 % at 60 s (100 steps). From
    # p_rgh = 0, before, the spurious kick of the first projection sped
    # that up (4e-4 at 60 s). Run to 120 s: the question here is whether
    # a step above the Courant limit stays stable and reaches the steady
    # state, not how fast.)
    for co, dtMax, label, end in ((0.9, 0.1, "maxCo 0.9", 60), (1.0, 0.2, "maxCo 1", 60),
                                  (2.0, 0.5, "maxCo 2 (above)", 60),
                                  (5.0, 1.0, "maxCo 5 (above)", 120)):
        add(f"{label}, maxDeltaT {dtMax}, step 0.3/0.95 16 deg", theta=16,
            ci=("step", 0.3, 0.95), maxCo=co, maxDeltaT=dtMax, endTime=end,
            inCI=co in (1.0, 5.0))
    mu1, mu2, _ = reference.ROCK_ROCK
    add("maxCo 1 near mu2bar (rock local, steady start)",
        theta=deg(math.atan(mu1 + 0.8*(mu2 - mu1))), mixture="oneSpecies",
        ci=("uniform", 0.0), start="steady", endTime=2, maxCo=1.0, maxDeltaT=0.2,
        **{"lambda": 0})

    # lambda from 0 to 2
    # (lambda 0.1: the cooperative length lambda d = 0.5 mm needs dz = d/10;
    # 5.1 % on the tutorial's dz = d/2, 0.85 % on d/10)
    for lam, nz in ((0.1, 200), (1.0, 40), (2.0, 40)):
        add(f"lambda = {lam}, step 0.3/0.95 16 deg, {nz} cells", theta=16, nz=nz,
            ci=("step", 0.3, 0.95), inCI=lam != 1.0, **{"lambda": lam})

    # Several columns: x-uniform in exact arithmetic. With interFoam's 3
    # pressure correctors it was not: the x-range of U_z grew from round-off
    # by x20 per step from the first step (x14 under SIMPLEC; columnsGrowth.py
    # writes every step), alpha.granular reached -2.0e-6 .. 1 + 4.6e-5 and
    # the granular volume changed by up to 5.6 % (lofted through the
    # interface cells). Not the NGF update: with G, or the whole viscosity
    # field, frozen it grew alike, and the local rheology grows too. It is
    # the splitting of the step in a layer at the capped viscosity nuMax (at
    # rest G = 0): the viscous part of the momentum rows is up to 1e8 times
    # the inertial part, a pressure corrector then hardly contracts the
    # splitting error, and what is left of it couples the columns. More
    # correctors remove it, fewer make it worse: nCorrectors 1 blows up
    # (|U| 1e5 m/s in 20 steps), 2 and 3 grow, 4 and 5 leave alpha out of
    # [0, 1] (-2.8e-4, -9.0e-5), 6 leaves a volume change of 1.3e-6, 8 and
    # 10 pass (x-range of u in the granular rows 4e-7 u_s, volume 2e-12).
    # The chute2D tutorials (the templates of this matrix) use 10; the
    # steady states do not change (one column: the same u to the printed
    # digits). Tried before and without effect: cAlpha 0, MULESCorr,
    # nAlphaCorr, upwind alpha, a harmonic mixture viscosity, no transposed
    # stress, the NGF air floor, nonLocalCoeffs nCorr 10, nOuterCorrectors 5
    # (the NGF update lagging the splitting then).
    # The local rheology on 4 columns (face rheology, SIMPLEC, as the
    # wellMixed tutorial): with 3 correctors the granular volume changes by
    # 1.0e-6; with 10 it is conserved to 1e-7 and steady (L2 1.90 %) but
    # keeps an x-range of 3e-3 u_s at its yield surface, where mu(I) is
    # ill-posed (see check()), and with the MULES limiter's default 3
    # iterations alpha.granular left [0, 1] between the written times
    # (-7.7e-5 .. 1 + 2.1e-5; 20 correctors: -2.1e-4): the limiter had not
    # converged on the x-varying interface fluxes. With nLimiterIter 10
    # (the tutorials) -1e-10 .. 1. (Harmonically interpolated cell
    # viscosities instead of the face rheology: x-uniform, 1e-6 u_s, but
    # 3.77 % from ngfColumn, the yield-surface error of that face viscosity.)
    add("4 columns, step 0.3/0.95 16 deg", theta=16, nx=4, ci=("step", 0.3, 0.95))
    add("4 columns, step 0.3/0.95 local 16 deg", inCI=False, theta=16, nx=4,
        ci=("step", 0.3, 0.95), **{"lambda": 0})

    # NGF at dz = d/8 with the laws fitted to our DEM (validation/profiles
    # own fits, 5 rock and 4 ice chutes; rock-ice = ice-ice, contact
    # friction 0.01) and the DEM's C_i(z) of mix_R1_C0.5_t20 (rock-rich
    # base, pure ice on top). From p_rgh = 0 the first projection kicked the
    # layer (at nuMax) and the interface cells amplified it: U_z 5e-2 m/s in
    # 4 steps, p off hydrostatic by 1e5 Pa, G 1e7 1/s in a plug that slid at
    # 10 m/s (bound 2.3). Passes with the hydrostatic initial p_rgh
    # (rockIceFoam's hydrostaticInitialisation.H, on in the tutorials)
    add("dz = d/8, R 1 DEM C_i(z) 20 deg, DEM-fitted laws", theta=20, R=1, nz=160,
        ci=("table", (0.064, 0.163, 0.262, 0.362, 0.461, 0.561, 0.66, 0.76, 0.859, 0.959),
            (0.227, 0.18, 0.176, 0.199, 0.232, 0.399, 0.821, 0.994, 1.0, 1.0)),
        muI={"rockRock": (0.3632, 0.8444, 0.6444), "iceIce": (0.1572, 0.4512, 0.2290),
             "rockIce": (0.1572, 0.4512, 0.2290)})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--full", action="store_true", help="every case (and the long runs)")
    ap.add_argument("--only", default="")
    ap.add_argument("--keep", action="store_true", help="keep the case folders")
    args = ap.parse_args()
    for exe in ("rockIceFoam", "ngfColumn", "blockMesh", "setFields", "foamDictionary"):
        if not shutil.which(exe):
            sys.exit(f"rockIceFoamMatrix: {exe} not on PATH (source etc/bashrc, ./Allwmake)")
    tmp = tempfile.mkdtemp(prefix="hardCasesSolver.")
    npass = nfail = 0
    for k, (name, c) in enumerate(cases(args.full)):
        if args.only not in name:
            continue
        folder = os.path.join(tmp, f"case{k:03d}")
        try:
            write_case(folder, c)
            ok, figure = check(folder, c)
        except Exception as e:  # a broken case is a failed case, not a crash
            ok, figure = False, f"{type(e).__name__}: {e}"
        npass += ok
        nfail += not ok
        print(f"{'PASS' if ok else 'FAIL'}  {k:3d}  {name:<58s} {figure}", flush=True)
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    if args.keep:
        print("case folders kept in", tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{npass} passed, {nfail} failed")
    sys.exit(0 if nfail == 0 else 1)


if __name__ == "__main__":
    main()
