#!/usr/bin/python3
"""Hard-case matrix of the steady column solver (ngfColumn).

Each case is a real case folder (constant/granularProperties and
system/ngfColumnDict, written here) run through the ngfColumn binary, on the
singular places of the mixture law: slopes just above
mu1bar and just below mu2bar of each species and of mixtures, slopes above
mu2bar (accelerating), the concentration edges C_i = 0, 0.001, 0.999, 1,
sharp and inverted steps, R = 0.5 and 2, layers of 5, 10 and 40 small
diameters, cells from d/10 to 5 d, and lambda from 0 to 2.

Every case asserts:
  - the outcome: exit 0 with a profile, or exit 2 with "no steady state" and
    nothing written when tan(theta) >= mu2bar somewhere;
  - no NaN or Inf in any column; G >= 0; u non-decreasing;
  - bounded velocity: G <= max G_loc (the discrete maximum principle of the
    M-matrix; G_loc from the same case run with lambda = 0), so
    u(H) <= tan(theta) H max G_loc;
  - mesh convergence: the surface velocity changes by less than 5 % from N
    to 2N cells (and less than from N/2 to N, or below 1e-6 relative).
Prints one line per case with PASS/FAIL and the figure that decided it, and
'N passed, N failed'. Exit status 0 only if every case passes.

    ngfColumnMatrix.py [--only SUBSTRING] [--keep]
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

from rockice import reference

D_SMALL = 0.005
LAWS = {"rock": reference.ROCK_ROCK, "ice": reference.ICE_ICE}   # Table 1, gravity-driven
# the contact laws of a case unless it sets its own (granularProperties muI):
# Table 1, with the ice law for rock-ice contacts (friction 0.01)
CONTACT_LAWS = {"rockRock": LAWS["rock"], "iceIce": LAWS["ice"], "rockIce": LAWS["ice"]}

HEADER = """FoamFile
{{
    version 2.0; format ascii; class dictionary; object {obj};
}}
"""


def mixture_law(Ci, R, laws=None):
    """The mixture's (mu1, mu2, I0) for a uniform C_i and size ratio R
    (rockice.reference, Eqs. 2-5). laws: the contact laws {"rockRock",
    "iceIce", "rockIce"} -> (mu1, mu2, I0); default CONTACT_LAWS."""
    laws = CONTACT_LAWS if laws is None else laws
    probs = reference.contact_probs(Ci, *reference.diameters(R, D_SMALL))
    return reference.mixture_law(*probs, {"rr": laws["rockRock"], "ii": laws["iceIce"], "ri": laws["rockIce"]})


def write_case(folder, c):
    R = c.get("R", 1.0)
    dr, di = reference.diameters(R, D_SMALL)
    os.makedirs(os.path.join(folder, "constant"))
    os.makedirs(os.path.join(folder, "system"))
    lam = c.get("lambda", 0.4)
    props = HEADER.format(obj="granularProperties") + f"""
rheology    {'nonLocal' if lam > 0 else 'local'};
mixture     {c.get('mixture', 'contactProbability')};
segregation none;
phi         0.6;
species {{ rock {{ d {dr}; rho 2500; }} ice {{ d {di}; rho 1000; }} }}
muI
{{
    rockRock {{ mu1 {LAWS['rock'][0]}; mu2 {LAWS['rock'][1]}; I0 {LAWS['rock'][2]}; }}
    iceIce   {{ mu1 {LAWS['ice'][0]}; mu2 {LAWS['ice'][1]}; I0 {LAWS['ice'][2]}; }}
    rockIce  {{ mu1 {LAWS['ice'][0]}; mu2 {LAWS['ice'][1]}; I0 {LAWS['ice'][2]}; }}
}}
oneSpeciesCoeffs {{ species {c.get('species', 'rock')}; }}
nonLocalCoeffs {{ lambda {max(lam, 1e-12)}; }}
"""
    open(os.path.join(folder, "constant", "granularProperties"), "w").write(props)
    H = c["Hd"]*D_SMALL
    conc = c.get("conc", ("uniform", 0.5))
    if conc[0] == "uniform":
        cd = f"type uniform; value {conc[1]};"
    else:
        cd = f"type step; zStep {0.5*H}; below {conc[1]}; above {conc[2]};"
    col = HEADER.format(obj="ngfColumnDict") + f"""
