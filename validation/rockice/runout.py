"""Run-out measures of depth profiles h(x, t) of a 2D release or column
collapse, from a DEM reference (validation/dem/data/releases/<case>.h5) or a
continuum run (tutorials/release2D releaseProfiles.py, tutorials/columnCollapse
collapse.py): the front as a volume quantile along x, the centre of mass, the
tip of the deposit, and a run's errors against the DEM's.

The tip is a run-out measure that a sub-grain tail cannot carry:
tip_from_centre ends the deposit's contiguous part from its centre of mass
on that is at least a given depth deep (the releases), tip_from_deepest
where h falls through a depth from the deepest column down-stream, linear
between column centres (the collapses).
"""
import json

import numpy as np


def read_dem_release(path):
    """A DEM release or collapse (validation/dem/data/releases/<case>.h5):
    its frames' times, depth profiles h(x, t) and h_ice, and metadata."""
    import h5py
    with h5py.File(path, "r") as f:
        return {"t": f["frames/t"][:], "x": f["profiles/x"][:], "h": f["profiles/h"][:],
                "h_ice": f["profiles/h_ice"][:], "Ci_front10": f["frames/Ci_front10"][:],
                "bin": float(f.attrs["demRelease.bin_m"]), "x_break": float(f.attrs["demRelease.x_break_m"]),
                "wall_s": float(f.attrs.get("wall_total_s", np.nan)), "name": str(f.attrs.get("name", b"")),
                "Ci_mean": float(f.attrs["demRelease.Ci_mean"]), "dS": float(f.attrs["params.dS"])}


def read_dem_collapse(path):
    """A DEM column collapse (demRelease HDF5 of a theta 0 release): the
    column, its material, the solid depth h(x) at release and at the end."""
    import h5py
    with h5py.File(path, "r") as f:
        at = f.attrs
        if float(at["params.theta"]) != 0.0:
            return None
        dS = float(at["params.dS"])
        Ci, layered = float(at["params.Ci"]), int(at["params.layered"])
        mat = "rock" if Ci == 0 else "ice" if Ci == 1 else "iceOverRock" if layered == 1 else None
        if mat is None:
            return None
        x, h = f["profiles/x"][:], f["profiles/h"][:]
        name = at["name"]
        name = name.decode() if isinstance(name, bytes) else str(name)
        return {"name": name, "path": path, "material": mat, "dS": dS,
                "L0": float(at["params.Lrd"]) * dS, "Lx": (float(at["params.Lsd"]) + float(at["params.Lhd"])) * dS,
                "x": x, "h0": h[0], "h": h[-1], "bin": float(x[1] - x[0]), "t_rest_s": float(at["t_rest_s"]),
                "wall_s": float(at["wall_total_s"]), "at_rest": bool(at["at_rest"])}


def read_run(path):
    """A releaseProfiles.py output (release.json) in read_dem_release's layout."""
    m = json.load(open(path))
    fr = m["frames"]
    return {"t": np.array([f["t"] for f in fr]), "x": np.array(m["x"]), "h": np.array([f["h"] for f in fr]),
            "h_ice": np.array([f["h_ice"] for f in fr]), "Ci_front10": np.array([f["Ci_front10"] for f in fr]),
            "bin": float(m["bin_m"]), "execution_s": m.get("execution_s"), "cells": m.get("cells"),
            "Ci_mean": m.get("Ci_mean", 0.0)}


def regrid(x, h, bin_w, n):
    """Column sums of h (solid depth per column of width x[1]-x[0]) onto n
    columns of bin_w from x = 0."""
    w = x[1] - x[0]
    edges = np.arange(n + 1) * bin_w
    h = np.atleast_2d(h)
    cum = np.concatenate([np.zeros((h.shape[0], 1)), np.cumsum(h * w, axis=1)], axis=1)
    xe = np.concatenate([[x[0] - 0.5 * w], x + 0.5 * w])
    return np.array([np.diff(np.interp(edges, xe, c)) for c in cum]) / bin_w


def front(xc, h, q):
    """The q volume quantile along x of each row of h."""
    c = np.cumsum(h, axis=-1)
    return np.array([np.interp(q * row[-1], row, xc) for row in np.atleast_2d(c)])


def centre(xc, h):
    """The centre of mass along x of each row of h."""
    h = np.atleast_2d(h)
    return (h * xc).sum(axis=1) / h.sum(axis=1)


def tip_from_centre(xc, h, depth):
    """End of the contiguous part of the deposit h (from its centre of mass
    on) that is at least depth deep."""
    i = min(int(np.searchsorted(xc, centre(xc, h)[0])), len(xc) - 1)
    while i + 1 < len(xc) and h[i + 1] >= depth:
        i += 1
    return float(xc[i] + 0.5 * (xc[1] - xc[0]))


