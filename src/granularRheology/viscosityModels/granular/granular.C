#include "granular.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "Time.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granular, 0);
    addToRunTimeSelectionTable(viscosityModel, granular, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::viscosityModels::granular::readRho
(
    const dictionary& viscosityProperties
) const
{
    const scalar expected = props_.referenceBulkDensity();
    if (!viscosityProperties.found("rho"))
    {
        // A single-phase solver: no phase entry; the scene's bulk density
        return expected;
    }
    const scalar rho = viscosityProperties.getCheck<scalar>
    (
        "rho", scalarMinMax::ge(VSMALL)
    );
    if (mag(rho - expected) > 1e-6*expected)
    {
        FatalIOErrorInFunction(viscosityProperties)
            << "Invalid entry rho " << rho << " in "
            << viscosityProperties.name() << nl
            << "    the granular phase's bulk density must be phi rho_"
            << (props_.isMixture() ? word("rock") : props_.oneSpeciesName())
            << " = " << props_.phi() << " x "
            << expected/props_.phi() << " = " << expected
            << " (constant/granularProperties)" << nl
            << exit(FatalIOError);
    }
    return rho;
}


void Foam::viscosityModels::granular::updateModel()
{
    if (!model_.valid() || model_->type() != props_.rheology())
    {
        model_ = granularRheologyModel::New(props_, *this, U_, rhoPhase_);
    }
    else
    {
        model_->read();
    }
    revision_ = props_.revision();

    if (props_.faceRheology() && !model_->hasFaceViscosity())
    {
        FatalIOErrorInFunction(props_.dict())
            << "Invalid entry faceViscosity faceRheology in "
            << props_.dict().name() << nl
            << "    rheology " << props_.rheology() << " has no face form"
            << " (nonLocal: the NGF face viscosity is the face mean of the"
            << " fluidity, fvSchemes interpolate(nu1) harmonic)" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::granular::granular
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    props_(granularProperties::New(U.db())),
    revision_(-1),
    rhoPhase_(readRho(viscosityProperties)),
    nu_
    (
        IOobject
        (
            name,
            U.time().timeName(),
            U.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),
    model_(nullptr)
{
    updateModel();
    model_->correct(nu_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::viscosityModels::granular::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);
    rhoPhase_ = readRho(viscosityProperties);
    updateModel();
    return true;
}
