#!/usr/bin/python3
"""End-to-end check: a tiny chute (about 200 spheres, a few thousand flow steps)
through runCase and demProfiles; then sanity checks on the HDF5 profile.

    /usr/bin/python3 validation/dem/tests/tinyChute.py WORKDIR
"""
import math
import os
import subprocess
import sys

import h5py
import numpy as np
from rockice import reference, study

HERE = os.path.dirname(os.path.abspath(__file__))
DEM = os.path.dirname(HERE)
ROOT = os.path.abspath(os.path.join(DEM, "..", ".."))
BIN = os.environ.get("DEMPROFILES", os.path.join(ROOT, "applications", "utilities", "demProfiles",
                                                  "build", "demProfiles"))
work = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "tinyChute.work")
os.makedirs(work, exist_ok=True)
name = "tiny_mix"
cmd = [sys.executable, os.path.join(DEM, "runCase"), name, "--work", work, "--Lxd", "6", "--Lyd", "4",
       "--Hd", "6", "--Ci", "0.5", "--R", "1", "--theta", "24", "--chunk", "0.05",
       "--tmin", "1", "--tmax", "1", "--no-steady", "--tavg", "0.04", "--tdump", "0.01", "--progress", "5"]
print(" ".join(cmd), flush=True)
subprocess.run(cmd, check=True)
out = os.path.join(work, name + ".h5")
subprocess.run([BIN, os.path.join(work, name), "-o", out], check=True)
fails = []
with h5py.File(out, "r") as f:
    p = f["profiles"]
    a = f.attrs
    for k in ("params.theta", "params.Ci", "params.R", "params.mu_ri", "liggghts_version", "particles",
              "wall_total_s", "steps_total", "cores", "average.t_start", "average.t_end",
              "runner_command", "demProfiles.command", "demProfiles.n_frames"):
        if k not in a:
            fails.append("missing attribute " + k)
    nf = a["demProfiles.n_frames"]
    if nf < 4:
        fails.append("expected >= 4 frames, got %g" % nf)
    phi = p["phi"][:]
    if not (0.35 < phi.max() < 0.7):
        fails.append("peak solid fraction %.3f outside (0.35, 0.7)" % phi.max())
    P = p["P"][:]
    z = p["z"][:]
    zb, zs = a["demProfiles.z_bed_m"], a["demProfiles.z_surface_m"]
    inside = (z > zb + 0.005) & (z < zs - 0.005)
    if inside.sum() < 1:
        fails.append("no slab inside the layer")
    # contact pressure against the weight of the spheres above (within 35 %: short, unsteady run)
    rho = np.nan_to_num(p["rho"][:])
    h = a["demProfiles.slab_thickness_m"]
    w = np.cumsum((rho * phi * h)[::-1])[::-1] * 9.81 * math.cos(math.radians(24))
    wmid = w - 0.5 * rho * phi * h * 9.81 * math.cos(math.radians(24))
    for j in np.where(inside)[0]:
        if not (0.65 < P[j] / wmid[j] < 1.35):
            fails.append("slab %d: P %.1f Pa vs weight above %.1f Pa" % (j, P[j], wmid[j]))
    fr = p["f_rr"][:] + p["f_ii"][:] + p["f_ri"][:]
    if not np.allclose(fr[inside], 1.0):
        fails.append("contact fractions do not sum to 1")
    ts = f["timeseries"]
    if len(ts["t"]) < 5 or not np.all(np.isfinite(ts["dCOM_over_fin"][:])):
        fails.append("bad COM time series")
# a truncated copy of the dumps must fail cleanly
tr = os.path.join(work, "truncated")
os.makedirs(os.path.join(tr, "dumps"), exist_ok=True)
src = open(os.path.join(work, name, "dumps", "atoms.dump")).read().splitlines(True)
open(os.path.join(tr, "dumps", "atoms.dump"), "w").writelines(src[:-3])
open(os.path.join(tr, "dumps", "contacts.dump"), "w").write(
    open(os.path.join(work, name, "dumps", "contacts.dump")).read())
r = subprocess.run([BIN, tr, "-o", os.path.join(work, "trunc.h5")], capture_output=True, text=True)
if r.returncode != 1 or "atoms.dump:" not in r.stderr or os.path.exists(os.path.join(work, "trunc.h5")):
    fails.append("truncated dump not rejected cleanly: rc %d, %s" % (r.returncode, r.stderr.strip()))
print(r.stderr.strip())
# the planar shear cell: the lid carries P, so the middle slabs must carry about P
cmd = [sys.executable, os.path.join(DEM, "runCase"), "tiny_shear", "--template", "shear", "--work", work,
       "--Lxd", "6", "--Lyd", "4", "--Hd", "6", "--Ci", "0.5", "--mu_ri", "0.1", "--P", "1000", "--gd", "10",
       "--chunk", "0.05", "--tmin", "1", "--tmax", "1", "--no-steady", "--tavg", "0.03", "--tdump", "0.01",
       "--progress", "5"]
