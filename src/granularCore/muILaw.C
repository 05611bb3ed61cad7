#include "muILaw.H"
#include "inputError.H"

#include <cmath>
#include <limits>

namespace granularCore
{

void muILaw::validate(const std::string& name) const
{
    requireFinite(name + ".mu1", mu1);
    requireFinite(name + ".mu2", mu2);
    if (mu1 < 0)
    {
        throw inputError(name + ".mu1", "must be >= 0, got " + std::to_string(mu1));
    }
    if (!(mu1 < mu2))
    {
        throw inputError
        (
            name + ".mu2",
            "must be greater than mu1 (mu1 = " + std::to_string(mu1)
          + ", mu2 = " + std::to_string(mu2) + ")"
        );
    }
    requirePositive(name + ".I0", I0);
}


double muILaw::mu(double I) const
{
    // Written as mu1 + (mu2 - mu1) I/(I + I0): finite at I = 0 (Eq. 1)
    return mu1 + (mu2 - mu1)*I/(I + I0);
}


double muILaw::inertialNumber(double mu) const
{
    if (mu <= mu1)
    {
        return 0;
    }
    if (mu >= mu2)
    {
        return std::numeric_limits<double>::infinity();
    }
    return I0*(mu - mu1)/(mu2 - mu);
}


muILaw weightedSum
(
    double w1, const muILaw& a,
    double w2, const muILaw& b,
    double w3, const muILaw& c
)
{
    return muILaw
    {
        w1*a.mu1 + w2*b.mu1 + w3*c.mu1,
        w1*a.mu2 + w2*b.mu2 + w3*c.mu2,
        w1*a.I0  + w2*b.I0  + w3*c.I0
    };
}


muILaw table1(const std::string& flowType, double muCon)
{
    struct row { double muCon; muILaw law; };

    // Cui et al., Table 1 (gravity-driven and planar-shear single-phase fits)
    static const row gravity[] =
    {
        {0.01, {0.144, 0.44,  0.147}},
        {0.05, {0.21,  0.548, 0.289}},
        {0.1,  {0.245, 0.60,  0.3}},
        {0.6,  {0.38,  0.74,  0.412}}
    };
    static const row shear[] =
    {
        {0.01, {0.16,  0.478, 0.127}},
        {0.05, {0.21,  0.548, 0.289}},
        {0.1,  {0.261, 0.672, 0.412}},
        {0.6,  {0.38,  0.74,  0.427}}
    };

    const row* rows = nullptr;
    if (flowType == "gravityDriven")
    {
        rows = gravity;
    }
    else if (flowType == "planarShear")
    {
        rows = shear;
    }
    else
    {
        throw inputError
        (
            "flowType",
            "unknown Table 1 flow type '" + flowType
          + "' (valid: gravityDriven, planarShear)"
        );
    }

    for (int i = 0; i < 4; ++i)
    {
        if (std::abs(rows[i].muCon - muCon) < 1e-12)
        {
            return rows[i].law;
        }
    }
    throw inputError
    (
        "muCon",
        "Table 1 has no row for contact friction " + std::to_string(muCon)
      + " (valid: 0.01, 0.05, 0.1, 0.6)"
    );
}

} // End namespace granularCore
