"""Shared pieces of the continuum-against-DEM studies (validation/profiles,
validation/accuracyCost): the DEM reference cases, the coefficient sets,
ngfColumn cases made from a DEM case, and the error measures of Appendix B.

A DEM case (validation/dem/data/<case>.h5, see validation/dem/README.md) has
layer-wise profiles in slabs of 2 small diameters from the floor; the
flowing layer runs from z_bed to z_surface (H = z_surface - z_bed, where the
flowing solid fraction crosses half its peak). The model's z = 0 is z_bed.

- layers: slabs whose centre lies inside (z_bed, z_surface) and whose DEM
  speed is positive: the "flowing layers" j of Appendix B (creeping layers
  included). Model speeds are averaged over the part of each slab inside
  [0, H], as the DEM speed is a volume average over the slab.
- bulk: slabs one slab away from bed and surface (the mu(I) fits).
- RMSLE = sqrt(mean((ln u_j - ln u_pred_j)^2)) and Theil's
  T = rms(u - u_pred)/(rms(u) + rms(u_pred)) (Eqs. B1, B2), with u in units
  of sqrt(gH). A model speed of exactly 0 (the local model below its yield)
  has no logarithm: it enters RMSLE as U_FLOOR = 1e-6 sqrt(gH), and the
  number of such layers is reported with the RMSLE.

Needs numpy, scipy, h5py (Debian's python3-* packages: /usr/bin/python3).
"""
import glob
import math
import os
import re
import shutil
import statistics
import subprocess
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
DEM_DATA = os.environ.get("DEM_DATA", os.path.join(ROOT, "validation", "dem", "data"))
DEM_QUEUE = os.path.join(ROOT, "validation", "dem", "queue", "reference.txt")

G = 9.81
LAMBDA = 0.4
PHI_PAPER = 0.6
U_FLOOR = 1e-6          # [sqrt(gH)] stands for a zero model speed in RMSLE
U_STATIC = 0.05         # [sqrt(gH)] a layer whose surface speed stays below this does not flow:
                        # the DEM study's criterion (validation/dem/analyse.py: a case flows
                        # when u_s/sqrt(gH) > 0.05), used when a case has no `static` attribute
                        # (a chute started from rest below its flowing range keeps creeping
                        # intermittently at a few 0.01 sqrt(gH): rock_t19); also rockIceFoam's
                        # outcome, which has no exact static state

# Table 1 of Cui et al., gravity-driven flows: mu_con -> (mu1, mu2, I0)
TABLE1 = {0.6: (0.38, 0.74, 0.412), 0.1: (0.245, 0.60, 0.3),
          0.05: (0.21, 0.548, 0.289), 0.01: (0.144, 0.44, 0.147)}


def rel(path):
    """A path relative to the repository (never an absolute path of this
    machine in a written file)."""
    return os.path.relpath(os.path.abspath(path), ROOT)


def _attr(f, k, default=None):
    v = f.attrs.get(k, default)
    if isinstance(v, bytes):
        v = v.decode()
    if isinstance(v, np.generic):
        v = v.item()
    return v


def _bool(v):
    return v in (True, 1, "True", "true", "1")


