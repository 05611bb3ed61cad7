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


Foam::tmp<Foam::surfaceScalarField>
Foam::segregationModels::none::flux() const
{
    FatalErrorInFunction
        << "segregation none has no flux term (active() is false)"
        << exit(FatalError);
    return tmp<surfaceScalarField>();
}
