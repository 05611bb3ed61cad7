#include "granularRheologyModel.H"

Foam::autoPtr<Foam::granularRheologyModel> Foam::granularRheologyModel::New
(
    const granularProperties& props,
    const viscosityModel& owner,
    const volVectorField& U,
    const scalar rhoPhase
)
{
    const word modelType
    (
        granularProperties::rheologyTypeNames[props.rheology()]
    );

    if (props.rheology() == granularProperties::rheologyType::none)
    {
        FatalErrorInFunction
            << "rheology none in constant/granularProperties" << nl
            << "    means no granular phase: the first phase of"
            << " constant/transportProperties must then not have"
            << " transportModel granular" << nl
            << exit(FatalError);
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalErrorInFunction
            << "Unknown granular rheology " << modelType << nl
            << "Valid rheologies: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalError);
    }

    return autoPtr<granularRheologyModel>(cstrIter()(props, owner, U, rhoPhase));
}
