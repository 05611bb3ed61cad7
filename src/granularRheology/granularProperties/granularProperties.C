#include "granularProperties.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::granularProperties::rheologyType>
Foam::granularProperties::rheologyTypeNames
({
    { rheologyType::local, "local" },
    { rheologyType::nonLocal, "nonLocal" },
});

const Foam::Enum<Foam::granularProperties::mixtureType>
Foam::granularProperties::mixtureTypeNames
({
    { mixtureType::oneSpecies, "oneSpecies" },
    { mixtureType::contactProbability, "contactProbability" },
});


// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

granularCore::species readSpecies(const dictionary& speciesDict, const word& name)
{
    const dictionary& d = speciesDict.subDict(name);
    return granularCore::species
    {
        d.getCheck<scalar>("d", scalarMinMax::ge(VSMALL)),
        d.getCheck<scalar>("rho", scalarMinMax::ge(VSMALL))
    };
}

granularCore::muILaw readLaw(const dictionary& muIDict, const word& name)
{
    const dictionary& d = muIDict.subDict(name);
    return granularCore::muILaw
    {
        d.getCheck<scalar>("mu1", scalarMinMax::ge(0)),
        d.get<scalar>("mu2"),
        d.getCheck<scalar>("I0", scalarMinMax::ge(VSMALL))
    };
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::dictionary& Foam::dictionaryOfKey
(
    const dictionary& dict,
    const std::string& key
)
{
    const dictionary* d = &dict;
    std::string::size_type start = 0, dot;
    while ((dot = key.find('.', start)) != std::string::npos)
    {
        const word part(key.substr(start, dot - start));
        if (!d->isDict(part))
        {
            break;
        }
        d = &d->subDict(part);
        start = dot + 1;
    }
    return *d;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularProperties::granularProperties(const dictionary& dict)
:
    rheology_(rheologyType::local),
    mixture_(mixtureType::oneSpecies),
    segregation_("none"),
    oneSpeciesName_("rock"),
    phi_(0.6),
    lambda_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularProperties::read(const dictionary& dict)
{
    rheology_ = rheologyTypeNames.get("rheology", dict);
    mixture_ = mixtureTypeNames.get("mixture", dict);
    segregation_ = dict.getOrDefault<word>("segregation", "none");
    phi_ = dict.getCheckOrDefault<scalar>
    (
        "phi", 0.6, scalarMinMax(VSMALL, 1)
    );

    lambda_ = 0;
    if (nonLocal())
    {
        lambda_ = dict.subDict("nonLocalCoeffs").getCheck<scalar>
        (
            "lambda", scalarMinMax::ge(VSMALL)
        );
    }

    const dictionary& speciesDict = dict.subDict("species");
    const dictionary& muIDict = dict.subDict("muI");

    if (isMixture())
    {
        const granularCore::species rock = readSpecies(speciesDict, "rock");
        const granularCore::species ice = readSpecies(speciesDict, "ice");
        const granularCore::muILaw rr = readLaw(muIDict, "rockRock");
        const granularCore::muILaw ii = readLaw(muIDict, "iceIce");
        const granularCore::muILaw ri = readLaw(muIDict, "rockIce");

        mixtureRheology_ = checkedInput(dict, [&]
        {
            return std::make_unique<granularCore::mixtureRheology>
            (
                rock, ice, rr, ii, ri
            );
        });
    }
    else
    {
        const dictionary& coeffs = dict.subDict("oneSpeciesCoeffs");
        oneSpeciesName_ = coeffs.get<word>("species");
        if (oneSpeciesName_ != "rock" && oneSpeciesName_ != "ice")
        {
            FatalIOErrorInFunction(coeffs)
                << "Invalid entry species " << oneSpeciesName_
                << " in " << coeffs.name() << nl
                << "    valid: rock, ice" << nl
                << exit(FatalIOError);
        }
        const word lawName = oneSpeciesName_ + word(oneSpeciesName_ == "rock" ? "Rock" : "Ice");
        const granularCore::species grain = readSpecies(speciesDict, oneSpeciesName_);
        const granularCore::muILaw law = readLaw(muIDict, lawName);

        mixtureRheology_ = checkedInput(dict, [&]
        {
            return std::make_unique<granularCore::mixtureRheology>
            (
                granularCore::mixtureRheology::oneSpecies
                (
                    grain, law, "species." + oneSpeciesName_, "muI." + lawName
                )
            );
        });
    }
}


void Foam::granularProperties::writeSummary(Ostream& os) const
{
    os  << "Granular effects:" << nl
        << "    rheology    " << rheologyTypeNames[rheology_];
    if (nonLocal())
    {
        os  << " (NGF, Eqs. 6-9, lambda = " << lambda_ << ")" << nl;
    }
    else
    {
        os  << " (mu(I), Eq. 1)" << nl;
    }
    os  << "    mixture     " << mixtureTypeNames[mixture_];
    if (isMixture())
    {
        os  << " (contact probabilities, Eqs. 2-5; R = d_r/d_i = "
            << mixtureRheology_->sizeRatio() << ")";
    }
    else
    {
        os  << " (" << oneSpeciesName_ << ")";
    }
    os  << nl
        << "    segregation " << segregation_ << nl;
}
