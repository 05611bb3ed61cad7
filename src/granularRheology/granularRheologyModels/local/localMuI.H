/*---------------------------------------------------------------------------*\
  rockIceFoam: granularRheology

Class
    Foam::granularRheologyModels::localMuI

Description
    The local mu(I) rheology (rheology local): Eq. 1 of Cui et al.,

        mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I),  I = gammaDot d sqrt(rho/P),

    as a viscosity, eta = mu(I) P/gammaDot, nu = min(eta/rho_phase, nuMax).
    For mixture contactProbability the coefficients are those of Eq. 2 at
    the local ice concentration C_i (contact probabilities of Eqs. 3-5),
    with the mixture's d(C_i) and rho(C_i) (mixture concentrationWeighted:
    C_i mu1_ii + C_r mu1_rr, likewise mu2 and I0); for mixture oneSpecies they are
    the species' own (muI.rockRock or muI.iceIce). Pointwise formulas:
    granularCore (localViscosity, mixtureRheology::law). Regularisation:
    P -> max(P, pMin), gammaDot -> max(gammaDot, gammaDotMin) (mu(I) < mu2
    needs no cap). Conventions: see granularRheologyModel.H.

    Face viscosity (granularProperties faceViscosity faceRheology): the
    solver's face viscosity is the same law evaluated on the faces, with
    the face strain rate, instead of an interpolate of the cell values.
    The stress of a face is then mu(I_f) P_f with the velocity difference
    across that face, as in ngfColumn's staggered (vertex-centred)
    discretisation; interpolated, the viscosity of a face at the yield
    surface depends on the cell strain rates, the central differences
    that straddle it, and the static layer below creeps. On a sharp C_i
    step the face rheology is the closest of the face viscosities to
    ngfColumn (validation/hardCases/rockIceFoamMatrix.py compares them). The
    faces of the free surface (a neighbour with alpha.granular < 1/2) keep
    the interpolated cell viscosity: P is 0 at the surface, and its linear
    interpolate there would put a stress mu(I_f) P_f between the layer and
    the air.

SourceFiles
    localMuI.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyModels_localMuI_H
#define granularRheologyModels_localMuI_H

#include "granularRheologyModel.H"

namespace Foam
{
namespace granularRheologyModels
{

class localMuI
:
    public granularRheologyModel
{
public:

    //- Runtime type information: the value of entry rheology
    TypeName("local");

    localMuI
    (
        const granularProperties& props,
        const viscosityModel& owner,
        const volVectorField& U,
        const scalar rhoPhase
    );

    virtual ~localMuI() = default;

    //- No coefficients: an entry in localCoeffs is a FatalIOError
    virtual void read();

    virtual bool hasFaceViscosity() const
    {
        return true;
    }

    virtual void correct(volScalarField& nu);

    //- The kinematic viscosity of the faces from Eq. 1 at the faces
    //  (faceViscosity faceRheology): the face strain rate (the face
    //  gradient of U: the interpolated cell gradient with its normal
    //  component replaced by snGrad(U)), the interpolated P and C_i
    virtual tmp<surfaceScalarField> faceViscosity() const;
};

} // End namespace granularRheologyModels
} // End namespace Foam

#endif