theta {c['theta']:.12g};
H {H};
nCells {c['N']};
mesh {c.get('mesh', 'uniform')};
concentration {{ {cd} }}
"""
    open(os.path.join(folder, "system", "ngfColumnDict"), "w").write(col)


def run(folder, N=None, lam=None, out="postProcessing/ngfColumn"):
    cmd = ["ngfColumn", "-case", folder, "-quiet", "-output", out]
    if N is not None:
        cmd += ["-nCells", str(N)]
    if lam is not None:
        cmd += ["-lambda", repr(lam)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    prof = None
    path = os.path.join(folder, out, "profile.csv")
    if os.path.exists(path):
        rows = [r for r in open(path) if not r.startswith("#")]
        t = list(csv.DictReader(rows))
        prof = {k: [float(r[k]) for r in t] for k in t[0]} if t else {}
    return p.returncode, p.stdout + p.stderr, prof


def check(folder, c):
    """Returns (passed, figure)."""
    rc, log, prof = run(folder)
    if c.get("expect") == "accelerating":
        wrote = os.path.exists(os.path.join(folder, "postProcessing", "ngfColumn", "profile.csv"))
        ok = rc == 2 and "no steady state" in log and not wrote
        z = log.split("z/H = ")[1].split(")")[0] if "z/H = " in log else "?"
        return ok, f"exit {rc}, 'no steady state' at z/H = {z}" + (", output left" if wrote else "")
    if rc != 0 or prof is None:
        return False, f"exit {rc}: {log.strip().splitlines()[-1] if log.strip() else ''}"

    vals = [v for col in prof.values() for v in col]
    if not all(math.isfinite(v) for v in vals):
        return False, "NaN/Inf in the profile"
    G, u = prof["G"], prof["u"]
    if min(G) < 0:
        return False, f"min G = {min(G):.3e} < 0"
    if any(b < a for a, b in zip(u, u[1:])):
        return False, "u decreases somewhere"
    if c.get("expect") == "static":
        return max(u) == 0, f"static: max u = {max(u):.1e}"

    lam = c.get("lambda", 0.4)
    figure = []
    if lam > 0:
        _, _, loc = run(folder, lam=0, out="postProcessing/local")
        gmax = max(loc["G"])
        ratio = max(G)/gmax if gmax > 0 else 0
        figure.append(f"max G / max G_loc = {ratio:.3f}")
        if ratio > 1 + 1e-9:
            return False, ", ".join(figure)
    # mesh convergence of the surface velocity
    N = c["N"]
    _, _, fine = run(folder, N=2*N, out="postProcessing/fine")
    _, _, coarse = run(folder, N=max(N//2, 2), out="postProcessing/coarse")
    us, uf, uc = u[-1], fine["u"][-1], coarse["u"][-1]
    if uf == 0:
        return us == 0, "zero profile on both meshes"
    d1, d2 = abs(us - uf)/uf, abs(uc - us)/uf
    figure.append(f"u_s change N->2N {d1:.1e} (N/2->N {d2:.1e})")
    ok = d1 < 0.05 and (d1 <= d2 or d1 < 1e-6)
    return ok, ", ".join(figure)


def cases():
    out = []
    deg = math.degrees

    def add(name, **kw):
        kw.setdefault("Hd", 20)
        kw.setdefault("N", 200)
        out.append((name, kw))

    # Each species alone, and mixtures: just above mu1bar, just below mu2bar, above mu2bar
    for label, Ci, R, extra in (
        ("rock", 0.0, 1, dict(mixture="oneSpecies", species="rock")),
        ("ice", 1.0, 1, dict(mixture="oneSpecies", species="ice")),
        ("mix R1 Ci0.5", 0.5, 1, {}),
        ("mix R0.5 Ci0.5", 0.5, 0.5, {}),
        ("mix R2 Ci0.5", 0.5, 2, {}),
    ):
        mu1, mu2, _ = mixture_law(Ci, R)
        base = dict(R=R, conc=("uniform", Ci), **extra)
        for lam in (0, 0.4):
            add(f"{label} theta=atan(1.001 mu1bar) lambda {lam}",
                theta=deg(math.atan(mu1*1.001)), **{**base, "lambda": lam})
            add(f"{label} theta=atan(0.999 mu2bar) lambda {lam}",
                theta=deg(math.atan(mu2*0.999)), **{**base, "lambda": lam})
        add(f"{label} theta=atan(mu2bar + 0.01)", theta=deg(math.atan(mu2 + 0.01)),
            expect="accelerating", **base)
        add(f"{label} theta=atan(0.9 mu1bar) static", theta=deg(math.atan(mu1*0.9)),
            expect="static", **base)

    # Concentration edges and steps (R = 0.7, the paper's creeping case, 16 deg)
    for Ci in (0.0, 0.001, 0.5, 0.999, 1.0):
        th = 25 if Ci < 0.01 else 16
        add(f"C_i = {Ci} uniform, {th} deg", theta=th, R=0.7, conc=("uniform", Ci))
    add("step 0.3/0.95 (ice-rich on top), 16 deg", theta=16, R=0.7, conc=("step", 0.3, 0.95))
    add("inverted step 0.95/0.3 (rock over ice), 16 deg", theta=16, R=0.7, conc=("step", 0.95, 0.3))
    add("step 0/1 (pure rock under pure ice), 16 deg", theta=16, R=0.7, conc=("step", 0.0, 1.0))
    add("inverted step 1/0, 22 deg", theta=22, R=0.7, conc=("step", 1.0, 0.0))
    add("step 0.3/0.95 local, 16 deg", theta=16, R=0.7, conc=("step", 0.3, 0.95), **{"lambda": 0})

    # Size ratios at the ends of the range
    for R in (0.5, 2):
        add(f"R = {R} step 0.2/0.9, 18 deg", theta=18, R=R, conc=("step", 0.2, 0.9))

    # Thin and thick layers
    for Hd in (5, 10, 40):
        add(f"layer {Hd} d, rock 25 deg", theta=25, Hd=Hd, N=10*Hd,
            mixture="oneSpecies", conc=("uniform", 0.0))
        add(f"layer {Hd} d, step 0.3/0.95 16 deg", theta=16, Hd=Hd, N=10*Hd, R=0.7,
            conc=("step", 0.3, 0.95))

    # Cells from d/10 to 5 d on a 20 d layer
    for N, label in ((200, "d/10"), (40, "d/2"), (20, "d"), (4, "5 d")):
        add(f"dz = {label}, step 0.3/0.95 16 deg", theta=16, N=N, R=0.7, conc=("step", 0.3, 0.95))
    add("dz = d/10 surface-graded mesh, rock 25 deg local", theta=25, N=200,
        mixture="oneSpecies", mesh="surfaceGraded", **{"lambda": 0})

    # lambda from 0 to 2
    for lam in (0, 0.01, 0.1, 0.4, 1.0, 2.0):
        add(f"lambda = {lam}, step 0.3/0.95 16 deg", theta=16, R=0.7,
            conc=("step", 0.3, 0.95), **{"lambda": lam})
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", default="")
    ap.add_argument("--keep", action="store_true", help="keep the case folders")
    args = ap.parse_args()
    if not shutil.which("ngfColumn"):
        sys.exit("ngfColumnMatrix: ngfColumn not on PATH (source etc/bashrc, build with ./Allwmake)")
    tmp = tempfile.mkdtemp(prefix="hardCases.")
    npass = nfail = 0
    rows = []
    for k, (name, c) in enumerate(cases()):
        if args.only not in name:
            continue
        folder = os.path.join(tmp, f"case{k:03d}")
        write_case(folder, c)
        ok, figure = check(folder, c)
        npass += ok
        nfail += not ok
        line = f"{'PASS' if ok else 'FAIL'}  {k:3d}  {name:<55s} {figure}"
        rows.append(line)
        print(line, flush=True)
    if not args.keep:
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print("case folders kept in", tmp)
    print(f"{npass} passed, {nfail} failed")
    sys.exit(0 if nfail == 0 else 1)


if __name__ == "__main__":
    main()
