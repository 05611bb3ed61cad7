/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::muILaw

Description
    The single-contact-type inertial rheology mu(I) of Jop, Forterre and
    Pouliquen (2006), Eq. 1 of Cui et al. (rock-ice mixtures):

        mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I)

    and its inverse on the flowing branch mu1 < mu < mu2:

        I(mu) = I0 (mu - mu1)/(mu2 - mu)

    The coefficients of the paper's Table 1 are provided as named sets.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_muILaw_H
#define granularCore_muILaw_H

#include <string>

namespace granularCore
{

struct muILaw
{
    //- Static (yield) friction coefficient
    double mu1 = 0;

    //- Limiting friction coefficient at large I
    double mu2 = 0;

    //- Inertial number scale
    double I0 = 0;


    //- Throw inputError naming "<name>.mu1" etc. unless
    //  0 <= mu1 < mu2 and I0 > 0 (all finite)
    void validate(const std::string& name) const;

    //- Eq. 1; I >= 0. mu(0) = mu1.
    double mu(double I) const;

    //- Inverse of Eq. 1: 0 for mu <= mu1, +inf for mu >= mu2
    double inertialNumber(double mu) const;
};


//- Weighted sum of three laws (Eq. 2): w1 a + w2 b + w3 c, coefficient-wise
muILaw weightedSum
(
    double w1, const muILaw& a,
    double w2, const muILaw& b,
    double w3, const muILaw& c
);


//- Table 1 of Cui et al.: best-fit mu(I) coefficients of single-phase flows
//  for a contact friction muCon in {0.01, 0.05, 0.1, 0.6}.
//  flowType is "gravityDriven" or "planarShear".
//  Throws inputError for any other combination.
muILaw table1(const std::string& flowType, double muCon);

} // End namespace granularCore

#endif
