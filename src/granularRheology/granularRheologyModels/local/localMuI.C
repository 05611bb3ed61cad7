#include "localMuI.H"
#include "viscosityModel.H"
#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace granularRheologyModels
{
    defineTypeNameAndDebug(localMuI, 0);
    addToRunTimeSelectionTable(granularRheologyModel, localMuI, dictionary);
}
}


namespace
{
    // nu = min(eta(gammaDot, P, C_i)/rho_phase, nuMax) of Eq. 1 at a point
    // (cell or face): the mixture's law at C_i, or the one species' law
    class pointViscosity
    {
        const Foam::granularProperties& props_;
        const Foam::scalar rRho_, nuMax_;
        const bool mixture_;
        const Foam::scalar C0_;
        const granularCore::muILaw law0_;
        const Foam::scalar d0_, rho0_;

    public:

        pointViscosity
        (
            const Foam::granularProperties& props,
            const Foam::scalar rhoPhase,
            const bool mixture
        )
        :
            props_(props),
            rRho_(1/rhoPhase),
            nuMax_(props.nuMax()),
            mixture_(mixture),
            C0_(props.oneSpeciesConcentration()),
            law0_(props.mixtureRheology().law(C0_)),
            d0_(props.mixtureRheology().diameter(C0_)),
            rho0_(props.mixtureRheology().density(C0_))
        {}

        Foam::scalar operator()
        (
            const Foam::scalar g,
            const Foam::scalar p,
            const Foam::scalar Ci
        ) const
        {
            const granularCore::mixtureRheology& m = props_.mixtureRheology();
            const granularCore::regularisation& reg = props_.regularisation();
            const Foam::scalar eta =
                mixture_
              ? granularCore::localViscosity
                (
                    g, p, m.density(Ci), m.diameter(Ci), m.law(Ci), reg
                )
              : granularCore::localViscosity(g, p, rho0_, d0_, law0_, reg);
            return Foam::min(eta*rRho_, nuMax_);
        }
    };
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
{
    read();
}


void Foam::granularRheologyModels::localMuI::read()
{
    granularRheologyModel::read();
    checkKeys(props_.coeffsDict(typeName), {});
}


void Foam::granularRheologyModels::localMuI::correct(volScalarField& nu)
{
    const tmp<volScalarField> tgammaDot(owner_.strainRate());
    const tmp<volScalarField> tP(pressure());
    const volScalarField& gammaDot = tgammaDot();
    const volScalarField& P = tP();

    const bool mixture = CiPtr_ != nullptr;
    const scalar C0 = props_.oneSpeciesConcentration();
    const pointViscosity value(props_, rhoPhase_, mixture);
    scalarField& nuI = nu.primitiveFieldRef();
    forAll(nuI, celli)
    {
        nuI[celli] = value
        (
            gammaDot[celli], P[celli],
            mixture ? concentration(celli) : C0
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
                mixture ? concentration(patchi, facei) : C0
            );
        }
    }
    nu.correctBoundaryConditions();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::granularRheologyModels::localMuI::faceViscosity() const
{
    // Face gradient of U: the interpolated cell gradient, its normal
    // component replaced by the two-point snGrad across the face
    const surfaceVectorField nf(mesh_.Sf()/mesh_.magSf());
    surfaceTensorField gradUf(fvc::interpolate(fvc::grad(U_)));
    gradUf += nf*(fvc::snGrad(U_) - (nf & gradUf));
    // strain rate convention of viscosityModel::strainRate()
    const surfaceScalarField gammaDot(sqrt(2.0)*mag(symm(gradUf)));

    const tmp<volScalarField> tP(pressure());
    const surfaceScalarField P(fvc::interpolate(tP()));

    const bool mixture = CiPtr_ != nullptr;
    tmp<surfaceScalarField> tCi;
    if (mixture)
    {
        tCi = fvc::interpolate
        (
            min(max(*CiPtr_, scalar(0)), scalar(1))
        );
    }

    const scalar C0 = props_.oneSpeciesConcentration();
    const pointViscosity value(props_, rhoPhase_, mixture);

    tmp<surfaceScalarField> tnuf
    (
        new surfaceScalarField
        (
            IOobject("nuf", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimViscosity, Zero)
        )
    );
    surfaceScalarField& nuf = tnuf.ref();

    // Faces of the free surface (a neighbour mostly air, alpha < 1/2) keep
    // the interpolated cell viscosity (fvSchemes interpolate(nu1)): the
    // pressure is 0 at the surface and linear interpolation across it
    // gives the face half the top cell's P, a spurious stress
    // mu(I_f) P_f > 0 between the layer and the air (on dz = 5 d the
    // layer then never settles: the mean velocity drifts by 4e-3 over the
    // last 20 % of the hard-case run)
    const volScalarField* alphaPtr =
        mesh_.findObject<volScalarField>(props_.alphaName());
    const tmp<volScalarField> tnu(owner_.nu());
    const surfaceScalarField nuInterp(fvc::interpolate(tnu()));
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    auto surface = [](scalar a, scalar b) { return min(a, b) < 0.5; };

    scalarField& nufI = nuf.primitiveFieldRef();
    forAll(nufI, facei)
    {
        nufI[facei] =
            alphaPtr
         && surface((*alphaPtr)[own[facei]], (*alphaPtr)[nei[facei]])
          ? nuInterp[facei]
          : value(gammaDot[facei], P[facei], mixture ? tCi()[facei] : C0);
    }
    auto& nufB = nuf.boundaryFieldRef();
    forAll(nufB, patchi)
    {
        scalarField& nup = nufB[patchi];
        const scalarField& gp = gammaDot.boundaryField()[patchi];
        const scalarField& pp = P.boundaryField()[patchi];
        scalarField aP, aN;
        const bool coupled = alphaPtr && alphaPtr->boundaryField()[patchi].coupled();
        if (coupled)
        {
            aP = alphaPtr->boundaryField()[patchi].patchInternalField();
            aN = alphaPtr->boundaryField()[patchi].patchNeighbourField();
        }
        forAll(nup, facei)
        {
            nup[facei] =
                coupled && surface(aP[facei], aN[facei])
              ? nuInterp.boundaryField()[patchi][facei]
              : value
                (
                    gp[facei], pp[facei],
                    mixture
                  ? min(max(tCi().boundaryField()[patchi][facei], 0.0), 1.0)
                  : C0
                );
        }
    }
    return tnuf;
}
