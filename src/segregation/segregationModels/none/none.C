#include "none.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace segregationModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(segregationModel, none, dictionary);
}
}


Foam::segregationModels::none::none
(
    const dictionary& coeffs,
    const volScalarField& alpha,
    const volScalarField& Ci
)
:
    segregationModel(coeffs, alpha, Ci)
{}


Foam::tmp<Foam::fvScalarMatrix>
Foam::segregationModels::none::divFlux(volScalarField& Ci) const
{
    FatalErrorInFunction
        << "segregation none has no flux term (active() is false)"
        << exit(FatalError);
    return tmp<fvScalarMatrix>::New(Ci, dimVolume/dimTime);
}
