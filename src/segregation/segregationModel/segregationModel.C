#include "segregationModel.H"

namespace Foam
{
    defineTypeNameAndDebug(segregationModel, 0);
    defineRunTimeSelectionTable(segregationModel, dictionary);
}


Foam::segregationModel::segregationModel
(
    const dictionary& coeffs,
    const volScalarField& alpha,
    const volScalarField& Ci
)
:
    coeffs_(coeffs),
    alpha_(alpha),
    Ci_(Ci)
{}


bool Foam::segregationModel::read(const dictionary& coeffs)
{
    coeffs_ = coeffs;
    return true;
}
