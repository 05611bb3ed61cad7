#include "contactProbability.H"

namespace granularCore
{

contactProbability contactProbability::compute
(
    double Ci,
    double dRock,
    double dIce
)
{
    // Eq. 4 with Eq. 5 substituted: p_k proportional to n_k d_k, and
    // n_k proportional to C_k/d_k^3
    const double wr = (1 - Ci)/(dRock*dRock);
    const double wi = Ci/(dIce*dIce);

    contactProbability p;
    p.pi = wi/(wr + wi);
    p.pr = 1 - p.pi;
    p.pii = p.pi*p.pi;
    p.prr = p.pr*p.pr;
    p.pri = 1 - p.pii - p.prr;   // = 2 p_r p_i (Eq. 3)
    return p;
}

} // End namespace granularCore
