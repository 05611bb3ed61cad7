/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Description
    Limited linear reconstruction of a cell value at a face (MUSCL with the
    van Leer limiter; van Leer 1979, J. Comput. Phys. 32, 101):

        C_f = C_P + phi(r) dBack/2,   r = dFwd/dBack,
        phi(r) = (r + |r|)/(1 + |r|)  (= 2r/(1 + r) for r > 0, else 0),

    dFwd = C_N - C_P the difference across the face and dBack = C_P - C_U
    the difference on the far side of P (the upwind cell U). C_f lies
    between C_P and C_N. The one implementation of the segregation flux's
    vanLeer scheme in granularCore::segregatingColumn and in the sizeDensity
    model of rockIceFoam.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_vanLeerLimiter_H
#define granularCore_vanLeerLimiter_H

namespace granularCore
{

//- Face value from cell value CP with the backward and forward differences
//  dBack = C_P - C_U and dFwd = C_N - C_P: CP where they differ in sign or
//  one vanishes (an extremum: first order), else CP + r/(1 + r) dBack
inline double vanLeerFace(double CP, double dBack, double dFwd)
{
    if (dBack*dFwd <= 0)
    {
        return CP;
    }
    const double r = dFwd/dBack;
    return CP + 0.5*(2*r/(1 + r))*dBack;
}

} // End namespace granularCore

#endif
