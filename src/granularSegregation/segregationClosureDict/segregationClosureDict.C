#include "segregationClosureDict.H"
#include "granularProperties.H"
#include "inputError.H"
#include "error.H"

#include <algorithm>
#include <sstream>

const Foam::wordList& Foam::segregationClosureKeys()
{
    static const wordList keys
    ({
        "CS", "CD", "A", "kappa", "kappaRho", "frictionFactor",
        "mobility", "beta", "densityFriction", "nRho"
    });
    return keys;
}


void Foam::checkSegregationKeys(const dictionary& dict, const wordList& keys)
{
    for (const entry& e : dict)
    {
        const word& k = e.keyword();
        if (keys.found(k))
        {
            continue;
        }
        const std::string nearest =
            nearestKey(k, std::vector<std::string>(keys.begin(), keys.end()));
        FatalIOErrorInFunction(dict)
            << "Unknown entry " << k << " in " << dict.name()
            << " (nearest valid key: " << nearest.c_str() << "; valid: "
            << keys << ")" << nl << exit(FatalIOError);
    }
}


granularCore::segregationClosure Foam::readSegregationClosure
(
    const dictionary& dict,
    const granularCore::segregationClosure& c0,
    const wordList& otherKeys
)
{
    wordList keys(segregationClosureKeys());
    keys.append(otherKeys);
    checkSegregationKeys(dict, keys);

    granularCore::segregationClosure c(c0);
    auto scalarEntry = [&](const char* key, double& v)
    {
        if (dict.found(key))
        {
            v = dict.get<scalar>(key);
        }
    };
    scalarEntry("CS", c.CS);
    scalarEntry("CD", c.CD);
    scalarEntry("A", c.A);
    scalarEntry("kappa", c.kappa);
    scalarEntry("kappaRho", c.kappaRho);
    scalarEntry("frictionFactor", c.frictionFactor);
    scalarEntry("beta", c.beta);
    scalarEntry("nRho", c.nRho);

    using closure = granularCore::segregationClosure;
    if (dict.found("mobility"))
    {
        const word m(dict.get<word>("mobility"));
        if (m == "shearRate")
        {
            c.mobility = closure::mobilityModel::shearRate;
        }
        else if (m == "fluctuation")
        {
            c.mobility = closure::mobilityModel::fluctuation;
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Bad segregation coefficient mobility in " << dict.name()
                << ": unknown " << m << " (valid: shearRate fluctuation)"
                << nl << exit(FatalIOError);
        }
    }
    if (dict.found("densityFriction"))
    {
        const word m(dict.get<word>("densityFriction"));
        if (m == "none")
        {
            c.densityFriction = closure::densityFrictionModel::none;
        }
        else if (m == "contactRatio")
        {
            c.densityFriction = closure::densityFrictionModel::contactRatio;
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Bad segregation coefficient densityFriction in "
                << dict.name() << ": unknown " << m
                << " (valid: none contactRatio)" << nl << exit(FatalIOError);
        }
    }

    try
    {
        c.validate("");
    }
    catch (const granularCore::inputError& e)
    {
        FatalIOErrorInFunction(dict)
            << "Bad segregation coefficient " << e.key().substr(1).c_str()
            << " in " << dict.name() << ": " << e.what() << nl
            << exit(FatalIOError);
    }
    return c;
}


std::string Foam::segregationClosureSummary
(
    const granularCore::segregationClosure& c
)
{
    using closure = granularCore::segregationClosure;
    std::ostringstream os;
    os << "CS " << c.CS << ", CD " << c.CD << ", A " << c.A << ", kappa "
       << c.kappa << ", kappaRho " << c.kappaRho << ", frictionFactor "
       << c.frictionFactor << ", mobility "
       << (c.mobility == closure::mobilityModel::fluctuation
           ? "fluctuation" : "shearRate");
    if (c.mobility == closure::mobilityModel::fluctuation)
    {
        os << " (beta " << c.beta << ")";
    }
    os << ", densityFriction "
       << (c.densityFriction == closure::densityFrictionModel::contactRatio
           ? "contactRatio" : "none");
    if (c.densityFriction == closure::densityFrictionModel::contactRatio)
    {
        os << " (nRho " << c.nRho << ")";
    }
    return os.str();
}
