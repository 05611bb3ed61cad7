#include "mixtureRheology.H"
#include "inputError.H"

namespace granularCore
{

void species::validate(const std::string& name) const
{
    requirePositive(name + ".d", d);
    requirePositive(name + ".rho", rho);
}


mixtureRheology::mixtureRheology
(
    const species& rock,
    const species& ice,
    const muILaw& rockRock,
    const muILaw& iceIce,
    const muILaw& rockIce
)
:
    rock_(rock),
    ice_(ice),
    rockRock_(rockRock),
    iceIce_(iceIce),
    rockIce_(rockIce)
{
    rock_.validate("species.rock");
    ice_.validate("species.ice");
    rockRock_.validate("muI.rockRock");
    iceIce_.validate("muI.iceIce");
    rockIce_.validate("muI.rockIce");
}


mixtureRheology mixtureRheology::oneSpecies
(
    const species& grain,
    const muILaw& law,
    const std::string& grainName,
    const std::string& lawName
)
{
    grain.validate(grainName);
    law.validate(lawName);
    return mixtureRheology(grain, grain, law, law, law);
}


muILaw mixtureRheology::law(double Ci) const noexcept
{
    if (weighting_ == weighting::concentration)
    {
        return weightedSum(Ci, iceIce_, 1 - Ci, rockRock_, 0, rockIce_);
    }
    const contactProbability p = probabilities(Ci);
    return weightedSum(p.pii, iceIce_, p.prr, rockRock_, p.pri, rockIce_);
}


void mixtureRheology::validateConcentration(double Ci, const std::string& key)
{
    requireInRange(key, Ci, 0, 1);
}

} // End namespace granularCore