print(" ".join(cmd), flush=True)
subprocess.run(cmd, check=True)
out2 = os.path.join(work, "tiny_shear.h5")
subprocess.run([BIN, os.path.join(work, "tiny_shear"), "-o", out2], check=True)
with h5py.File(out2, "r") as f:
    p = f["profiles"]
    zb, zs = f.attrs["demProfiles.z_bed_m"], f.attrs["demProfiles.z_surface_m"]
    mid = np.argmin(abs(p["z"][:] - 0.5 * (zb + zs)))
    if not (0.75 < p["P"][mid] / 1000.0 < 1.25):
        fails.append("shear cell: middle-slab P %.0f Pa vs 1000 Pa on the lid" % p["P"][mid])
    if not (p["u"][mid] > 0 and 0 < p["mu"][mid] < 1):
        fails.append("shear cell: middle slab u %.3g, mu %.3g" % (p["u"][mid], p["mu"][mid]))
# the study's planar-shear analysis (analyse.py) on the tiny cell: finite bulk
# mu and I, contact fractions of the bulk summing to 1, Eq. 2 finite, and the
# u(z) fit rising with z like the imposed profile; then the whole study runs on
# the two tiny profiles and reports the shear case as in
analyse = study.import_script("validation/dem/analyse.py")
tc = analyse.load(out2)
# the tiny cell is 6 d thick: keep the slabs at least 1 d from the walls
sa = analyse.shear_analysis(tc, excl_d=1.0)
print("tiny shear analysis: %s" % {k: (round(v, 4) if isinstance(v, float) else v) for k, v in sa.items()})
if sa["n_bulk"] < 1:
    fails.append("shear analysis: no bulk slab")
else:
    for k in ("mu", "I", "Ci", "f_rr", "f_ii", "f_ri", "p_rr", "p_ii", "p_ri", "mu_eq2", "mu_eq2_f", "gd_profile"):
        if not np.isfinite(sa[k]):
            fails.append("shear analysis: %s not finite" % k)
    if not (0 < sa["mu"] < 1 and sa["I"] > 0):
        fails.append("shear analysis: bulk mu %.3g, I %.3g" % (sa["mu"], sa["I"]))
    if abs(sa["f_rr"] + sa["f_ii"] + sa["f_ri"] - 1) > 1e-12:
        fails.append("shear analysis: contact fractions sum to %.15g" % (sa["f_rr"] + sa["f_ii"] + sa["f_ri"]))
    if abs(sa["p_rr"] + sa["p_ii"] + sa["p_ri"] - 1) > 1e-12:
        fails.append("shear analysis: Eqs. 3-5 probabilities sum to %.15g" % (sa["p_rr"] + sa["p_ii"] + sa["p_ri"]))
    # Eq. 2 bounds: the mixture law lies between the single-phase planar-shear laws at the same I
    lo = reference.muI(sa["I_min"], *reference.TABLE1_SHEAR[0.01])
    hi = reference.muI(sa["I_max"], *reference.TABLE1_SHEAR[0.6])
    if not (lo <= sa["mu_eq2"] <= hi):
        fails.append("shear analysis: Eq. 2 mu %.4f outside the single-phase laws [%.4f, %.4f]" % (
            sa["mu_eq2"], lo, hi))
    if sa["n_bulk"] >= 2 and not sa["gd_fit"] > 0:
        fails.append("shear analysis: u(z) fit slope %.3g not positive" % sa["gd_fit"])
sdir = os.path.join(work, "study")
os.makedirs(os.path.join(sdir, "runs"), exist_ok=True)
for nm, h5 in ((name, out), ("tiny_shear", out2)):
    os.symlink(h5, os.path.join(sdir, nm + ".h5"))
    os.symlink(os.path.join(work, nm, "case.json"), os.path.join(sdir, "runs", nm + ".json"))
with open(os.path.join(sdir, "queue.txt"), "w") as f:
    f.write("tiny_mix --Ci 0.5\ntiny_shear --template shear --Ci 0.5\n")
env = dict(os.environ, DEM_DATA=sdir, DEM_PLOTS=os.path.join(sdir, "plots"),
           DEM_STUDY=os.path.join(sdir, "study.md"), DEM_QUEUE=os.path.join(sdir, "queue.txt"))
r = subprocess.run([sys.executable, os.path.join(DEM, "analyse.py")], env=env, capture_output=True, text=True)
study = open(os.path.join(sdir, "study.md")).read() if os.path.exists(os.path.join(sdir, "study.md")) else ""
if r.returncode != 0:
    fails.append("analyse.py on the tiny profiles failed: %s" % r.stderr.strip()[-500:])
elif "1 of the 1 planar-shear cases" not in study or "| tiny_shear | shear |" not in study:
    fails.append("analyse.py: the study does not report the tiny shear case")
if fails:
    print("tinyChute: FAILED\n  " + "\n  ".join(fails))
    sys.exit(1)
print("tinyChute: OK (%s)" % out)
