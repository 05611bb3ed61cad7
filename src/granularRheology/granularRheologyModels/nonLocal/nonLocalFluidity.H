/*---------------------------------------------------------------------------*\
  rockIceFoam: granularRheology

Class
    Foam::granularRheologyModels::nonLocalFluidity

Description
    The non-local granular fluidity (NGF) rheology (rheology nonLocal):
    Eqs. 6-9 of Cui et al. (Henann & Kamrin 2013) with the mixture
    coefficients of Eq. 2 at the local C_i,

        G = gammaDot/mu                                           (Eq. 6)
        G - xi^2 lap(G) = G_loc(mu, P)                            (Eqs. 7, 8)
        xi = lambda d/sqrt(|mu - mu1bar|)                         (Eq. 9)

    solved for the field G (its own boundary conditions from the start time,
    e.g. fixedValue 0 on a wall and zeroGradient at the atmosphere) in the
    bounded form

        (1/xi^2) G - lap(G) = (1/xi^2) G_loc,  1/xi^2 = |mu - mu1bar|/(lambda d)^2,

    i.e. fvm::Sp(1/xi^2, G) - fvm::laplacian(G). The viscosity is
    eta = P/G (Eq. 6 with tau = mu P), nu = min(eta/rho_phase, nuMax).

    Stress ratio. mu = tau/P is the stress ratio of the current viscous
    state, tau = eta gammaDot with the fluidity of the previous update and
    the current shear rate: mu = gammaDot/G_eff, G_eff = max(G, P/(rho_phase
    nuMax)) (the capped viscosity), then mu -> min(mu, mu2bar - muEpsilon).

    Linearisation. Because mu = gammaDot/G, G_loc depends on G itself;
    with the stress ratio lagged, the update G -> G_loc(gammaDot/G) would
    overshoot by d ln G_loc/d ln mu (about 6 for rock at 25 deg) and
    diverge. The local term is therefore linearised about G0 = G_eff
    (one Newton step per update, 1/xi^2 frozen):

        G_loc(gammaDot/G) ~ G_loc0 - D (G/G0 - 1),  D = mu dG_loc/dmu >= 0,

    so that each update solves the M-matrix equation

        fvm::Sp(a (1 + D/G0) + eps, G) - fvm::laplacian(alpha_f, G)
            = a (G_loc0 + D),   a = alpha/xi^2,

    whose fixed point is the NGF equation itself; in the local limit
    (lambda -> 0) it is Newton's method for mu = mu(I(gammaDot)). The
    granular phase fraction alpha weights the equation (alpha_f = its face
    interpolate), so that in the air the fluidity is the harmonic extension
    of its value at the free surface: dG/dn = 0 there without a boundary.
    eps = 1e-9/(lambda d_min)^2 keeps the air rows non-singular.

    Boundary faces: the viscosity of a boundary face is P/(rho G_f) with
    G_f the mean of the boundary and the cell fluidity (the fluidity of the
    half cell next to the boundary), so that a wall with G = 0 does not
    freeze its cells. Internal faces: the solver interpolates nu; harmonic
    interpolation (fvSchemes: interpolate(nu1) harmonic) is the face mean
    of the fluidity and is recommended.

    Input: nonLocalCoeffs { lambda 0.4; nCorr 1; } of granularProperties,
    read by read() (readCoeffs, which the 1D column input shares: one
    parser of these keys; nCorr: linearised updates per call, default 1);
    the solver entry for the field G in fvSolution. Conventions:
    granularRheologyModel.H.

SourceFiles
    nonLocalFluidity.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyModels_nonLocalFluidity_H
#define granularRheologyModels_nonLocalFluidity_H

#include "granularRheologyModel.H"

namespace Foam
{
namespace granularRheologyModels
{

class nonLocalFluidity
:
    public granularRheologyModel
{
public:

    //- The entries of nonLocalCoeffs
    struct coefficients
    {
        //- NGF amplitude of Eq. 9
        scalar lambda;

        //- Linearised updates per correct()
        label nCorr;
    };

private:

    //- The fluidity field [1/s]
    volScalarField G_;

    coefficients coeffs_;

    //- One linearised update of G from the current state
    void update(const volScalarField& gammaDot, const volScalarField& P);

public:

    //- Runtime type information: the value of entry rheology
    TypeName("nonLocal");

    nonLocalFluidity
    (
        const granularProperties& props,
        const viscosityModel& owner,
        const volVectorField& U,
        const scalar rhoPhase
    );

    virtual ~nonLocalFluidity() = default;

    //- Read and check nonLocalCoeffs (lambda > 0 required, nCorr >= 1
    //  default 1; an unknown key is a FatalIOError)
    static coefficients readCoeffs(const dictionary& coeffs);

    //- The fluidity field
    const volScalarField& G() const noexcept { return G_; }

    virtual void correct(volScalarField& nu);

    virtual void read();
};

} // End namespace granularRheologyModels
} // End namespace Foam

#endif