def compare(dem, runs, q=0.95, bin_w=0.02, tip_depth=None):
    """Runs (read_run) against a DEM release (read_dem_release) on columns of
    bin_w: front (the q volume quantile), centre of mass, deposit and tip
    (tip_from_centre, tip_depth: half the DEM's small diameter by default);
    the errors relative to the DEM front's travel."""
    if tip_depth is None:
        tip_depth = 0.5 * dem["dS"]
    n = int(np.floor(min(dem["x"][-1] + 0.5 * dem["bin"], min(r["x"][-1] + 0.5 * r["bin"] for r in runs)) / bin_w))
    xc = (np.arange(n) + 0.5) * bin_w
    hd = regrid(dem["x"], dem["h"], bin_w, n)
    fd = front(xc, hd, q)
    travel = fd[-1] - fd[0]
    # the DEM front stops when it has covered 99 % of its travel
    t_stop = float(dem["t"][np.nonzero(fd >= fd[0] + 0.99 * travel)[0][0]])
    out = {"quantile": q, "bin_m": bin_w, "tip_depth_m": tip_depth, "x": xc.tolist(), "dem": {
        "t": dem["t"].tolist(), "front": fd.tolist(), "com": centre(xc, hd).tolist(), "deposit": hd[-1].tolist(),
        "runout_m": float(fd[-1]), "tip_m": tip_from_centre(xc, hd[-1], tip_depth), "t_stop_s": t_stop, "Ci_front10": float(dem["Ci_front10"][-1]), "Ci_mean": dem["Ci_mean"],
        "wall_s": dem["wall_s"]}, "runs": []}
    for r in runs:
        hr = regrid(r["x"], r["h"], bin_w, n)
        fr = front(xc, hr, q)
        cr = centre(xc, hr)
        fr_at = np.interp(dem["t"], r["t"], fr)
        k = dem["t"] <= r["t"][-1] + 1e-9
        dep = hr[-1]
        res = {
            "t": r["t"].tolist(), "front": fr.tolist(), "com": cr.tolist(), "deposit": dep.tolist(),
            "runout_m": float(fr[-1]),
            "front_rms_rel": float(np.sqrt(np.mean((fr_at[k] - fd[k]) ** 2)) / travel),
            "runout_err_rel": float((fr[-1] - fd[-1]) / travel),
            "tip_m": tip_from_centre(xc, dep, tip_depth),
            "front_rms_rel_flowing": float(np.sqrt(np.mean((fr_at[k & (dem["t"] <= t_stop)] -
                                                            fd[k & (dem["t"] <= t_stop)]) ** 2)) / travel),
            "front_err_rel_at_stop": float((np.interp(t_stop, r["t"], fr) - fd[-1]) / travel),
            "deposit_L2_rel": float(np.linalg.norm(dep - hd[-1]) / np.linalg.norm(hd[-1])),
            "com_travel_m": float(cr[-1] - cr[0]), "dem_com_travel_m": float(out["dem"]["com"][-1] - out["dem"]["com"][0]),
            "execution_s": r["execution_s"], "cells": r["cells"],
        }
        # relative to the DEM tip's travel from the gate's front, as the run-out
        res["tip_err_rel"] = float((res["tip_m"] - out["dem"]["tip_m"]) / (out["dem"]["tip_m"] - fd[0]))
        if out["dem"]["Ci_mean"] > 0 and r["Ci_mean"] > 0:
            res["Ci_front10"] = float(r["Ci_front10"][-1])
        out["runs"].append(res)
    return out


def plot(c, labels, path, title):
    """Deposit and front against time of a comparison (compare) as a PNG."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
    x = np.array(c["x"])
    ax[0].plot(x, c["dem"]["deposit"], "k-", lw=2, label="DEM")
    ax[1].plot(c["dem"]["t"], c["dem"]["front"], "k-", lw=2, label="DEM")
    for r, lab in zip(c["runs"], labels):
        ax[0].plot(x, r["deposit"], label=lab)
        ax[1].plot(r["t"], r["front"], label=lab)
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("deposit solid depth h [m]")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("front x_%g [m]" % c["quantile"])
    for a in ax:
        a.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def tip_from_deepest(x, h, h_tip):
    """End of the deposit: from its deepest column down-stream, the first x
    where h falls through h_tip (linear between column centres), so that a
    thin film of diluted grains beyond it does not count."""
    i = int(np.argmax(h))
    if h[i] < h_tip:
        return float("nan")
    while i + 1 < len(h) and h[i + 1] >= h_tip:
        i += 1
    if i + 1 >= len(h):
        return float(x[-1])
    return float(x[i] + (h[i] - h_tip) / (h[i] - h[i + 1]) * (x[i + 1] - x[i]))


def quantile(x, h, q):
    """The q volume quantile along x of one depth profile h."""
    return float(front(x, h, q)[0])
