#include "nonLocalFluidity.H"
#include "viscosityModel.H"
#include "fvm.H"
#include "fluidity.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace granularRheologyModels
{
    defineTypeNameAndDebug(nonLocalFluidity, 0);
    addToRunTimeSelectionTable
    (
        granularRheologyModel,
        nonLocalFluidity,
        dictionary
    );
}
}


Foam::granularRheologyModels::nonLocalFluidity::nonLocalFluidity
(
    const granularProperties& props,
    const viscosityModel& owner,
    const volVectorField& U,
    const scalar rhoPhase
)
:
    granularRheologyModel(props, owner, U, rhoPhase),
    G_
    (
        IOobject
        (
            props.GName(),
            U.time().timeName(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh()
    ),
    coeffs_{0, 1}
{
    read();
    if (G_.dimensions() != dimless/dimTime)
    {
        FatalErrorInFunction
            << "The fluidity " << G_.objectPath() << " must have dimensions"
            << " [0 0 -1 0 0 0 0] (1/s), found " << G_.dimensions()
            << exit(FatalError);
    }
    // G = gammaDot/mu >= 0 (Eq. 6); the update keeps it so
    const scalar Gmin = gMin(G_.primitiveField());
    if (Gmin < 0)
    {
        FatalErrorInFunction
            << "Invalid fluidity in " << G_.objectPath() << nl
            << "    G must be >= 0 (Eq. 6: G = gammaDot/mu), found min "
            << Gmin << nl
            << exit(FatalError);
    }
}


Foam::granularRheologyModels::nonLocalFluidity::coefficients
Foam::granularRheologyModels::nonLocalFluidity::readCoeffs
(
    const dictionary& coeffs
)
{
    checkKeys(coeffs, {"lambda", "nCorr"});
    return coefficients
    {
        coeffs.getCheck<scalar>("lambda", scalarMinMax::ge(VSMALL)),
        coeffs.getCheckOrDefault<label>("nCorr", 1, labelMinMax::ge(1))
    };
}


void Foam::granularRheologyModels::nonLocalFluidity::read()
{
    granularRheologyModel::read();
    coeffs_ = readCoeffs(props_.coeffsDict(typeName));
}


void Foam::granularRheologyModels::nonLocalFluidity::update
(
    const volScalarField& gammaDot,
    const volScalarField& P
)
{
    const granularCore::mixtureRheology& m = props_.mixtureRheology();
    const granularCore::regularisation& reg = props_.regularisation();
    const scalar lambda = coeffs_.lambda;
    const scalar rhoNuMax = rhoPhase_*props_.nuMax();

    // Phase fraction (1 where the solver has none)
    const volScalarField* alphaPtr =
        mesh_.findObject<volScalarField>(props_.alphaName());

    const scalar dMin = min(m.rock().d, m.ice().d);
    const scalar eps = 1e-9/sqr(lambda*dMin);

    volScalarField::Internal coeff
    (
        IOobject("NGFcoeff", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimless/dimArea, Zero)
    );
    volScalarField::Internal source
    (
        IOobject("NGFsource", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimless/dimArea/dimTime, Zero)
    );

    const scalarField& GI = G_.primitiveField();

    // Lower bounds of the update (see below), per cell
    scalarField Gfloor(GI.size(), Zero);

    forAll(GI, celli)
    {
        const scalar alpha =
            alphaPtr
          ? min(max((*alphaPtr)[celli], scalar(0)), scalar(1))
          : scalar(1);

        const scalar Ci = concentration(celli);
        const granularCore::muILaw law = m.law(Ci);
        const scalar d = m.diameter(Ci), rho = m.density(Ci);

        const scalar p = reg.pressure(P[celli]);
        const scalar g = reg.shearRate(gammaDot[celli]);

        // The local solution for this shear rate: mu(I) (Eq. 1), G = gammaDot/mu
        const scalar muLoc =
            law.mu(granularCore::inertialNumber(g, p, rho, d));
        const scalar GLoc = g/muLoc;

        // Stress ratio of the current viscous state (capped viscosity)
        scalar G0 = max(GI[celli], p/rhoNuMax);
        scalar mu = g/G0;
        if (mu >= law.mu2 - reg.muEpsilon)
        {
            // Out of the flowing range (accelerating, or a fluidity far
            // behind the shear rate): restart from the local solution
            G0 = GLoc;
            mu = muLoc;
        }

        // Newton's method on G - G_loc(gammaDot/G) approaches its root
        // from below monotonically; from above it overshoots below it
        // (to 0 where mu <= mu1): such cells are kept at or above GLoc
        Gfloor[celli] = G0 > GLoc ? GLoc : 0;

        // Linearisation S(G) ~ S0 + c (G - G0) of the local term
        // S = (1/xi^2)(G - G_loc) with mu = gammaDot/G
        const scalar rl2 = 1/sqr(lambda*d);     // 1/(lambda d)^2, Eq. 9
        scalar c = 0, S0 = 0;
        if (mu <= law.mu1)
        {
            // Below yield S = (mu1 G - gammaDot)/(lambda d)^2: linear, exact
            c = law.mu1*rl2;
            S0 = (law.mu1*G0 - g)*rl2;
        }
        else
        {
            const scalar a =
                granularCore::inverseXiSquared(mu, law.mu1, lambda, d);
            const scalar Gl = granularCore::localFluidity(mu, p, rho, d, law);
            const scalar D =
                granularCore::localFluidityMuDerivative(mu, p, rho, d, law);
            S0 = a*(G0 - Gl);
            // dS/dG with 1/xi^2 frozen (positive) and the exact one, which
            // adds d(1/xi^2)/dG (G - G_loc) = -(mu/G) rl2 (G - G_loc):
            // the larger of the two (the exact one below the local root,
            // where the frozen one would overshoot; the frozen one above
            // it, where the exact one can vanish near mu1)
            const scalar cFrozen = a*(1 + D/G0);
            const scalar cExact = cFrozen - (mu/G0)*rl2*(G0 - Gl);
            c = max(cFrozen, cExact);
        }

        coeff[celli] = alpha*c + eps;
        source[celli] = alpha*(c*G0 - S0);
    }

    surfaceScalarField alphaf
    (
        IOobject("alphaf", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("one", dimless, 1.0)
    );
    if (alphaPtr)
    {
        alphaf = min(max(fvc::interpolate(*alphaPtr), scalar(0)), scalar(1));
    }

    fvScalarMatrix GEqn
    (
        fvm::Sp(coeff, G_)
      - fvm::laplacian(alphaf, G_, "laplacian(G)")
     ==
        source
    );
    GEqn.solve();

    scalarField& GNew = G_.primitiveFieldRef();
    forAll(GNew, celli)
    {
        GNew[celli] = max(GNew[celli], Gfloor[celli]);
    }
    G_.correctBoundaryConditions();
}


void Foam::granularRheologyModels::nonLocalFluidity::correct(volScalarField& nu)
{
    const tmp<volScalarField> tgammaDot(owner_.strainRate());
    const tmp<volScalarField> tP(pressure());
    const volScalarField& gammaDot = tgammaDot();
    const volScalarField& P = tP();

    for (label corr = 0; corr < coeffs_.nCorr; ++corr)
    {
        update(gammaDot, P);
    }

    const granularCore::regularisation& reg = props_.regularisation();
    const scalar nuMax = props_.nuMax();
    const scalar rRho = 1/rhoPhase_;

    auto value = [&](scalar p, scalar G) -> scalar
    {
        return min
        (
            granularCore::fluidityViscosity(reg.pressure(p), G)*rRho,
            nuMax
        );
    };

    scalarField& nuI = nu.primitiveFieldRef();
    forAll(nuI, celli)
    {
        nuI[celli] = value(P[celli], G_[celli]);
    }

    volScalarField::Boundary& nuBf = nu.boundaryFieldRef();
    forAll(nuBf, patchi)
    {
        fvPatchScalarField& nup = nuBf[patchi];
        if (nup.coupled())
        {
            continue;
        }
        // The boundary viscosity sets the face flux of the half cell next
        // to the boundary: the fluidity averaged over it, not its value on
        // the boundary (G = 0 on a wall would give nuMax, and a wall cell
        // without shear, where Eq. 7 has G ~ z)
        const scalarField& pp = P.boundaryField()[patchi];
        const fvPatchScalarField& Gb = G_.boundaryField()[patchi];
        const scalarField GP(Gb.patchInternalField());
        forAll(nup, facei)
        {
            nup[facei] = value(pp[facei], 0.5*(Gb[facei] + GP[facei]));
        }
    }
    nu.correctBoundaryConditions();
}
