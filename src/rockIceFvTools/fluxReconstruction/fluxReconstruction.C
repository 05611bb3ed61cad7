/*---------------------------------------------------------------------------*\
  rockIceFoam: rockIceFvTools
\*---------------------------------------------------------------------------*/

#include "fluxReconstruction.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fluxReconstruction, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fluxReconstruction::calcInvT()
{
    const fvMesh& mesh = mesh_;
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const vectorField& Sf = mesh.Sf();
    const scalarField& magSf = mesh.magSf();

    tensorField T(mesh.nCells(), Zero);

    forAll(owner, facei)
    {
        const tensor t(Sf[facei]*Sf[facei]/magSf[facei]);
        T[owner[facei]] += t;
        T[neighbour[facei]] += t;
    }

    // Boundary faces, the empty and wedge ones included (fvPatch sizes of
    // empty patches are zero: their faces come from the polyPatch)
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const vectorField& allSf = mesh.faceAreas();
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const vector& s = allSf[facei];
            const scalar ms = mag(s);
            if (ms > VSMALL)
            {
                T[pp.faceCells()[i]] += s*s/ms;
            }
        }
    }

    invT_.setSize(mesh.nCells());
    forAll(T, celli)
    {
        const scalar d = det(T[celli]);
        if (mag(d) < VSMALL*magSqr(T[celli])*mag(T[celli]))
        {
            FatalErrorInFunction
                << "Cell " << celli << " at " << mesh.C()[celli]
                << " has a singular face-normal tensor " << T[celli]
                << " (a cell with faces in fewer than three directions)"
                << exit(FatalError);
        }
        invT_[celli] = inv(T[celli], d);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluxReconstruction::fluxReconstruction(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::MoveableMeshObject, fluxReconstruction>(mesh),
    invT_()
{
    calcInvT();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::fluxReconstruction::reconstruct
(
    const surfaceScalarField& ssf
) const
{
    const fvMesh& mesh = mesh_;
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const surfaceVectorField& Sf = mesh.Sf();
    const surfaceScalarField& magSf = mesh.magSf();

    // sum_f (S_f/|S_f|) ssf_f, in its own storage
    vectorField s(mesh.nCells(), Zero);

    forAll(owner, facei)
    {
        const vector v(Sf[facei]*ssf[facei]/magSf[facei]);
        s[owner[facei]] += v;
        s[neighbour[facei]] += v;
    }

    forAll(ssf.boundaryField(), patchi)
    {
        const fvsPatchScalarField& pssf = ssf.boundaryField()[patchi];
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        const vectorField& pSf = Sf.boundaryField()[patchi];
        const scalarField& pMagSf = magSf.boundaryField()[patchi];

        forAll(pssf, i)
        {
            s[faceCells[i]] += pSf[i]*pssf[i]/pMagSf[i];
        }
    }

    tmp<volVectorField> tU
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + ssf.name() + ')',
                ssf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensioned<vector>(ssf.dimensions()/dimArea, Zero),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    volVectorField& U = tU.ref();

    vectorField& Ui = U.primitiveFieldRef();
    forAll(Ui, celli)
    {
        Ui[celli] = invT_[celli] & s[celli];
    }

    U.correctBoundaryConditions();

    return tU;
}


Foam::tmp<Foam::volVectorField> Foam::fluxReconstruction::reconstruct
(
    const tmp<surfaceScalarField>& tssf
) const
{
    tmp<volVectorField> tU(reconstruct(tssf()));
    tssf.clear();
    return tU;
}


bool Foam::fluxReconstruction::movePoints()
{
    calcInvT();
    return true;
}


// * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::fvc::reconstructFlux
(
    const surfaceScalarField& ssf
)
{
    return fluxReconstruction::New(ssf.mesh()).reconstruct(ssf);
}


Foam::tmp<Foam::volVectorField> Foam::fvc::reconstructFlux
(
    const tmp<surfaceScalarField>& tssf
)
{
    return fluxReconstruction::New(tssf().mesh()).reconstruct(tssf);
}
