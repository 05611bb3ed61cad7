"""Independent reference: the paper's formulas re-expressed in numpy, never
calling the C++ code they are compared with.

Cui et al.: Table 1 (the mu(I) coefficients by contact friction), the mu(I)
law (Eq. 1), the mixture friction as the contact-probability-weighted sum of
the single-phase laws (Eq. 2), the contact probabilities (Eqs. 3-5), the NGF
local fluidity and cooperativity length (Eqs. 8-9), the steady local mu(I)
layer (the Bagnold profile of Silbert et al. 2001, GDR MiDi 2004), and the
steady NGF column solved as the paper does, with scipy's solve_bvp (Section 3.3, Eq. 7).
Also the pointwise size-and-density segregation closure of granularCore
(segregationClosure::length, src/granularCore/segregationVelocity.C; keep
the two alike).
"""
import math

import numpy as np
from scipy.integrate import solve_bvp

# Table 1, gravity-driven flows: contact friction mu_con -> (mu1, mu2, I0)
TABLE1 = {0.6: (0.38, 0.74, 0.412), 0.1: (0.245, 0.60, 0.3),
          0.05: (0.21, 0.548, 0.289), 0.01: (0.144, 0.44, 0.147)}
# Table 1, planar-shear flows: mu_con -> (mu1, mu2, I0)
TABLE1_SHEAR = {0.6: (0.38, 0.74, 0.427), 0.1: (0.261, 0.672, 0.412),
                0.05: (0.21, 0.548, 0.289), 0.01: (0.16, 0.478, 0.127)}
ROCK_ROCK = TABLE1[0.6]      # rock contacts (mu_con 0.6)
ICE_ICE = TABLE1[0.01]       # ice contacts (mu_con 0.01)


def table1_law(mu_con, table=TABLE1):
    """The Table 1 row of a contact friction; ValueError when it has none."""
    k = min(table, key=lambda m: abs(m - mu_con))
    if abs(k - mu_con) > 1e-9:
        raise ValueError(f"no Table 1 law for contact friction {mu_con}")
    return table[k]


def muI(I, mu1, mu2, I0):
    """Eq. 1: mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I)."""
    return mu1 + (mu2 - mu1)/(1 + I0/np.asarray(I, dtype=float))


def inertial_number(mu, mu1, mu2, I0):
    """Eq. 1 solved for I: the inertial number at friction mu1 < mu < mu2,
    I = I0 (mu - mu1)/(mu2 - mu)."""
    return I0*(mu - mu1)/(mu2 - mu)


def bagnold_velocity(z, H, theta, d, phi, g, mu1, mu2, I0):
    """The steady local mu(I) layer of depth H on a slope theta [rad], the
    Bagnold profile (Silbert et al. 2001; GDR MiDi 2004): I from
    mu = tan(theta) (Eq. 1) and P = phi rho g cos(theta) (H - z) give
    u(z) = (2/3)(I/d) sqrt(phi g cos(theta)) (H^1.5 - (H - z)^1.5),
    constant above the surface z = H."""
    I = inertial_number(math.tan(theta), mu1, mu2, I0)
    depth = np.maximum(H - np.asarray(z, dtype=float), 0)
    return (2/3)*(I/d)*math.sqrt(phi*g*math.cos(theta))*(H**1.5 - depth**1.5)


def contact_probs(Ci, d_r, d_i):
    """Eqs. 3-5: (p_rr, p_ii, p_ri) at ice fraction Ci for rock and ice
    diameters d_r, d_i, in the form p_k = (C_k/d_k^2)/sum_j(C_j/d_j^2),
    exact at Ci = 0 and 1."""
    Ci = np.asarray(Ci, dtype=float)
    wr, wi = (1 - Ci)/d_r**2, Ci/d_i**2
    pi_ = wi/(wr + wi)
    pr = 1 - pi_
    p_rr, p_ii = pr*pr, pi_*pi_
    return p_rr, p_ii, 1 - p_ii - p_rr


def diameters(R, d_small):
    """(d_r, d_i) of size ratio R = d_r/d_i whose smaller species has
    diameter d_small."""
    return (R*d_small, d_small) if R >= 1 else (d_small, d_small/R)


def mixture_law(p_rr, p_ii, p_ri, laws):
    """Eq. 2: the mixture's (mu1, mu2, I0), each the contact-probability-
    weighted sum of the single-phase coefficients; laws: 'rr', 'ii', 'ri' ->
    (mu1, mu2, I0)."""
    return tuple(p_ii*laws["ii"][k] + p_rr*laws["rr"][k] + p_ri*laws["ri"][k] for k in range(3))