class DemCase:
    """One DEM reference case and the derived quantities the studies need."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.splitext(os.path.basename(path))[0]
        with h5py.File(path, "r") as f:
            self.attrs = {k: _attr(f, k) for k in f.attrs}
            self.p = {k: f["profiles"][k][()] for k in f["profiles"]}
        a = self.attrs
        self.theta = float(a["params.theta"])
        self.R = float(a["params.R"])
        self.Ci = float(a["params.Ci"])
        self.mu_con = {"rr": float(a["params.mu_rr"]), "ii": float(a["params.mu_ii"]),
                       "ri": float(a["params.mu_ri"])}
        self.dS = float(a["params.dS"])
        self.d_r = self.dS*max(self.R, 1.0)
        self.d_i = self.d_r/self.R
        self.rho_r = float(a.get("params.rhoR", 2500.0))
        self.rho_i = float(a.get("params.rhoI", 1000.0))
        self.g = float(a.get("params.g", G))
        self.z_bed = float(a["demProfiles.z_bed_m"])
        self.z_surface = float(a["demProfiles.z_surface_m"])
        self.H = float(a["demProfiles.H_m"])
        self.h = float(a["demProfiles.slab_thickness_m"])
        self.template = str(a.get("template", "") or "")
        self.wall_s = float(a.get("wall_total_s", float("nan")))
        self.cores = int(a.get("cores", 1) or 1)
        self.steady = _bool(a.get("steady", True))
        p = self.p
        z = p["z"]
        self.z_lo = p["z_lo"] if "z_lo" in p else z - 0.5*self.h
        self.z_hi = p["z_hi"] if "z_hi" in p else z + 0.5*self.h
        self.zeta = (z - self.z_bed)/self.H
        self.sqrtgH = math.sqrt(self.g*self.H)
        u = p["u"]
        inside = (z > self.z_bed) & (z < self.z_surface)
        self.inside = inside
        self.layers = inside & np.isfinite(u) & (u > 0)
        mu = p.get("mu", np.full_like(z, np.nan))
        P = p.get("P", np.zeros_like(z))
        self.core = (z > self.z_bed + self.h) & (z < self.z_surface - self.h)
        self.bulk = self.core & np.isfinite(mu) & (P > 0) & np.isfinite(p.get("I", mu))
        us = u[inside & np.isfinite(u)]
        self.u_surface = float(us[-1])/self.sqrtgH if us.size else 0.0
        st = a.get("static")
        self.static = _bool(st) if st is not None else self.u_surface < U_STATIC

    @property
    def species(self):
        return "rock" if self.Ci == 0 else "ice" if self.Ci == 1 else "mixture"

    @property
    def flowing(self):
        return (not self.static) and int(self.layers.sum()) >= 2

    @property
    def u_layers(self):
        """DEM speed of the flowing layers [sqrt(gH)]"""
        return self.p["u"][self.layers]/self.sqrtgH

    @property
    def zeta_layers(self):
        return self.zeta[self.layers]

    def table(self, key, positive=False):
        """(z/H, value) rows of a profile at the slab centres inside the layer."""
        v = self.p[key]
        m = self.inside & np.isfinite(v)
        if positive:
            m &= v > 0
        return self.zeta[m], np.clip(v[m], 0, 1)

    def core_mean(self, key):
        """Mean over the slabs one slab away from bed and surface"""
        v = self.p[key][self.core]
        v = v[np.isfinite(v)]
        return float(np.mean(v)) if v.size else float("nan")

    def describe(self):
        s = f"theta {self.theta:g}, "
        if self.species == "mixture":
            s += f"R {self.R:g}, C_i {self.Ci:g}, "
        else:
            s += f"pure {self.species}, "
        return s + f"mu_ri {self.mu_con['ri']:g}"


def is_chute(path):
    """True for an inclined-chute case (validation/dem/templates/chute.in, or
    a file without a template attribute, as the synthetic cases); False for
    the planar shear cell (templates/shear.in), which has no slope and no
    free surface and is not a column case."""
    with h5py.File(path, "r") as f:
        t = _attr(f, "template", "") or ""
    return "shear" not in os.path.basename(str(t))


def load_cases(data=DEM_DATA, pattern="*"):
    """The inclined-chute cases in a data folder whose names match pattern
    (globs, comma-separated; a pattern that matches nothing is no error).
    Planar shear cases (is_chute False) are left out: they are no column."""
    files = set()
    for pat in pattern.split(","):
        files |= set(glob.glob(os.path.join(data, pat.strip() + ".h5")))
    return [DemCase(f) for f in sorted(files) if is_chute(f)]


def queued_cases():
    """Names of the inclined-chute cases in the DEM queue
    (validation/dem/queue/reference.txt; planar shear cases, --template
    shear, are no column case and are left out)."""
    names = []
    if os.path.exists(DEM_QUEUE):
        for line in open(DEM_QUEUE):
            line = line.split("#", 1)[0].split()
            if line and not ("--template" in line and "shear" in line):
                names.append(line[0])
    return names


# ---------------------------------------------------------------- rheology

def muI(I, mu1, mu2, I0):
    """Eq. 1"""
    return mu1 + (mu2 - mu1)/(1 + I0/np.asarray(I, dtype=float))


def contact_probs(Ci, d_r, d_i):
    """Eqs. 3-5 in the symmetric form p_k = (C_k/d_k^2)/sum_j(C_j/d_j^2)."""
    Ci = np.asarray(Ci, dtype=float)
    wr, wi = (1 - Ci)/d_r**2, Ci/d_i**2
    pi_ = wi/(wr + wi)
    pr = 1 - pi_
    return pr**2, pi_**2, 1 - pr**2 - pi_**2


def fit_single_phase(cases, species, mu_con, steady_only=False):
    """mu(I) fit (Eq. 1) of the bulk slabs of the flowing pure cases of one
    species and contact friction: mu = tau/P against I per layer (scipy
    curve_fit). Every flowing case counts, also one that ran to its end
    time without meeting the DEM's steadiness test (listed in `unsteady`;
    its bulk mu = tau/P still follows the momentum balance, validation/
    profiles reports the fit without it as a sensitivity); static cases
    (below the flowing range) have no I and are left out. steady_only: the
    steady cases only. Three coefficients from three or more angles; with
    two angles mu2 is held at Table 1 and mu1, I0 are fitted; with one
    angle (or none) the fit falls back to Table 1 (a single angle gives one
    cluster of (I, mu) and cannot separate the coefficients)."""
    from scipy.optimize import curve_fit
    sel = [c for c in cases if c.species == species and c.flowing and (c.steady or not steady_only)
           and abs(c.mu_con["rr" if species == "rock" else "ii"] - mu_con) < 1e-9]
    t1 = TABLE1[mu_con]
    I = np.concatenate([c.p["I"][c.bulk] for c in sel]) if sel else np.zeros(0)
    mu = np.concatenate([c.p["mu"][c.bulk] for c in sel]) if sel else np.zeros(0)
    angles = sorted({c.theta for c in sel})
    out = {"species": species, "mu_con": mu_con, "cases": [c.name for c in sel],
           "unsteady": [c.name for c in sel if not c.steady],
           "angles": angles, "n_layers": int(I.size), "I": I, "mu": mu, "table1": t1,
           "law": t1, "stderr": (float("nan"),)*3, "mode": "Table 1 (no flowing DEM case)"}
    if len(angles) == 1:
        out["mode"] = f"Table 1 (only one angle, {angles[0]:g} deg, in the DEM set)"
    elif len(angles) == 2:
        try:
            (m1, i0), cov = curve_fit(lambda x, a, b: muI(x, a, t1[1], b), I, mu,
                                      p0=(t1[0], t1[2]), bounds=([0, 1e-4], [t1[1] - 1e-3, 10]))
            e = np.sqrt(np.diag(cov))
            out.update(law=(m1, t1[1], i0), stderr=(e[0], float("nan"), e[1]),
                       mode="fit of mu1, I0 (two angles; mu2 from Table 1)")
        except (RuntimeError, ValueError) as err:
            out["mode"] = f"Table 1 (fit failed: {err})"
    elif len(angles) >= 3:
        try:
            law, cov = curve_fit(muI, I, mu, p0=t1, bounds=([0, 0, 1e-4], [2, 3, 10]))
            out.update(law=tuple(law), stderr=tuple(np.sqrt(np.diag(cov))),
                       mode=f"fit of mu1, mu2, I0 ({len(angles)} angles)")
        except (RuntimeError, ValueError) as err:
            out["mode"] = f"Table 1 (fit failed: {err})"
    out["fitted"] = not out["mode"].startswith("Table 1")
    return out


def own_fits(cases):
    """Our single-phase fits keyed by contact friction: pure rock (mu_con
    0.6) and pure ice (0.01) of our DEM set, from every flowing case; each
    with `steady_only`, the same fit of the steady cases alone (None when
    every case is steady)."""
    out = {}
    for mc, sp in ((0.6, "rock"), (0.01, "ice")):
        f = fit_single_phase(cases, sp, mc)
        f["steady_only"] = fit_single_phase(cases, sp, mc, steady_only=True) if f["unsteady"] else None
        out[mc] = f
    return out


def coefficient_set(case, which, fits=None):
    """Contact laws rr, ii, ri of a case: 'table1' (Table 1 rows by contact
    friction) or 'own' (our fits by contact friction; Table 1 where our DEM
    set has no single-phase case of that friction, flagged in notes)."""
    laws, notes = {}, []
    for k in ("rr", "ii", "ri"):
        m = case.mu_con[k]
        key = min(TABLE1, key=lambda x: abs(x - m))
        if abs(key - m) > 1e-9:
            raise ValueError(f"{case.name}: no Table 1 row for mu_con {m}")
        if which == "own" and fits is not None and key in fits and fits[key]["fitted"]:
            laws[k] = tuple(float(x) for x in fits[key]["law"])
        else:
            laws[k] = TABLE1[key]
            if which == "own":
                notes.append(f"{k}: Table 1 (mu_con {m:g}: "
                             + (fits[key]["mode"] if fits and key in fits else "no single-phase DEM case")
                             + ")")
    return laws, notes


# ---------------------------------------------------------------- ngfColumn cases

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
// made by validation/profiles/demValidation.py for DEM case {case.name}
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


def _read_csv(path):
    rows = [r for r in open(path) if not r.startswith("#")]
    keys = rows[0].strip().split(",")
    data = np.array([[float(x) for x in r.strip().split(",")] for r in rows[1:]])
    return {k: data[:, i] for i, k in enumerate(keys)}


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
        res["profile"] = _read_csv(os.path.join(path, "postProcessing", "ngfColumn", "profile.csv"))
    return res


def slab_average(case, z_model, u_model, n=41):
    """Model speed averaged over each flowing DEM slab's part inside [0, H]
    (z_model from the base [m]); in units of sqrt(gH)."""
    lo = np.clip(case.z_lo[case.layers] - case.z_bed, 0, case.H)
    hi = np.clip(case.z_hi[case.layers] - case.z_bed, 0, case.H)
    out = np.empty(lo.size)
    for k, (a, b) in enumerate(zip(lo, hi)):
        zz = np.linspace(a, b, n)
        out[k] = np.mean(np.interp(zz, z_model, u_model))
    return out/case.sqrtgH


def metrics(u, up, floor=U_FLOOR):
    """Appendix B: RMSLE (Eq. B1, natural log; a zero prediction counts as
    `floor`) and Theil's T (Eq. B2); plus the count of zero predictions."""
    u = np.asarray(u, dtype=float)
    up = np.asarray(up, dtype=float)
    if u.size == 0:
        return {"RMSLE": float("nan"), "T": float("nan"), "n": 0, "n_zero": 0}
    rms = lambda x: math.sqrt(float(np.mean(np.square(x))))
    den = rms(u) + rms(up)
    T = rms(u - up)/den if den > 0 else float("nan")
    ok = u > 0
    L = np.log(u[ok]) - np.log(np.maximum(up[ok], floor))
    return {"RMSLE": math.sqrt(float(np.mean(L**2))) if L.size else float("nan"), "T": T,
            "n": int(u.size), "n_zero": int(np.sum(up[ok] <= 0))}


def machine():
    """CPU model and core count (lscpu), the load at the time of the call."""
    model = "unknown"
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "loadavg": os.getloadavg()[0]}


# ---------------------------------------------------------------- rockIceFoam chute2D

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
    U = _read_csv(os.path.join(col, last, "column_U.csv"))
    zc, u = U["z"], U["U_0"]
    keep = zc < case.H
    prof = {"z": np.concatenate([[0.0], zc[keep], [case.H]]),
            "u": np.concatenate([[0.0], u[keep], [np.interp(case.H, zc, u)]])}
    alpha = float("nan"), float("nan")
    for f in os.listdir(os.path.join(col, last)):
        if "alpha.granular" in f:
            A = _read_csv(os.path.join(col, last, f))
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
