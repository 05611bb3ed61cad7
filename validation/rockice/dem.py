"""DEM reference cases (validation/dem/data/<case>.h5, see
validation/dem/README.md): their layer-wise profiles and the derived
quantities of the continuum-against-DEM studies, and the single-phase mu(I)
fits (Cui et al. Eq. 1) of their bulk layers.

A DEM case has layer-wise profiles in slabs of 2 small diameters from the
floor; the flowing layer runs from z_bed to z_surface (H = z_surface - z_bed,
where the flowing solid fraction crosses half its peak). The model's z = 0 is
z_bed.

- layers: slabs whose centre lies inside (z_bed, z_surface) and whose DEM
  speed is positive: the "flowing layers" j of Cui et al. Appendix B
  (creeping layers included).
- bulk: slabs one slab away from bed and surface (the mu(I) fits).
"""
import glob
import math
import os

import h5py
import numpy as np

from rockice.reference import TABLE1, muI

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEM_DATA = os.environ.get("DEM_DATA", os.path.join(ROOT, "validation", "dem", "data"))
DEM_QUEUE = os.path.join(ROOT, "validation", "dem", "queue", "reference.txt")

G = 9.81
U_STATIC = 0.05         # [sqrt(gH)] a layer whose surface speed stays below this does not flow:
                        # the DEM study's criterion (validation/dem/analyse.py: a case flows
                        # when u_s/sqrt(gH) > 0.05), used when a case has no `static` attribute
                        # (a chute started from rest below its flowing range keeps creeping
                        # intermittently at a few 0.01 sqrt(gH): rock_t19); also rockIceFoam's
                        # outcome, which has no exact static state


def rel(path):
    """A path relative to the repository (never an absolute path of this
    machine in a written file)."""
    return os.path.relpath(os.path.abspath(path), ROOT)


def attribute(f, k, default=None):
    """An HDF5 file's attribute k as a Python value (bytes decoded, numpy
    scalars as Python numbers)."""
    v = f.attrs.get(k, default)
    if isinstance(v, bytes):
        v = v.decode()
    if isinstance(v, np.generic):
        v = v.item()
    return v


def segregation_case(path):
    """A DEM chute mixture as the segregation study reads it: its
    parameters, H and bed height, steadiness, the averaging window, the
    time series of the species' centres of mass and the final slab
    profiles of u and C_i."""
    with h5py.File(path, "r") as f:
        p = {k: attribute(f, k) for k in f.attrs if k.startswith("params.")}
        case = {
            "name": os.path.splitext(os.path.basename(path))[0],
            "path": path,
            "Ci": float(p.get("params.Ci", float("nan"))),
            "R": float(p.get("params.R", 1)),
            "theta": float(p.get("params.theta")),
            "mu_rr": float(p.get("params.mu_rr", 0.6)),
            "mu_ii": float(p.get("params.mu_ii", 0.01)),
            "mu_ri": float(p.get("params.mu_ri", 0.01)),
            "dS": float(p.get("params.dS", 0.005)),
            "rhoR": float(p.get("params.rhoR", 2500)),
            "rhoI": float(p.get("params.rhoI", 1000)),
            "g": float(p.get("params.g", 9.81)),
            "H": float(attribute(f, "demProfiles.H_m")),
            "z_bed": float(attribute(f, "demProfiles.z_bed_m")),
            "steady": str(attribute(f, "steady", "")),
            "t_seg_runner": attribute(f, "t_seg_s", ""),
            "avg": (attribute(f, "average.t_start"), attribute(f, "average.t_end")),
        }
        ts = f["timeseries"]
        case["ts"] = {k: np.array(ts[k]) for k in ("t", "com_ice", "com_rock", "dCOM_over_fin")}
        pr = f["profiles"]
        case["prof"] = {k: np.array(pr[k]) for k in ("z", "z_lo", "z_hi", "u", "C_i")}
    return case


def _bool(v):
    return v in (True, 1, "True", "true", "1")


class DemCase:
    """One DEM reference case and the derived quantities the studies need."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.splitext(os.path.basename(path))[0]
        with h5py.File(path, "r") as f:
            self.attrs = {k: attribute(f, k) for k in f.attrs}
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
        t = attribute(f, "template", "") or ""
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
