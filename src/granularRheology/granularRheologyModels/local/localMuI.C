#include "localMuI.H"
#include "viscosityModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace granularRheologyModels
{
    defineTypeNameAndDebug(localMuI, 0);
    addToRunTimeSelectionTable(granularRheologyModel, localMuI, dictionary);
}
}


Foam::granularRheologyModels::localMuI::localMuI
(
    const granularProperties& props,
    const viscosityModel& owner,
    const volVectorField& U,
    const scalar rhoPhase
)
:
    granularRheologyModel(props, owner, U, rhoPhase)
{}


void Foam::granularRheologyModels::localMuI::correct(volScalarField& nu)
{
    const tmp<volScalarField> tgammaDot(owner_.strainRate());
    const tmp<volScalarField> tP(pressure());
    const volScalarField& gammaDot = tgammaDot();
    const volScalarField& P = tP();

    const granularCore::mixtureRheology& m = props_.mixtureRheology();
    const granularCore::regularisation& reg = props_.regularisation();
    const scalar nuMax = props_.nuMax();
    const scalar rRho = 1/rhoPhase_;

    // One species: one law, diameter and density for the whole field
    const scalar C0 = props_.oneSpeciesConcentration();
    const granularCore::muILaw law0 = m.law(C0);
    const scalar d0 = m.diameter(C0), rho0 = m.density(C0);

    auto value = [&](scalar g, scalar p, scalar Ci, bool mixture) -> scalar
    {
        const scalar eta =
            mixture
          ? granularCore::localViscosity
            (
                g, p, m.density(Ci), m.diameter(Ci), m.law(Ci), reg
            )
          : granularCore::localViscosity(g, p, rho0, d0, law0, reg);
        return min(eta*rRho, nuMax);
    };

    const bool mixture = CiPtr_ != nullptr;
    scalarField& nuI = nu.primitiveFieldRef();
    forAll(nuI, celli)
    {
        nuI[celli] = value
        (
            gammaDot[celli], P[celli],
            mixture ? concentration(celli) : C0, mixture
        );
    }

    volScalarField::Boundary& nuBf = nu.boundaryFieldRef();
    forAll(nuBf, patchi)
    {
        fvPatchScalarField& nup = nuBf[patchi];
        if (nup.coupled())
        {
            continue;
        }
        const scalarField& gp = gammaDot.boundaryField()[patchi];
        const scalarField& pp = P.boundaryField()[patchi];
        forAll(nup, facei)
        {
            nup[facei] = value
            (
                gp[facei], pp[facei],
                mixture ? concentration(patchi, facei) : C0, mixture
            );
        }
    }
    nu.correctBoundaryConditions();
}
