#include "granularProperties.H"

#include <algorithm>
#include <vector>
#include "IOstreams.H"
#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::granularProperties::mixtureType>
Foam::granularProperties::mixtureTypeNames
({
    { mixtureType::oneSpecies, "oneSpecies" },
    { mixtureType::contactProbability, "contactProbability" },
    { mixtureType::concentrationWeighted, "concentrationWeighted" },
});


// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Edit distance of two keys (Levenshtein: insertions, deletions and
//  substitutions), to name the valid key nearest a misspelt one
std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j-1] + 1, diag + (a[i-1] != b[j-1])});
            diag = up;
        }
    }
    return row[b.size()];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::string Foam::nearestKey
(
    const std::string& key,
    const std::vector<std::string>& valid
)
{
    std::string nearest;
    std::size_t nearestDistance = std::string::npos;
    for (const std::string& k : valid)
    {
        const std::size_t d = editDistance(key, k);
        if (d < nearestDistance)
        {
            nearest = k;
            nearestDistance = d;
        }
    }
    return nearest;
}


void Foam::checkKeys
(
    const dictionary& dict,
    std::initializer_list<const char*> known,
    const bool anyCoeffs
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile" || (anyCoeffs && key.size() > 6 && key.ends_with("Coeffs")))
        {
            continue;
        }
        bool found = false;
        for (const char* k : known)
        {
            found = found || key == k;
        }
        if (!found && known.size() == 0)
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << key << "' in " << dict.name()
                << " (this dictionary takes no entries)" << nl
                << exit(FatalIOError);
        }
        if (!found)
        {
            const std::string nearest =
                nearestKey(key, std::vector<std::string>(known.begin(), known.end()));
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << key << "' in " << dict.name()
                << " (did you mean '" << nearest.c_str() << "'?)" << nl
                << "    valid:";
            for (const char* k : known)
            {
                FatalIOError << ' ' << k;
            }
            if (anyCoeffs)
            {
                FatalIOError << " and <model>Coeffs dictionaries";
            }
            FatalIOError << nl << exit(FatalIOError);
        }
    }
}


