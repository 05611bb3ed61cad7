/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::segregationClosure

Description
    Pointwise closures of the advection-diffusion-segregation equation for
    the ice concentration C_i of a rock-ice mixture (z normal to the slope,
    upwards):

        dC_i/dt + d/dz(F_i) = d/dz(D dC_i/dz),     F_i = C_i w_i,

    w_i being the segregation velocity of ice relative to the mixture.

    Segregation flux (Gray-Thornton form F = q C (1 - C), with the linear
    shear-rate scaling q = S gammaDot of Fan et al. 2014 / Schlick et al.
    2015, and a density term and a size term added, as in the combined
    size-and-density models of Duan et al. 2021):

        F_i = gammaDot C_i C_r [ S_rho + sigma S_d (1 + kappa (C_L - C_S)) ]

        S_rho = C_D dbar ln(rho_r/rho_i) (1 + kappaRho (C_l - C_h))
                                                  density: the light species
                                                  rises (buoyancy)
        S_d   = f_mu C_S d_S ln(d_L/d_S)          size: the large species
                                                  rises (percolation)
        sigma = +1 when ice is the large species (R = d_r/d_i < 1), -1 when
                ice is the small one (R > 1), 0 for R = 1
        dbar  = C_i d_i + C_r d_r,  d_S, d_L the small and large diameters,
        C_S, C_L their concentrations, C_l, C_h those of the light and the
        heavy species (ice and rock here).

    The rock flux is F_r = -F_i: the closure is antisymmetric under a swap
    of the species labels (both logarithms change sign, C_L - C_S and d_S
    do not).

    Terms, coefficients and sources:

      - size term, C_S = 0.26: the linear size-segregation model
        w_l = C_S d_s ln(R) gammaDot (1 - c_l) of Fan et al. (2014, J. Fluid
        Mech. 741, 252) and Schlick et al. (2015, AIChE J. 61, 1524).
      - density term, C_D = 0.081: the linear density-segregation model
        w_l = C_D d ln(rho_h/rho_l) gammaDot (1 - c_l) of Xiao et al. (2016,
        Proc. R. Soc. A 472, 20150856). A dictionary entry (CD), calibrated
        on the DEM R = 1 case by validation/segregation/calibrate.py.
      - concentration asymmetry of the size flux, kappa (default 0): the
        factor (1 + kappa (C_L - C_S)), |kappa| < 1, a one-parameter form of
        the asymmetry of size segregation (van der Vaart et al. 2015, Phys.
        Rev. Lett. 114, 238001) and of the concentration dependence of the
        combined size-density velocity (Duan et al. 2021, J. Fluid Mech.
        918). For R > 1 it lets the flux change sign with C_i, as in the
        paper's Fig. 3b (ice sinks at C_i = 0.2, rises at 0.5).
      - concentration dependence of the density term, kappaRho (default 0):
        the factor (1 + kappaRho (C_l - C_h)), |kappaRho| < 1 (after Duan et
        al. 2020, Phys. Rev. Fluids, and 2021: the light species' velocity
        depends on the concentration). Fitted to the DEM by calibrate.py.
      - contact friction factor f_mu in [0, 1] (default 1, the published
        closure): scales the size term, which needs enduring frictional
        contacts (Jing, Kwok and Leung 2017, Phys. Rev. Lett. 118, 118001;
        the paper's Section 3.1, Fig. 3g). Calibrated with kappa on the DEM
        R = 2, C_i = 0.5 case.

    Diffusivity, shear-induced (Bridgwater 1980; Utter and Behringer 2004),
    A from Fan et al. (2014):

        D = A m dbar^2,   A = 0.042

    Mobility m, the rate that drives both the flux and the diffusion
    (F_i = m C_i C_r S, D = A m dbar^2), keyword mobility:

      - shearRate (default, the published closures): m = gammaDot.
      - fluctuation: m = gammaDot + beta sqrt(gammaDot/t_i), t_i = dbar/
        sqrt(P/rho) the inertial time, i.e. m = gammaDot (1 + beta I^-1/2).
        Shear-induced diffusion in dense flows does not scale with gammaDot
        at small inertial number I but with the geometric mean of the shear
        and inertial rates, D ~ d^2 sqrt(gammaDot/t_i), carried by vortices
        of size d I^-1/2 (Kharel and Rognon 2017, Phys. Rev. Lett. 119,
        178001). The same rearrangements carry the segregation, so m takes
        the place of gammaDot in both fluxes (the Peclet number F/D of the
        published closure is kept); it falls off only as sqrt(gammaDot) in a
        creeping base. beta = 0 is the published closure. The NGF fluidity
        itself (the segregation fluxes of Liu, Singh and Henann 2023, J.
        Fluid Mech. 976, A2, and Singh, Liu and Henann 2024, J. Fluid Mech.,
        are built on the fluidity g) is no alternative here: with gammaDot =
        mu g (Henann and Kamrin 2013) and mu = tan theta through an inclined
        layer, g is gammaDot up to a constant.

    Rock-ice contact friction in the density term, keyword densityFriction:

      - none (default): S_rho as above.
      - contactRatio: S_rho multiplied by (mu1_ll/mu1_lh)^nRho, mu1_ll the
        static friction coefficient of the light species' own contact law
        and mu1_lh that of the light-heavy law (frictionRatio, set by the
        caller from the mixture's contact laws). After the buoyancy-drag
        model of density segregation (Tripathi and Khakhar 2013, J. Fluid
        Mech. 717, 643: drag F_d = c pi eta d v, eta = mu P/gammaDot): the
        light grain's drag through the heavy matrix grows with the friction
        of the light-heavy contacts; the published density coefficient was
        fitted for mixtures whose contacts all share one law (ratio 1).
        Duan et al. (2020, Phys. Rev. E 101, 052904) likewise put the
        particle friction into the interspecies drag. nRho >= 0; nRho = 0
        or a ratio of 1 is the published closure.

    The closures are pointwise and cheap; inputs are validated once by
    validate() (inputError naming the dictionary key, "segregation.CS",
    ...), not on every call.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_segregationVelocity_H
#define granularCore_segregationVelocity_H

#include "mixtureRheology.H"

#include <cmath>
#include <string>

namespace granularCore
{

struct segregationClosure
{
    double CS = 0.26;       //!< size coefficient (Schlick et al. 2015)
    double CD = 0.081;      //!< density coefficient (Xiao et al. 2016)
    double A = 0.042;       //!< diffusion coefficient (Fan et al. 2014)
    double kappa = 0;       //!< concentration asymmetry of the size flux
    double kappaRho = 0;    //!< concentration dependence of the density term
    double frictionFactor = 1;  //!< f_mu: size term scaling by contact friction

    enum class mobilityModel { shearRate, fluctuation };
    enum class densityFrictionModel { none, contactRatio };

    mobilityModel mobility = mobilityModel::shearRate;
    double beta = 0;            //!< fluctuation mobility coefficient
    densityFrictionModel densityFriction = densityFrictionModel::none;
    double nRho = 1;            //!< exponent of the contact friction ratio

    //- mu1 of the light species' own law over mu1 of the light-heavy law
    //  (not a dictionary entry: set by the caller, see contactFrictionRatio)
    double frictionRatio = 1;

    //- mu1_ll/mu1_lh of a mixture (l the lighter species; 1 if the rock-ice
    //  law has mu1 = 0)
    static double contactFrictionRatio(const mixtureRheology& mixture);

    //- Mobility m [1/s] at shear rate gammaDot, pressure P [Pa], grain
    //  density rho and diameter d of the mixture (P <= 0: m = gammaDot)
    double rate(double gammaDot, double P, double rho, double d) const
    {
        if (mobility == mobilityModel::shearRate || !(P > 0) || !(gammaDot > 0))
        {
            return gammaDot;
        }
        return gammaDot + beta*std::sqrt(gammaDot*std::sqrt(P/rho)/d);
    }

    //- Throw inputError "<prefix>.CS" etc. unless CS, CD, A >= 0,
    //  |kappa| < 1, |kappaRho| < 1, 0 <= frictionFactor <= 1, beta >= 0,
    //  nRho >= 0 and frictionRatio > 0
    void validate(const std::string& prefix = "segregation") const;

    //- Segregation length S(C_i) [m] of ice: F_i = m C_i C_r S
    double length(const species& rock, const species& ice, double Ci) const;

    //- Upward segregation flux of ice F_i [m/s] (a volume-fraction flux);
    //  gammaDot: the mobility m (rate())
    double iceFlux
    (
        const species& rock, const species& ice, double Ci, double gammaDot
    ) const
    {
        return gammaDot*Ci*(1 - Ci)*length(rock, ice, Ci);
    }

    //- Segregation velocity of ice relative to the mixture, w_i = F_i/C_i
    double iceVelocity
    (
        const species& rock, const species& ice, double Ci, double gammaDot
    ) const
    {
        return gammaDot*(1 - Ci)*length(rock, ice, Ci);
    }

    //- D = A m dbar^2 [m^2/s], gammaDot: the mobility m (rate())
    double diffusivity
    (
        const species& rock, const species& ice, double Ci, double gammaDot
    ) const
    {
        const double d = Ci*ice.d + (1 - Ci)*rock.d;
        return A*gammaDot*d*d;
    }
};

} // End namespace granularCore

#endif
