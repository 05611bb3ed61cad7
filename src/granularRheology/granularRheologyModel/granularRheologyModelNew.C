#include "granularRheologyModel.H"

Foam::autoPtr<Foam::granularRheologyModel> Foam::granularRheologyModel::New
(
    const granularProperties& props,
    const viscosityModel& owner,
    const volVectorField& U,
    const scalar rhoPhase
)
{
    const word& modelType = props.rheology();

    if (!props.hasRheology())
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
        FatalIOErrorInFunction(props.dict())
            << "Unknown granular rheology " << modelType
            << " (entry rheology of " << props.dict().name() << ")" << nl
            << "Valid rheologies: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << " and none" << nl
            << exit(FatalIOError);
    }

    return autoPtr<granularRheologyModel>(cstrIter()(props, owner, U, rhoPhase));
}
