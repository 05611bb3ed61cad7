#include "granularViscosity.H"
#include "inputError.H"

#include <cmath>
#include <limits>

namespace granularCore
{

void regularisation::validate(const std::string& name) const
{
    requirePositive(name + ".pMin", pMin);
    requirePositive(name + ".gammaDotMin", gammaDotMin);
    requirePositive(name + ".muEpsilon", muEpsilon);
}


double inertialNumber(double gammaDot, double P, double rho, double d)
{
    return gammaDot*d*std::sqrt(rho/P);
}


double localViscosity
(
    double gammaDot,
    double P,
    double rho,
    double d,
    const muILaw& law,
    const regularisation& reg
)
{
    const double Pr = reg.pressure(P);
    const double gr = reg.shearRate(gammaDot);
    return law.mu(inertialNumber(gr, Pr, rho, d))*Pr/gr;
}


double fluidityViscosity(double P, double G)
{
    // +inf (without an overflow) for G = 0 and for G so small that P/G
    // would overflow
    if (!(G > 0) || G < 1e-300*P)
    {
        return std::numeric_limits<double>::infinity();
    }
    return P/G;
}


double stressRatio(double eta, double gammaDot, double P)
{
    return eta*gammaDot/P;
}


double localFluidityMuDerivative
(
    double mu,
    double P,
    double rho,
    double d,
    const muILaw& law
)
{
    if (mu <= law.mu1)
    {
        return 0;
    }
    if (mu >= law.mu2)
    {
        return std::numeric_limits<double>::infinity();
    }
    const double Ppos = P > 0 ? P : 0;
    const double K = law.I0*std::sqrt(Ppos/rho)/d;
    const double a = law.mu2 - mu;
    const double Gloc = K*(mu - law.mu1)/(mu*a);
    return K/a - Gloc + K*(mu - law.mu1)/(a*a);
}

} // End namespace granularCore
