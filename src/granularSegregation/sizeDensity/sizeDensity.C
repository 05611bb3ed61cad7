#include "sizeDensity.H"
#include "inputError.H"
#include "segregationClosureDict.H"
#include "vanLeerLimiter.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "uniformDimensionedFields.H"
#include "granularProperties.H"
#include "Time.H"
#include "PstreamReduceOps.H"

namespace Foam
{
namespace segregationModels
{
    defineTypeNameAndDebug(sizeDensity, 0);
    addToRunTimeSelectionTable(segregationModel, sizeDensity, dictionary);
}
}


void Foam::segregationModels::sizeDensity::readCoeffs(const dictionary& coeffs)
{
    closure_ = readSegregationClosure
    (
        coeffs,
        granularCore::segregationClosure(),
        {"U", "p", "scheme", "direction", "directionField"}
    );
    UName_ = coeffs.getOrDefault<word>("U", "U");
    const word scheme(coeffs.getOrDefault<word>("scheme", "upwind"));
    if (scheme != "upwind" && scheme != "vanLeer")
    {
        FatalIOErrorInFunction(coeffs)
            << "Unknown segregation scheme " << scheme << " in "
            << coeffs.name() << " (valid: upwind vanLeer)" << nl
            << exit(FatalIOError);
    }
    vanLeer_ = scheme == "vanLeer";

    const fvMesh& mesh = alpha_.mesh();
    if (coeffs.found("direction") && coeffs.found("directionField"))
    {
        FatalIOErrorInFunction(coeffs)
            << "Both direction and directionField in " << coeffs.name()
            << ": give one" << nl << exit(FatalIOError);
    }
    if
    (
        coeffs.found("directionField")
     && upField_.valid()
     && upField_().name() == coeffs.get<word>("directionField")
    )
    {
        // Re-read (runTimeModifiable): the field read at the start is kept
        // (it is not written, so later time folders do not hold it)
    }
    else if (coeffs.found("directionField"))
    {
        const word name(coeffs.get<word>("directionField"));
        upField_.reset
        (
            new volVectorField
            (
                IOobject
                (
                    name,
                    mesh.time().timeName(),
                    mesh,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh
            )
        );
        volVectorField& n = upField_.ref();
        const scalar minMag = gMin(mag(n.primitiveField())());
        if (!(minMag > VSMALL))
        {
            FatalIOErrorInFunction(coeffs)
                << "directionField " << name << " (" << n.objectPath()
                << ") has a zero vector in a cell: every cell needs a"
                << " direction" << nl << exit(FatalIOError);
        }
        n.primitiveFieldRef() /= mag(n.primitiveField());
        n.correctBoundaryConditions();
        up_ = vector(0, 0, 1);      // unused
    }
    else if (coeffs.found("direction"))
    {
        upField_.clear();
        up_ = coeffs.get<vector>("direction");
    }
    else if (mesh.foundObject<uniformDimensionedVectorField>("g"))
    {
        upField_.clear();
        up_ = -mesh.lookupObject<uniformDimensionedVectorField>("g").value();
    }
    else if (mesh.time().foundObject<uniformDimensionedVectorField>("g"))
    {
        upField_.clear();
        // v1912 registers gravity (meshObjects::gravity) on the Time
        up_ = -mesh.time().lookupObject<uniformDimensionedVectorField>("g").value();
    }
    else
    {
        FatalIOErrorInFunction(coeffs)
            << "No entry direction in " << coeffs.name()
            << " and no gravity g registered to take it from" << nl
            << exit(FatalIOError);
    }
    if (mag(up_) < VSMALL)
    {
        FatalIOErrorInFunction(coeffs)
            << "The segregation direction is zero (direction or g) in "
            << coeffs.name() << nl << exit(FatalIOError);
    }
    up_ /= mag(up_);

    // Species, contact laws and field names of the scene (checked where
    // it is parsed)
    const granularProperties& props = granularProperties::New(mesh);
    const granularCore::mixtureRheology& m = props.mixtureRheology();
    rock_ = m.rock();
    ice_ = m.ice();
    if
    (
        closure_.densityFriction
     == granularCore::segregationClosure::densityFrictionModel::contactRatio
    )
    {
        // mu1 of the light species' own law over that of the rock-ice law
        const scalar mu1Own =
            ice_.rho <= rock_.rho ? m.iceIce().mu1 : m.rockRock().mu1;
        const scalar mu1Cross = m.rockIce().mu1;
        closure_.frictionRatio =
            mu1Own > 0 && mu1Cross > 0 ? mu1Own/mu1Cross : 1;
    }
    pName_ = coeffs.getOrDefault<word>("p", props.pName());
}


Foam::segregationModels::sizeDensity::sizeDensity
(
    const dictionary& coeffs,
    const volScalarField& alpha,
    const volScalarField& Ci
)
:
    segregationModel(coeffs, alpha, Ci),
    UName_("U"),
    pName_("p"),
    vanLeer_(false),
    up_(0, 0, 1),
    phiQ_
    (
        IOobject("phiSeg", alpha.time().timeName(), alpha.mesh()),
        alpha.mesh(),
        dimensionedScalar(dimVolume/dimTime, Zero)
    ),
    alphaD_
    (
        IOobject("alphaDSeg", alpha.time().timeName(), alpha.mesh()),
        alpha.mesh(),
        dimensionedScalar(dimArea/dimTime, Zero)
    ),
    F_
    (
        IOobject("FSeg", alpha.time().timeName(), alpha.mesh()),
        alpha.mesh(),
        dimensionedScalar(dimVolume/dimTime, Zero)
    )
{
    readCoeffs(coeffs);
    Info<< "Segregation sizeDensity: "
        << segregationClosureSummary(closure_).c_str() << ", scheme "
        << (vanLeer_ ? "vanLeer" : "upwind") << ", up ";
    if (upField_.valid())
    {
        Info<< "field " << upField_().name() << nl;
    }
    else
    {
        Info<< up_ << nl;
    }
}


void Foam::segregationModels::sizeDensity::correct()
{
    const fvMesh& mesh = alpha_.mesh();
    const volVectorField& U = mesh.lookupObject<volVectorField>(UName_);
    // The mobility of the closure per cell (the shear rate, or with
    // mobility fluctuation the rate of granularCore::segregationClosure::
    // rate from the cell's pressure); face values: the mean of two cells
    volScalarField gammaDot(sqrt(2.0)*mag(symm(fvc::grad(U))));
    if
    (
        closure_.mobility
     == granularCore::segregationClosure::mobilityModel::fluctuation
    )
    {
        const volScalarField& p = mesh.lookupObject<volScalarField>(pName_);
        if (p.dimensions() != dimPressure)
        {
            FatalErrorInFunction
                << "mobility fluctuation needs the pressure " << pName_
                << " in Pa, its dimensions are " << p.dimensions() << nl
                << exit(FatalError);
        }
        scalarField& m = gammaDot.primitiveFieldRef();
        forAll(m, i)
        {
            const scalar C = min(max(Ci_[i], scalar(0)), scalar(1));
            m[i] = closure_.rate
            (
                m[i], p[i],
                C*ice_.rho + (1 - C)*rock_.rho,
                C*ice_.d + (1 - C)*rock_.d
            );
        }
        gammaDot.correctBoundaryConditions();
    }

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const surfaceVectorField& Sf = mesh.Sf();

    // Face segregation direction: the uniform up_, or the normalised mean
    // of the two cells' directionField vectors
    auto faceUp = [&](const vector& nA, const vector& nB)
    {
        const vector m(nA + nB);
        const scalar mm = mag(m);
        return mm > VSMALL ? vector(m/mm) : vector(Zero);
    };

    auto faceValues = [&](scalar aA, scalar aB, scalar cA, scalar cB,
        scalar gA, scalar gB, const vector& S, const vector& up, scalar& q,
        scalar& aD)
    {
        const scalar alphaF = min(max(min(aA, aB), scalar(0)), scalar(1));
        const scalar Cf = min(max(0.5*(cA + cB), scalar(0)), scalar(1));
        const scalar gd = 0.5*(gA + gB);
        q = alphaF*gd*closure_.length(rock_, ice_, Cf)*(up & S);
        aD = alphaF*closure_.diffusivity(rock_, ice_, Cf, gd);
    };

    scalarField& q = phiQ_.primitiveFieldRef();
    scalarField& aD = alphaD_.primitiveFieldRef();
    forAll(own, f)
    {
        const label a = own[f], b = nei[f];
        const vector up
        (
            upField_.valid() ? faceUp(upField_()[a], upField_()[b]) : up_
        );
        faceValues
        (
            alpha_[a], alpha_[b], Ci_[a], Ci_[b], gammaDot[a], gammaDot[b],
            Sf[f], up, q[f], aD[f]
        );
    }

    forAll(mesh.boundary(), patchi)
    {
        fvsPatchScalarField& qp = phiQ_.boundaryFieldRef()[patchi];
        fvsPatchScalarField& dp = alphaD_.boundaryFieldRef()[patchi];
        const fvPatchScalarField& alphaP = alpha_.boundaryField()[patchi];
        if (alphaP.coupled())
        {
            const scalarField aA(alphaP.patchInternalField());
            const scalarField aB(alphaP.patchNeighbourField());
            const scalarField cA(Ci_.boundaryField()[patchi].patchInternalField());
            const scalarField cB(Ci_.boundaryField()[patchi].patchNeighbourField());
            const scalarField gA(gammaDot.boundaryField()[patchi].patchInternalField());
            const scalarField gB(gammaDot.boundaryField()[patchi].patchNeighbourField());
            const vectorField& S = Sf.boundaryField()[patchi];
            vectorField upP(S.size(), up_);
            if (upField_.valid())
            {
                const fvPatchVectorField& nP = upField_().boundaryField()[patchi];
                const vectorField nA(nP.patchInternalField());
                const vectorField nB(nP.patchNeighbourField());
                forAll(upP, i)
                {
                    upP[i] = faceUp(nA[i], nB[i]);
                }
            }
            forAll(qp, i)
            {
                faceValues
                (
                    aA[i], aB[i], cA[i], cB[i], gA[i], gB[i], S[i], upP[i],
                    qp[i], dp[i]
                );
            }
        }
        else
        {
            qp = 0;
            dp = 0;
        }
    }

    // Stability of the explicit flux(): Courant number of the segregation
    // and diffusion number, on the internal faces
    const scalar dt = mesh.time().deltaTValue();
    const surfaceScalarField& deltaCoeffs = mesh.deltaCoeffs();
    const scalarField& magSf = mesh.magSf();
    scalar co = 0, di = 0;
    forAll(own, f)
    {
        co = max(co, 2*mag(q[f])/magSf[f]*deltaCoeffs[f]*dt);
        di = max(di, 2*aD[f]*sqr(deltaCoeffs[f])*dt);
    }
    reduce(co, maxOp<scalar>());
    reduce(di, maxOp<scalar>());
    // vanLeer: the forward-Euler MUSCL bound halves the Courant limit
    const scalar coMax = vanLeer_ ? 0.5 : 1;
    if (co > coMax || di > 1)
    {
        WarningInFunction
            << "segregation sizeDensity: time step " << dt << " s exceeds the"
            << " explicit limits (segregation Courant " << co
            << ", diffusion number " << di << "; they must stay below "
            << coMax << " and 1)" << endl;
    }

    updateFlux();
}


namespace
{

//- Limited linear reconstruction of C at a face from the cell P whose
//  neighbour across the face is N (d = x_N - x_P, gradP the cell gradient
//  at P): granularCore::vanLeerFace with dFwd = C_N - C_P and the backward
//  difference dBack = 2 d.gradP - dFwd (the upwind-cell difference C_P -
//  C_U on a uniform line with Gauss linear gradients, as in OpenFOAM's
//  NVD/TVD limitedSchemes). Next to a wall with a zero-gradient C (Gauss
//  gradient from the cell's own value at the wall face) dBack vanishes on
//  a uniform line: first order there, as in granularCore::segregatingColumn.
inline Foam::scalar vanLeerFace
(
    const Foam::scalar CP,
    const Foam::scalar CN,
    const Foam::vector& gradP,
    const Foam::vector& d
)
{
    const Foam::scalar dFwd = CN - CP;
    return granularCore::vanLeerFace(CP, 2*(d & gradP) - dFwd, dFwd);
}

} // End anonymous namespace


void Foam::segregationModels::sizeDensity::updateFlux()
{
    // F = q a (1 - b) for q >= 0, q b (1 - a) for q < 0 (the moving species
    // leaves a cell only where it is present and enters one only where
    // there is room), a and b the owner's and the neighbour's C_i (upwind)
    // or their van Leer reconstructions at the face (vanLeer, as
    // segregatingColumn's scheme vanLeer). Each face flux enters its two
    // cells with opposite signs, so the ice volume is conserved to
    // round-off; no segregation flux through non-coupled boundaries.
    const fvMesh& mesh = Ci_.mesh();
    tmp<volVectorField> tgradC;
    if (vanLeer_)
    {
        tgradC = fvc::grad(Ci_);
    }
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const volVectorField& Cc = mesh.C();
    surfaceScalarField& F = F_;

    auto product = [](scalar q, scalar a, scalar b)
    {
        return q >= 0
            ? q*min(max(1 - b, scalar(0)), scalar(1))*a
            : q*min(max(1 - a, scalar(0)), scalar(1))*b;
    };

    forAll(own, f)
    {
        const label P = own[f], N = nei[f];
        scalar a = Ci_[P], b = Ci_[N];
        if (vanLeer_)
        {
            const vector d(Cc[N] - Cc[P]);
            a = vanLeerFace(Ci_[P], Ci_[N], tgradC()[P], d);
            b = vanLeerFace(Ci_[N], Ci_[P], tgradC()[N], -d);
        }
        F[f] = product(phiQ_[f], a, b);
    }
    forAll(mesh.boundary(), patchi)
    {
        fvsPatchScalarField& Fp = F.boundaryFieldRef()[patchi];
        const fvPatchScalarField& Cp = Ci_.boundaryField()[patchi];
        if (!Cp.coupled())
        {
            Fp = 0;
            continue;
        }
        const scalarField cA(Cp.patchInternalField());
        const scalarField cB(Cp.patchNeighbourField());
        const scalarField& qp = phiQ_.boundaryField()[patchi];
        vectorField gA, gB, d;
        if (vanLeer_)
        {
            const fvPatchVectorField& gp = tgradC().boundaryField()[patchi];
            gA = gp.patchInternalField();
            gB = gp.patchNeighbourField();
            // Cell-centre to cell-centre across the coupled face
            d = mesh.boundary()[patchi].delta();
        }
        forAll(Fp, i)
        {
            scalar a = cA[i], b = cB[i];
            if (vanLeer_)
            {
                a = vanLeerFace(cA[i], cB[i], gA[i], d[i]);
                b = vanLeerFace(cB[i], cA[i], gB[i], -d[i]);
            }
            Fp[i] = product(qp[i], a, b);
        }
    }

    // Shear-induced diffusion (alphaD_ is zero on non-coupled patches)
    F -= alphaD_*fvc::snGrad(Ci_)*mesh.magSf();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::segregationModels::sizeDensity::flux() const
{
    return tmp<surfaceScalarField>::New("FSeg", F_);
}


bool Foam::segregationModels::sizeDensity::read(const dictionary& coeffs)
{
    segregationModel::read(coeffs);
    readCoeffs(coeffs);
    return true;
}
