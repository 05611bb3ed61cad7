#include "createRDeltaT.H"

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"


// The scene: the one dictionary that names the simulated effects
Info<< "Reading granularProperties\n" << endl;
const granularProperties& granular = granularProperties::New(mesh);
granular.writeSummary(Info);
Info<< endl;

// Ice concentration of the granular phase (mixtures only); created before
// the transport model, whose rheology uses it
autoPtr<volScalarField> CiPtr;
if (granular.isMixture())
{
    Info<< "Reading field " << granular.CiName() << nl << endl;
    CiPtr.reset
    (
        new volScalarField
        (
            IOobject
            (
                granular.CiName(),
                runTime.timeName(),
                mesh,
                IOobject::MUST_READ,
                IOobject::AUTO_WRITE
            ),
            mesh
        )
    );
    checkConcentration(CiPtr());

    // The C_i equation keeps 0 <= C_i <= 1 only with upwind face values
    // (CiEqn.H): any other scheme lets C_i leave [0, 1] in the interface
    // cells where the species meet, and the mixture density with it
    {
        ITstream& scheme = mesh.divScheme("div(alphaPhi,Ci)");
        word kind;
        for (label i = 0; i + 1 < scheme.size(); ++i)
        {
            if (scheme[i].isWord() && scheme[i].wordToken() == "Gauss")
            {
                kind = scheme[i + 1].isWord() ? scheme[i + 1].wordToken() : word::null;
            }
        }
        if (kind != "upwind")
        {
            OStringStream found;
            forAll(scheme, i)
            {
                found << (i ? " " : "") << scheme[i];
            }
            FatalIOErrorInFunction(mesh.schemesDict())
                << "div(alphaPhi,Ci) must be 'Gauss upwind' in "
                << mesh.schemesDict().name() << " (found '"
                << found.str().c_str() << "'): the ice concentration is"
                << " bounded only with upwind face values"
                << exit(FatalIOError);
        }
        scheme.rewind();
    }
}


Info<< "Reading transportProperties\n" << endl;
granularTwoPhaseMixture mixture
(
    U,
    phi,
    !granular.hasRheology()
);

volScalarField& alpha1(mixture.alpha1());
volScalarField& alpha2(mixture.alpha2());

const dimensionedScalar& rho1 = mixture.rho1();
const dimensionedScalar& rho2 = mixture.rho2();

// The phase fraction as read (0/ or a restart time): a run writes it within
// the MULES bounds (a few 1e-6 at most), so values outside [0, 1] by more
// than 1e-3 are input errors
checkFraction(alpha1, "phase fraction", 1e-3);

if (alpha1.name() != granular.alphaName())
{
    FatalErrorInFunction
        << "The granular phase fraction is " << alpha1.name()
        << " but constant/granularProperties names " << granular.alphaName()
        << " (entry fields.alpha)" << exit(FatalError);
}

// Bulk density of the granular phase: rho1 = phi rho_rock (mixture) or
// phi rho_species (checked by the viscosity model); a mixture adds
// C_i phi (rho_ice - rho_rock)
const dimensionedScalar drhoIce
(
    "drhoIce",
    dimDensity,
    granular.isMixture() ? granular.bulkDensity(1) - granular.bulkDensity(0) : 0
);

// Need to store rho for ddt(rho, U)
volScalarField rho
(
    IOobject
    (
        "rho",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT
    ),
    alpha1*rho1 + alpha2*rho2
);
if (CiPtr.valid())
{
    mesh.setFluxRequired(CiPtr().name());
    CiPtr().oldTime();
    rho == alpha1*rho1 + alpha2*rho2
      + max(alpha1, scalar(0))*CiPtr()*drhoIce;
}
rho.oldTime();


// Mass flux
surfaceScalarField rhoPhi
(
    IOobject
    (
        "rhoPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::interpolate(rho)*phi
);


#include "readGravitationalAcceleration.H"

// constant/g is read whatever its dimensions; wrong ones would abort later
// in the first momentum equation ("Different dimensions for (a + b)")
// without naming the file: reject them here
if (g.dimensions() != dimAcceleration)
{
    FatalErrorInFunction
        << "Wrong dimensions " << g.dimensions()
        << " of the entry 'dimensions' in "
        << static_cast<const uniformDimensionedVectorField&>(g).objectPath() << nl
        << "    g is an acceleration: dimensions " << dimAcceleration
        << " ([0 1 -2 0 0 0 0])" << nl
        << exit(FatalError);
}

#include "periodicGravity.H"
#include "readhRef.H"
#include "gh.H"


volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    p_rgh + rho*gh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell
(
    p,
    p_rgh,
    pimple.dict(),
    pRefCell,
    pRefValue
);

#include "pRefCorrect.H"

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired(alpha1.name());

// The viscosities again, now that p exists (the transport model was built
// before it, with P = pMin)
mixture.correctViscosity();

// MULES compressed flux is registered in case scalarTransport FO needs it.
surfaceScalarField alphaPhiUn
(
    IOobject
    (
        "alphaPhiUn",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(phi.dimensions(), Zero)
);

// Segregation flux of the C_i equation (mixtures only)
autoPtr<segregationModel> segregation;
if (CiPtr.valid())
{
    segregation = segregationModel::New
    (
        granular.segregation(),
        granular.segregationCoeffs(),
        alpha1,
        CiPtr()
    );
}
// The parse of granularProperties the segregation model last read (CiEqn.H
// re-reads its coefficients after the file changed)
label segregationRevision = granular.revision();

#include "createMRF.H"
#include "createFvOptions.H"
