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
if fails:
    print("tinyChute: FAILED\n  " + "\n  ".join(fails))
    sys.exit(1)
print("tinyChute: OK (%s)" % out)
