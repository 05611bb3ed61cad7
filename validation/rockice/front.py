"""Front measures of a chute3D release (tutorials/chute3D: plotFront.py,
frontIce.py, compareBeds.py): the distance of every cell along the bed line
of system/chuteGeometry, the time folders of a case, the front position
(the farthest cell with alpha > 0.5) against time, the ice fraction of the
leading fraction of the granular volume, and the granular volume balance of
the granularVolume and granularOutflow function objects.
"""
import math
import os
import re

import numpy as np

from rockice.foam import internal_field

ALPHA_MIN = 1e-3     # below: the mist of alpha that the displaced air carries


def entry(path, key):
    """The number of the first 'key value;' of a dictionary (// comments dropped)."""
    text = re.sub(r"//.*", "", open(path).read())
    return float(re.search(r"(?<![\w.])" + key + r"\s+([-\d.eE+]+)\s*;", text).group(1))


def chute_length(geo):
    """L1, the length of the chute along the bed, from system/chuteGeometry."""
    return -entry(geo, "xTop")/math.cos(math.radians(entry(geo, "theta")))


def bed_distance(case):
    """(x, s) of every cell (0/C): s the distance along the bed,
    (x - xTop)/cos(theta) on the chute, L1 + x on the run-out."""
    geo = os.path.join(case, "system", "chuteGeometry")
    th = math.radians(entry(geo, "theta"))
    xTop = entry(geo, "xTop")
    L1 = chute_length(geo)
    x = internal_field(os.path.join(case, "0", "C"))[:, 0]
    return x, np.where(x < 0, (x - xTop)/math.cos(th), L1 + x)


def time_folders(case):
    """(t, folder) of the case's time folders, in time order."""
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), os.path.join(case, d)))
        except ValueError:
            continue
    return sorted(out)


def front_history(case):
    """Rows (t, s_front, x_front, sum of alpha) of every time folder with
    alpha.granular: the front is the cell of largest s with alpha > 0.5."""
    x, s = bed_distance(case)
    rows = []
    for t, d in time_folders(case):
        f = os.path.join(d, "alpha.granular")
        if not os.path.isfile(f):
            continue
        a = internal_field(f)
        if a.ndim == 0:
            a = np.full(len(x), float(a))
        m = a > 0.5
        i = np.argmax(np.where(m, s, -np.inf))
        rows.append((t, s[i], x[i], a.sum()))
    rows.sort()
    return np.array(rows)


def front_fraction(s, alphaV, Ci, front):
    """(C_front, C_mean, s at the rear of the front) of one time: cells from
    the largest s down until the cumulative alpha V reaches front times the
    total (the last cell counted in part); C = sum(alpha V C_i)/sum(alpha V)
    over those cells and over every cell."""
    keep = alphaV > 0
    s, w, c = s[keep], alphaV[keep], Ci[keep]
    total = w.sum()
    if total <= 0:
        return float("nan"), float("nan"), float("nan")
    order = np.argsort(-s, kind="stable")
    w, c, s = w[order], c[order], s[order]
    cum = np.cumsum(w)
    target = front*total
    k = int(np.searchsorted(cum, target))       # the cell where the front ends
    wk = w[:k + 1].copy()
    wk[k] -= cum[k] - target                    # counted in part
    C_front = float(np.sum(wk*c[:k + 1])/target)
    C_mean = float(np.sum(w*c)/total)
    return C_front, C_mean, float(s[k])


def ice_history(case, front):
    """Rows (t, C_front, C_mean, C_front/C_mean, s at the rear of the front,
    granular volume) of every time folder with alpha.granular and Ci; cells
    with alpha below ALPHA_MIN are left out (0/V: the cell volumes)."""
    x, s = bed_distance(case)
    V = internal_field(os.path.join(case, "0", "V"))
    if V.ndim == 0:
        V = np.full(len(x), float(V))
    rows = []
    for t, d in time_folders(case):
        fa, fc = os.path.join(d, "alpha.granular"), os.path.join(d, "Ci")
        if not (os.path.isfile(fa) and os.path.isfile(fc)):
            continue
        a = internal_field(fa)
        c = internal_field(fc)
        a = np.full(len(x), float(a)) if a.ndim == 0 else a
        c = np.full(len(x), float(c)) if c.ndim == 0 else c
        aV = np.where(a >= ALPHA_MIN, a, 0.0)*V
        Cf, Cm, sf = front_fraction(s, aV, np.clip(c, 0, 1), front)
        rows.append((t, Cf, Cm, Cf/Cm if Cm > 0 else float("nan"), sf, aV.sum()))
    rows.sort()
    return np.array(rows)


def read_dat(path):
    """(t, value) rows of a function object's .dat file."""
    rows = []
    for line in open(path):
        if line.startswith("#"):
            continue
        parts = line.split()
        rows.append((float(parts[0]), float(parts[1])))
    return np.array(rows)


def granular_balance(case):
    """(relative balance error, outflow fraction): the granular volume at the
    last step against the first step's less the outflow through the
    atmosphere in between (both function objects write every step); None
    without that output."""
    pp = os.path.join(case, "postProcessing")
    try:
        V = read_dat(os.path.join(pp, "granularVolume", "0", "volFieldValue.dat"))
        F = read_dat(os.path.join(pp, "granularOutflow", "0", "surfaceFieldValue.dat"))
    except OSError:
        return None
    n = min(len(V), len(F))
    V, F = V[:n], F[:n]
    out = np.sum(F[1:, 1]*np.diff(F[:, 0]))
    return (V[-1, 1] - V[0, 1] + out)/V[0, 1], out/V[0, 1]