def local_fluidity(mu, P, rho, d, mu1, mu2, I0):
    """Eq. 8: g_loc = sqrt(P/rho) I0 (mu - mu1)/(mu d (mu2 - mu)) above
    mu1, zero below."""
    return np.where(mu > mu1, np.sqrt(P/rho)*I0/(mu*d)*(mu - mu1)/(mu2 - mu), 0)


def inverse_square_cooperativity_length(mu, mu1, d, lam):
    """Eq. 9 (bounded form): 1/xi^2 = |mu - mu1|/(lambda d)^2."""
    return np.abs(mu - mu1)/(lam*d)**2


def ice_segregation_length(closure, d_r, d_i, rho_r, rho_i, Ci):
    """Segregation length S(C_i) of ice (w_i = m (1 - C_i) S, m the
    mobility) of the size-and-density closure; closure: CS, CD, kappa,
    kappaRho (optional), frictionFactor, and optionally densityFriction
    'contactRatio' with frictionRatio (mu1 of the light species' own law
    over the rock-ice law's) and nRho: the density term times
    frictionRatio^nRho (after the drag of Tripathi & Khakhar 2013)."""
    Cr = 1 - Ci
    dbar = Ci*d_i + Cr*d_r
    lnRho = math.log(rho_r/rho_i)
    Clight = Ci if lnRho >= 0 else Cr
    Srho = closure["CD"]*dbar*lnRho*(1 + closure.get("kappaRho", 0.0)*(2*Clight - 1))
    if closure.get("densityFriction", "none") == "contactRatio":
        Srho *= closure.get("frictionRatio", 1.0)**closure.get("nRho", 0.0)
    lnR = math.log(d_i/d_r)
    if lnR == 0:
        return Srho
    ice_large = lnR > 0
    dS = d_r if ice_large else d_i
    CL = Ci if ice_large else Cr
    Sd = closure["frictionFactor"]*closure["CS"]*dS*abs(lnR)
    return Srho + (1 if ice_large else -1)*Sd*(1 + closure["kappa"]*(CL - (1 - CL)))



def segregation_mobility(closure, gammaDot, P, rho, dbar):
    """Mobility m of the closure (F_i = m C_i C_r S, D = A m dbar^2): the
    shear rate (mobility 'shearRate', the published closure) or, with
    mobility 'fluctuation', gammaDot (1 + beta I^-1/2) = gammaDot + beta
    sqrt(gammaDot sqrt(P/rho)/dbar) (Kharel & Rognon 2017, Phys. Rev.
    Lett. 119, 178001: diffusion of dense flows ~ d^2 sqrt(gammaDot/t_i))."""
    if closure.get("mobility", "shearRate") != "fluctuation" or not (P > 0 and gammaDot > 0):
        return gammaDot
    return gammaDot + closure.get("beta", 0.0)*math.sqrt(gammaDot*math.sqrt(P/rho)/dbar)

class Column:
    """The steady NGF column of Cui et al. (Eq. 7 with G(0) = 0,
    dG/dz(H) = 0) as a first-order system for scipy's solve_bvp, in the
    bounded form

        y = (G, G', u):  G'' = (1/xi^2)(G - G_loc),  u' = mu G

    with the contact-probability mixture of Eqs. 2-5 and a lithostatic
    pressure, for C_i(z) uniform, a step or a table."""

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
        """Mixture diameter, density and (mu1, mu2, I0) (Eqs. 2-5) at heights z."""
        C = self.C(z)
        (dr, rhor), (di, rhoi) = self.rock, self.ice
        law = mixture_law(*contact_probs(C, dr, di), self.laws)
        d = C*di + (1 - C)*dr
        rho = C*rhoi + (1 - C)*rhor
        return d, rho, law

    def local_fluidity(self, z):
        """G_loc (Eq. 8) at heights z"""
        d, rho, (mu1, mu2, I0) = self.coefficients(z)
        P = np.maximum(self.pg*self.weight_above(z), 0)
        return local_fluidity(self.mu, P, rho, d, mu1, mu2, I0)

    def rhs(self, z, y):
        d, rho, (mu1, mu2, I0) = self.coefficients(z)
        P = np.maximum(self.pg*self.weight_above(z), 0)
        Gloc = local_fluidity(self.mu, P, rho, d, mu1, mu2, I0)
        k = inverse_square_cooperativity_length(self.mu, mu1, d, self.lam)
        return np.vstack([y[1], k*(y[0] - Gloc), self.mu*y[0]])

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
