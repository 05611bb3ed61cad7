/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::contactProbability

Description
    Probabilities of rock-rock, ice-ice and rock-ice contacts in a bidisperse
    mixture, Eqs. 3-5 of Cui et al. after Jiang et al. (2023):

        n_L/n_S = (C_L/C_S)(d_S/d_L)^3          (number ratio from volume
                                                  fractions; Eq. 5)
        p_L = n_L d_L/(n_L d_L + n_S d_S)        (Eq. 4)
        p_ii = p_i^2, p_rr = p_r^2, p_ri = 1 - p_ii - p_rr   (Eq. 3)

    Substituting Eq. 5 into Eq. 4 gives p_k = (C_k/d_k^2)/sum_j(C_j/d_j^2),
    which is symmetric in the two species, so the size ordering (rock large
    for R = d_r/d_i >= 1, ice large otherwise) needs no branch, and it stays
    finite at the concentration edges C_i = 0 and 1 where C_S = 0 would make
    Eq. 5 divide by zero.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_contactProbability_H
#define granularCore_contactProbability_H

namespace granularCore
{

struct contactProbability
{
    //- Probability of finding rock / ice at a particle surface (Eq. 4)
    double pr = 0, pi = 0;

    //- Contact-type probabilities (Eq. 3)
    double prr = 0, pii = 0, pri = 0;

    //- Eqs. 3-5 for ice volume fraction Ci of the solids and diameters
    //  dRock, dIce. Inputs are not validated here (hot path): callers
    //  validate once (see mixtureRheology).
    static contactProbability compute(double Ci, double dRock, double dIce);
};

} // End namespace granularCore

#endif
