#include "granularRheologyModel.H"
#include "viscosityModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(granularRheologyModel, 0);
    defineRunTimeSelectionTable(granularRheologyModel, dictionary);
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::checkFraction
(
    const volScalarField& f,
    const word& what,
    const scalar tol
)
{
    const scalar lo = gMin(f.primitiveField());
    const scalar hi = gMax(f.primitiveField());
    if (lo < -tol || hi > 1 + tol)
    {
        FatalErrorInFunction
            << "Invalid " << what << " in " << f.objectPath() << nl
            << "    " << f.name() << " must lie in [0, 1], found ["
            << lo << ", " << hi << "]" << nl
            << exit(FatalError);
    }
}


void Foam::checkConcentration(const volScalarField& Ci)
{
    checkFraction(Ci, "ice concentration", SMALL);
}


const Foam::volScalarField& Foam::lookupOrReadConcentration
(
    const granularProperties& props,
    const fvMesh& mesh
)
{
    const word& name = props.CiName();
    if (!mesh.foundObject<volScalarField>(name))
    {
        volScalarField* CiPtr = new volScalarField
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::MUST_READ,
                IOobject::AUTO_WRITE
            ),
            mesh
        );
        checkConcentration(*CiPtr);
        CiPtr->store();
        Info<< "granularRheology: read " << name
            << " (held fixed: this solver does not transport it)" << endl;
    }
    return mesh.lookupObject<volScalarField>(name);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRheologyModel::granularRheologyModel
(
    const granularProperties& props,
    const viscosityModel& owner,
    const volVectorField& U,
    const scalar rhoPhase
)
:
    props_(props),
    owner_(owner),
    U_(U),
    mesh_(U.mesh()),
    rhoPhase_(rhoPhase),
    CiPtr_(nullptr)
{
    if (props_.isMixture())
    {
        CiPtr_ = &lookupOrReadConcentration(props_, mesh_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::granularRheologyModel::pressure() const
{
    const word& pName = props_.pName();
    if (mesh_.foundObject<volScalarField>(pName))
    {
        const volScalarField& p = mesh_.lookupObject<volScalarField>(pName);
        return max(p, dimensionedScalar(p.dimensions(), Zero));
    }
    return tmp<volScalarField>::New
    (
        IOobject
        (
            "P0",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dimPressure, Zero)
    );
}


Foam::tmp<Foam::surfaceScalarField>
Foam::granularRheologyModel::faceViscosity() const
{
    FatalErrorInFunction
        << "faceViscosity faceRheology is not available for rheology "
        << props_.rheology() << nl
        << exit(FatalError);
    return tmp<surfaceScalarField>(nullptr);
}


void Foam::granularRheologyModel::read()
{
    if (props_.isMixture())
    {
        CiPtr_ = &lookupOrReadConcentration(props_, mesh_);
    }
    else
    {
        CiPtr_ = nullptr;
    }
}
