/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Description
    Pointwise viscous forms of the granular rheology, for the OpenFOAM
    viscosity models (src/granularRheology), with their regularisation.

    Conventions:
      - gammaDot is the shear rate of simple shear, gammaDot = du/dz; in
        OpenFOAM terms gammaDot = sqrt(2)|symm(grad U)| (viscosityModel::
        strainRate()), which equals du/dz for u = u(z) e_x;
      - P is the granular pressure (the isotropic pressure of the mixture,
        0 at the free surface), tau = mu P the shear stress magnitude;
      - eta is the dynamic viscosity, tau = eta gammaDot.

    Formulas:
      - inertial number            I = gammaDot d sqrt(rho/P)
      - local mu(I) viscosity      eta = mu(I) P/gammaDot            (Eq. 1)
      - NGF viscosity              eta = P/G      (Eq. 6: gammaDot = mu G
                                                   and tau = mu P)
      - stress ratio of a viscous state   mu = eta gammaDot/P
      - slope of Eq. 8 for the linearised fluidity solve
            mu dG_loc/dmu = K/(mu2 - mu) - G_loc + K (mu - mu1)/(mu2 - mu)^2,
            K = I0 sqrt(P/rho)/d, for mu1 < mu < mu2

    Regularisation (where the laws are singular), each with its default:
      - P        -> max(P, pMin)               pMin        = 1 Pa
        (P -> 0 at the free surface, P < 0 in a suction spike)
      - gammaDot -> max(gammaDot, gammaDotMin) gammaDotMin = 1e-6 1/s
        (eta = mu P/gammaDot is infinite at rest)
      - mu       -> min(mu, mu2 - muEpsilon)   muEpsilon   = 1e-3
        (G_loc of Eq. 8 is infinite at mu = mu2: accelerating flow)
    The viscosity cap (nuMax, kinematic) is applied by the OpenFOAM models.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_granularViscosity_H
#define granularCore_granularViscosity_H

#include "muILaw.H"

#include <string>

namespace granularCore
{

struct regularisation
{
    //- Smallest granular pressure [Pa]
    double pMin = 1;

    //- Smallest shear rate [1/s]
    double gammaDotMin = 1e-6;

    //- Distance kept from mu2 [-]
    double muEpsilon = 1e-3;

    //- Throw inputError naming "<name>.pMin" etc. unless all are finite
    //  and > 0
    void validate(const std::string& name) const;

    //- max(P, pMin) (also for P < 0 or NaN)
    double pressure(double P) const noexcept
    {
        return P > pMin ? P : pMin;
    }

    //- max(gammaDot, gammaDotMin)
    double shearRate(double gammaDot) const noexcept
    {
        return gammaDot > gammaDotMin ? gammaDot : gammaDotMin;
    }

    //- min(mu, mu2 - muEpsilon), and >= 0
    double friction(double mu, const muILaw& law) const noexcept
    {
        const double muMax = law.mu2 - muEpsilon;
        return mu < muMax ? (mu > 0 ? mu : 0) : muMax;
    }
};


//- I = gammaDot d sqrt(rho/P); P > 0
double inertialNumber(double gammaDot, double P, double rho, double d);

//- Dynamic viscosity of the local mu(I) law, eta = mu(I) P/gammaDot, with
//  P and gammaDot regularised by reg
double localViscosity
(
    double gammaDot,
    double P,
    double rho,
    double d,
    const muILaw& law,
    const regularisation& reg
);

//- Dynamic viscosity of the fluidity model, eta = P/G (+inf for G <= 0
//  or where P/G would overflow)
double fluidityViscosity(double P, double G);

//- Stress ratio of a viscous state, mu = eta gammaDot/P; P > 0
double stressRatio(double eta, double gammaDot, double P);

//- mu dG_loc/dmu of Eq. 8 (the local fluidity's response to the stress
//  ratio): 0 for mu <= mu1, +inf for mu >= mu2; P < 0 is treated as 0
double localFluidityMuDerivative
(
    double mu,
    double P,
    double rho,
    double d,
    const muILaw& law
);

} // End namespace granularCore

#endif
