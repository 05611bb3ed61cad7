"""The error measures of Cui et al. Appendix B between DEM and model speed
profiles: RMSLE (Eq. B1, natural log) and Theil's T (Eq. B2), and the model
speed averaged over each DEM slab.

RMSLE = sqrt(mean((ln u_j - ln u_pred_j)^2)) and
T = rms(u - u_pred)/(rms(u) + rms(u_pred)), u in units of sqrt(gH). A model
speed of exactly 0 (the local model below its yield) has no logarithm: it
enters RMSLE as U_FLOOR = 1e-6 sqrt(gH), and the number of such layers is
reported with the RMSLE.
"""
import math

import numpy as np

U_FLOOR = 1e-6          # [sqrt(gH)] stands for a zero model speed in RMSLE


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


def rmsle_theil(u, up, floor=U_FLOOR):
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
