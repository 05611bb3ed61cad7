#!/usr/bin/python3
"""The paper's method for the steady NGF column: scipy's solve_bvp.

Cui et al. (Section 3.3) solve Eq. 7 with G(0) = 0, dG/dz(H) = 0 using
scipy.integrate.solve_bvp. This module writes the same problem (bounded
form) as a first-order system

    y = (G, G', u):  G'' = (1/xi^2)(G - G_loc),  u' = mu G

with the contact-probability mixture of Eqs. 2-5 and a lithostatic pressure,
for C_i(z) uniform or a step, so that ngfColumn can be timed against it at
matched accuracy. The formulas are re-expressed in numpy here only because
the reference must be independent of the C++ code it is compared with.
"""
import math

import numpy as np
from scipy.integrate import solve_bvp


class Column:
    def __init__(self, theta_deg, H, rock, ice, laws, lam=0.4, phi=0.6, g=9.81,
                 step=None, Ci=None, table=None, base="zero"):
        """rock, ice: (d, rho); laws: dict rr, ii, ri -> (mu1, mu2, I0);
        step: (zStep, below, above), Ci: uniform value, or table: (z, C_i)
        arrays, linearly interpolated and constant beyond the ends (as
        ngfColumn's table); base: the fluidity at the base, 'zero' (the
        paper's G(0) = 0), 'local' (G(0) = G_loc(0)) or 'zeroGradient'
        (G'(0) = 0)."""
        self.mu = math.tan(math.radians(theta_deg))
        self.pg = phi*g*math.cos(math.radians(theta_deg))
        self.H, self.lam = H, lam
        self.rock, self.ice, self.laws = rock, ice, laws
        self.step, self.Ci0, self.base = step, Ci, base
        self.table = None
        if table is not None:
            zt, ct = (np.asarray(a, dtype=float) for a in table)
            # knots of the piecewise-linear C_i inside [0, H] and the exact
            # integral of C_i from each knot to H (trapezoids are exact)
            knots = np.unique(np.concatenate([[0.0, H], zt[(zt > 0) & (zt < H)]]))
            ck = np.interp(knots, zt, ct)
            above = np.concatenate([np.cumsum((0.5*(ck[1:] + ck[:-1])*np.diff(knots))[::-1])[::-1], [0]])
            self.table = (zt, ct, knots, above)

    def C(self, z):
        if self.table is not None:
            return np.interp(z, self.table[0], self.table[1])
        if self.step is None:
            return np.full_like(z, self.Ci0)
        zs, lo, hi = self.step
        return np.where(z < zs, lo, hi)

    def weight_above(self, z):
        """int_z^H rho dz (exact for uniform, step or table C_i)."""
        rr, ri = self.rock[1], self.ice[1]
        if self.table is not None:
            zt, ct, knots, above = self.table
            z = np.asarray(z, dtype=float)
            k = np.clip(np.searchsorted(knots, z, side="right"), 1, knots.size - 1)
            intC = above[k] + 0.5*(self.C(z) + np.interp(knots[k], zt, ct))*(knots[k] - z)
            return rr*(self.H - z) + (ri - rr)*intC
        if self.step is None:
            return (rr + (ri - rr)*self.Ci0)*(self.H - z)
        zs, lo, hi = self.step
        rlo, rhi = rr + (ri - rr)*lo, rr + (ri - rr)*hi
        return np.where(z < zs, rlo*(zs - z) + rhi*(self.H - zs), rhi*(self.H - z))

    def coefficients(self, z):
        C = self.C(z)
        (dr, rhor), (di, rhoi) = self.rock, self.ice
        wr, wi = (1 - C)/dr**2, C/di**2          # Eqs. 4-5
        pi = wi/(wr + wi)
        pr = 1 - pi
        pii, prr = pi*pi, pr*pr
        pri = 1 - pii - prr                      # Eq. 3
        law = [pii*self.laws["ii"][k] + prr*self.laws["rr"][k] + pri*self.laws["ri"][k]
               for k in range(3)]                # Eq. 2
        d = C*di + (1 - C)*dr
        rho = C*rhoi + (1 - C)*rhor
        return d, rho, law

    def local_fluidity(self, z):
        """G_loc (Eq. 8) at heights z"""
        d, rho, (mu1, mu2, I0) = self.coefficients(z)
        P = np.maximum(self.pg*self.weight_above(z), 0)
        mu = self.mu
        return np.where(mu > mu1, np.sqrt(P/rho)*I0/(mu*d)*(mu - mu1)/(mu2 - mu), 0)

    def rhs(self, z, y):
        d, rho, (mu1, mu2, I0) = self.coefficients(z)
        P = np.maximum(self.pg*self.weight_above(z), 0)
        mu = self.mu
        Gloc = np.where(mu > mu1, np.sqrt(P/rho)*I0/(mu*d)*(mu - mu1)/(mu2 - mu), 0)  # Eq. 8
        k = np.abs(mu - mu1)/(self.lam*d)**2     # Eq. 9 (bounded form)
        return np.vstack([y[1], k*(y[0] - Gloc), mu*y[0]])

    def bc(self, ya, yb):
        if self.base == "local":
            g0 = ya[0] - float(self.local_fluidity(np.array([0.0]))[0])
        elif self.base == "zeroGradient":
            g0 = ya[1]
        else:
            g0 = ya[0]
        return np.array([g0, yb[1], ya[2]])

    def solve(self, tol, n0=50, max_nodes=10000):
        z = np.linspace(0, self.H, n0)
        y = np.zeros((3, n0))
        return solve_bvp(self.rhs, self.bc, z, y, tol=tol, max_nodes=max_nodes)