namespace
{

using namespace Foam;

granularCore::species readSpecies(const dictionary& speciesDict, const word& name)
{
    const dictionary& d = speciesDict.subDict(name);
    checkKeys(d, {"d", "rho"});
    return granularCore::species
    {
        d.getCheck<scalar>("d", scalarMinMax::ge(VSMALL)),
        d.getCheck<scalar>("rho", scalarMinMax::ge(VSMALL))
    };
}

granularCore::muILaw readLaw(const dictionary& muIDict, const word& name)
{
    const dictionary& d = muIDict.subDict(name);
    checkKeys(d, {"mu1", "mu2", "I0"});
    return granularCore::muILaw
    {
        d.getCheck<scalar>("mu1", scalarMinMax::ge(0)),
        d.get<scalar>("mu2"),
        d.getCheck<scalar>("I0", scalarMinMax::ge(VSMALL))
    };
}

//- constant/granularProperties registered in a mesh database: the file's
//  dictionary and its parse, re-parsed when the file changes
class registeredGranularProperties
:
    public IOdictionary,
    public granularProperties
{
public:

    TypeName("registeredGranularProperties");

    explicit registeredGranularProperties(const objectRegistry& db)
    :
        IOdictionary
        (
            IOobject
            (
                "granularProperties",
                db.time().constant(),
                db,
                IOobject::MUST_READ_IF_MODIFIED,
                IOobject::NO_WRITE
            )
        ),
        granularProperties(static_cast<const dictionary&>(*this))
    {}

    //- Re-read the file (runTimeModifiable) and parse it again
    virtual bool read()
    {
        if (regIOobject::read())
        {
            granularProperties::read(*this);
            return true;
        }
        return false;
    }
};

defineTypeNameAndDebug(registeredGranularProperties, 0);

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
    revision_(0),
    rheology_("none"),
    mixture_(mixtureType::oneSpecies),
    segregation_("none"),
    oneSpeciesName_("rock"),
    phi_(0.6),
    nuMax_(1e3),
    viscosityAlpha_(1),
    faceRheology_(false),
    pName_("p"),
    alphaName_("alpha.granular"),
    CiName_("Ci"),
    GName_("G")
{
    read(dict);
}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * //

const Foam::granularProperties& Foam::granularProperties::New
(
    const objectRegistry& db
)
{
    const word name("granularProperties");
    if (!db.foundObject<registeredGranularProperties>(name))
    {
        if (db.foundObject<regIOobject>(name))
        {
            FatalErrorInFunction
                << "An object called " << name << " of another type is"
                << " already registered in " << db.name() << nl
                << exit(FatalError);
        }
        registeredGranularProperties* ptr = new registeredGranularProperties(db);
        ptr->IOdictionary::store();
    }
    return db.lookupObject<registeredGranularProperties>(name);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularProperties::read(const dictionary& dict)
{
    checkKeys
    (
        dict,
        {
            "rheology", "mixture", "segregation", "phi", "species", "muI",
            "regularisation", "faceViscosity", "viscosityAlpha", "fields"
        },
        true
    );
    checkKeys(dict.subOrEmptyDict("species"), {"rock", "ice"});
    checkKeys(dict.subOrEmptyDict("muI"), {"rockRock", "iceIce", "rockIce"});
    checkKeys
    (
        dict.subOrEmptyDict("regularisation"),
        {"pMin", "gammaDotMin", "muEpsilon", "nuMax"}
    );
    checkKeys(dict.subOrEmptyDict("fields"), {"p", "alpha", "Ci", "G"});
    checkKeys(dict.subOrEmptyDict("oneSpeciesCoeffs"), {"species"});
    dict_ = dict;
    ++revision_;
    // Which rheology models exist is the run-time selection table's
    // business (granularRheologyModel::New); here only the name
    rheology_ = dict.get<word>("rheology");
    mixture_ = mixtureTypeNames.get("mixture", dict);
    segregation_ = dict.getOrDefault<word>("segregation", "none");
    phi_ = dict.getCheckOrDefault<scalar>
    (
        "phi", 0.6, scalarMinMax(VSMALL, 1)
    );

    const dictionary& speciesDict = dict.subDict("species");
    const dictionary& muIDict = dict.subDict("muI");

    if (isMixture())
    {
        const granularCore::species rock = readSpecies(speciesDict, "rock");
        const granularCore::species ice = readSpecies(speciesDict, "ice");
        const granularCore::muILaw rr = readLaw(muIDict, "rockRock");
        const granularCore::muILaw ii = readLaw(muIDict, "iceIce");
        const bool cw = mixture_ == mixtureType::concentrationWeighted;

        // concentrationWeighted does not use the rock-ice law: optional
        // there (then the ice-ice law stands in, unused)
        const granularCore::muILaw ri =
            cw && !muIDict.isDict("rockIce") ? ii : readLaw(muIDict, "rockIce");

        mixtureRheology_ = checkedInput(dict, [&]
        {
            return std::make_unique<granularCore::mixtureRheology>
            (
                rock, ice, rr, ii, ri
            );
        });
        if (cw)
        {
            mixtureRheology_->setWeights
            (
                granularCore::mixtureRheology::weighting::concentration
            );
        }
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

    if (segregation_ != "none" && !isMixture())
    {
        FatalIOErrorInFunction(dict)
            << "Invalid entry segregation " << segregation_ << " in "
            << dict.name() << nl
            << "    segregation needs a two-species mixture (contactProbability"
            << " or concentrationWeighted; a one-species scene has nothing"
            << " to segregate)" << nl
            << exit(FatalIOError);
    }

    // Regularisation and the viscosity cap (all optional)
    const dictionary& regDict = dict.subOrEmptyDict("regularisation");
    const auto positive = scalarMinMax::ge(VSMALL);
    regularisation_ = granularCore::regularisation();
    regularisation_.pMin =
        regDict.getCheckOrDefault<scalar>("pMin", 1, positive);
    regularisation_.gammaDotMin =
        regDict.getCheckOrDefault<scalar>("gammaDotMin", 1e-6, positive);
    regularisation_.muEpsilon =
        regDict.getCheckOrDefault<scalar>("muEpsilon", 1e-3, positive);
    nuMax_ = regDict.getCheckOrDefault<scalar>("nuMax", 1e3, positive);

    // The mixture's viscosity in interface cells (optional): interFoam
    // weighs the granular viscosity by alpha, so the yield stress of a
    // half-filled surface or front cell is halved and a deposit, whose
    // thin parts are all interface cells, creeps on;
    // min(alpha/viscosityAlpha, 1) gives cells above viscosityAlpha the
    // full granular viscosity
    viscosityAlpha_ = dict.getCheckOrDefault<scalar>
    (
        "viscosityAlpha", 1, scalarMinMax(VSMALL, 1)
    );

    // muEpsilon must leave a flowing range mu1 < mu < mu2 - muEpsilon for
    // every law (the mixture's coefficients are convex combinations)
    {
        const granularCore::mixtureRheology& m = *mixtureRheology_;
        scalar gap = GREAT;
        for (const granularCore::muILaw* law : {&m.rockRock(), &m.iceIce(), &m.rockIce()})
        {
            gap = min(gap, law->mu2 - law->mu1);
        }
        if (regularisation_.muEpsilon >= gap)
        {
            FatalIOErrorInFunction(regDict)
                << "Invalid entry regularisation.muEpsilon "
                << regularisation_.muEpsilon << " in " << dict.name() << nl
                << "    must be smaller than mu2 - mu1 = " << gap
                << " of every contact law" << nl
                << exit(FatalIOError);
        }
    }

    // Face viscosity of the solver (optional): interpolated from the cells
    // (fvSchemes interpolate(nu1)) or faceRheology, the local law at the
    // faces with the face strain rate (localMuI::faceViscosity)
    {
        const word fv = dict.getOrDefault<word>("faceViscosity", "interpolated");
        if (fv != "interpolated" && fv != "faceRheology")
        {
            FatalIOErrorInFunction(dict)
                << "Invalid entry faceViscosity " << fv << " in "
                << dict.name() << nl
                << "    valid: interpolated, faceRheology" << nl
                << exit(FatalIOError);
        }
        faceRheology_ = fv == "faceRheology";
    }

    // Field names (all optional)
    const dictionary& fieldsDict = dict.subOrEmptyDict("fields");
    pName_ = fieldsDict.getOrDefault<word>("p", "p");
    alphaName_ = fieldsDict.getOrDefault<word>("alpha", "alpha.granular");
    CiName_ = fieldsDict.getOrDefault<word>("Ci", "Ci");
    GName_ = fieldsDict.getOrDefault<word>("G", "G");
}


void Foam::granularProperties::writeSummary(Ostream& os) const
{
    os  << "Granular effects:" << nl
        << "    rheology    " << rheology_;
    const dictionary coeffs(coeffsDict(rheology_));
    if (coeffs.size())
    {
        os  << " (" << rheology_ << "Coeffs:";
        for (const entry& e : coeffs)
        {
            os  << ' ' << e.keyword();
            if (e.isStream())
            {
                for (const token& t : e.stream())
                {
                    os  << ' ' << t;
                }
            }
        }
        os  << ")";
    }
    os  << nl;
    os  << "    mixture     " << mixtureTypeNames[mixture_];
    if (mixture_ == mixtureType::concentrationWeighted)
    {
        os  << " (one law, coefficients C_i law_ii + C_r law_rr; R = d_r/d_i = "
            << mixtureRheology_->sizeRatio() << ")";
    }
    else if (isMixture())
    {
        os  << " (contact probabilities, Eqs. 2-5; R = d_r/d_i = "
            << mixtureRheology_->sizeRatio() << ")";
    }
    else
    {
        os  << " (" << oneSpeciesName_ << ")";
    }
    os  << nl
        << "    segregation " << segregation_;
    if (segregation_ == "none")
    {
        os  << " (C_i advected with the granular phase only)";
    }
    os  << nl
        << "    fields      " << pName_ << ", " << alphaName_;
    if (isMixture())
    {
        os  << ", " << CiName_;
    }
    os  << nl
        << "    regularisation pMin " << regularisation_.pMin
        << " Pa, gammaDotMin " << regularisation_.gammaDotMin
        << " 1/s, muEpsilon " << regularisation_.muEpsilon
        << ", nuMax " << nuMax_ << " m2/s" << nl
        << "    faceViscosity "
        << (faceRheology_ ? "faceRheology (mu(I) at the faces)" : "interpolated")
        << nl;
    if (viscosityAlpha_ < 1)
    {
        os  << "    viscosityAlpha " << viscosityAlpha_
            << " (full granular viscosity where alpha >= " << viscosityAlpha_
            << ")" << nl;
    }
}
