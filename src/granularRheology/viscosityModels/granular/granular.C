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


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::IOdictionary& Foam::granularPropertiesDict(const objectRegistry& db)
{
    const word name("granularProperties");
    if (!db.foundObject<IOdictionary>(name))
    {
        IOdictionary* dictPtr = new IOdictionary
        (
            IOobject
            (
                name,
                db.time().constant(),
                db,
                IOobject::MUST_READ_IF_MODIFIED,
                IOobject::NO_WRITE
            )
        );
        dictPtr->store();
    }
    return db.lookupObject<IOdictionary>(name);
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
    props_(granularPropertiesDict(U.db())),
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
    model_(granularRheologyModel::New(props_, *this, U, rhoPhase_))
{
    model_->correct(nu_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::viscosityModels::granular::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);

    const IOdictionary& dict = granularPropertiesDict(U_.db());
    const granularProperties::rheologyType old = props_.rheology();
    props_.read(dict);
    rhoPhase_ = readRho(viscosityProperties);

    if (props_.rheology() != old)
    {
        model_ = granularRheologyModel::New(props_, *this, U_, rhoPhase_);
    }
    else
    {
        model_->read();
    }
    return true;
}
