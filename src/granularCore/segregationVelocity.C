#include "segregationVelocity.H"
#include "inputError.H"

#include <cmath>

namespace granularCore
{

void segregationClosure::validate(const std::string& prefix) const
{
    auto nonNegative = [&](const char* key, double v)
    {
        requireFinite(prefix + "." + key, v);
        if (v < 0)
        {
            throw inputError(prefix + "." + key, "must be >= 0");
        }
    };
    nonNegative("CS", CS);
    nonNegative("CD", CD);
    nonNegative("A", A);
    requireFinite(prefix + ".kappa", kappa);
    if (!(std::abs(kappa) < 1))
    {
        throw inputError
        (
            prefix + ".kappa",
            "must satisfy |kappa| < 1 (the size flux keeps its sign)"
        );
    }
    requireFinite(prefix + ".kappaRho", kappaRho);
    if (!(std::abs(kappaRho) < 1))
    {
        throw inputError
        (
            prefix + ".kappaRho",
            "must satisfy |kappaRho| < 1 (the density flux keeps its sign)"
        );
    }
    requireInRange(prefix + ".frictionFactor", frictionFactor, 0, 1);
    nonNegative("beta", beta);
    nonNegative("nRho", nRho);
    requirePositive(prefix + ".frictionRatio", frictionRatio);
}


double segregationClosure::contactFrictionRatio(const mixtureRheology& m)
{
    const bool iceLight = m.ice().rho <= m.rock().rho;
    const double own = iceLight ? m.iceIce().mu1 : m.rockRock().mu1;
    const double cross = m.rockIce().mu1;
    return cross > 0 && own > 0 ? own/cross : 1;
}


double segregationClosure::length
(
    const species& rock,
    const species& ice,
    double Ci
) const
{
    const double Cr = 1 - Ci;
    const double dbar = Ci*ice.d + Cr*rock.d;

    // Density: the lighter species rises; its concentration dependence
    // (1 + kappaRho (C_light - C_heavy)), C_light = C_i when ice is lighter
    const double lnRho = std::log(rock.rho/ice.rho);    // > 0: ice light
    const double Clight = lnRho >= 0 ? Ci : Cr;
    double Srho = CD*dbar*lnRho*(1 + kappaRho*(Clight - (1 - Clight)));
    if
    (
        densityFriction == densityFrictionModel::contactRatio
     && frictionRatio != 1
    )
    {
        Srho *= std::pow(frictionRatio, nRho);
    }

    // Size: the larger species rises; sigma = sign of ln(d_i/d_r)
    const double lnR = std::log(ice.d/rock.d);     // > 0: ice large
    if (lnR == 0)
    {
        return Srho;
    }
    const bool iceLarge = lnR > 0;
    const double dS = iceLarge ? rock.d : ice.d;
    const double CL = iceLarge ? Ci : Cr;
    const double CS_ = 1 - CL;
    const double Sd = frictionFactor*CS*dS*std::abs(lnR);
    const double sigma = iceLarge ? 1 : -1;

    return Srho + sigma*Sd*(1 + kappa*(CL - CS_));
}

} // End namespace granularCore
