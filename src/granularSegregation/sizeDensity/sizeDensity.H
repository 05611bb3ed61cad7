/*---------------------------------------------------------------------------*\
  rockIceFoam: granularSegregation

Class
    Foam::segregationModels::sizeDensity

Description
    Size-and-density segregation of the ice concentration with shear-
    induced diffusion: the closures of granularCore::segregationClosure
    (see segregationVelocity.H for every closure, its source and the status
    of its coefficients):

        F_seg = alpha m C_i (1 - C_i) S(C_i) e_up - alpha D grad(C_i),
        D = A m dbar^2,

    m the closure's mobility: gammaDot (mobility shearRate, the default) or
    gammaDot + beta sqrt(gammaDot sqrt(P/rho)/dbar) (mobility fluctuation,
    with the pressure field p [Pa]: the entry p, default granularProperties
    fields.p), evaluated per cell, the face value the mean of the two
    cells'. densityFriction contactRatio takes the ratio of the mu1 of the
    light species' own law to the mu1 of the rockIce law from muI of
    constant/granularProperties. Every closure entry is read by
    readSegregationClosure (segregationClosureDict.H), which rejects an
    unknown entry of sizeDensityCoeffs naming the nearest valid key.

    e_up the unit vector against gravity: the registry's g, which in
    rockIceFoam's periodic inclined layers is the slope-normal part (the
    periodic part is moved into a body force), so e_up is the layer normal;
    or the entry direction; or, with directionField NAME, a cell field (a
    volVectorField NAME read from the start time folder, each cell's vector
    normalised, the face value the normalised mean of the two cells'): the
    local bed normal where the bed is not plane (a chute with a run-out),
    since gravity-driven segregation acts across the shear layer (the
    slope-normal direction of Gray & Thornton 2005 and of the linear models
    of Fan et al. 2014), which a single vector cannot give on both a chute
    and its run-out. gammaDot = sqrt(2) |symm(grad U)|.

    Discretisation (as in granularCore::segregatingColumn): on each face
    between cells a and b, with q = alpha_f gammaDot_f S(C_f) (e_up . S_f),
    the flux is q C_up (1 - C_down) (up/down in the direction of q: the
    moving species leaves a cell only where it is present and enters one
    only where there is room), minus alpha_f D_f snGrad(C_i) |S_f|. alpha_f
    is the smaller of the two cells' granular fractions, so nothing
    segregates into air; there is no segregation flux through non-coupled
    boundaries. scheme vanLeer (default upwind) replaces C_up and C_down
    by limited linear reconstructions at the face from their own cells
    (MUSCL, van Leer limiter, as segregatingColumn's scheme vanLeer; on a
    general mesh the backward difference comes from the cell gradient,
    2 d.grad(C_i) - (C_N - C_P), as in OpenFOAM's TVD limitedSchemes): second
    order where C_i is smooth, first order next to walls, the face values
    between the two cell values; the explicit Courant limit is halved
    (forward-Euler MUSCL). flux() returns this face flux, computed once per step by
    correct() (explicit; correct() warns when the time step exceeds its
    Courant / diffusion limits).

    Species diameters and densities come from species { rock {d; rho;}
    ice {d; rho;} } of constant/granularProperties.

Usage
    \verbatim
    // constant/granularProperties
    segregation sizeDensity;
    sizeDensityCoeffs
    {
        CS      0.26;     // size coefficient
        CD      0.081;    // density coefficient
        A       0.042;    // diffusion
        kappa   0;        // concentration asymmetry of the size flux
        kappaRho 0;       // concentration dependence of the density term
        scheme  upwind;   // or vanLeer: the explicit flux() (see above)
        frictionFactor 1; // size term scaling by contact friction
        mobility shearRate;     // or fluctuation (then beta; pressure p)
        densityFriction none;   // or contactRatio (then nRho; muI laws)
        // direction (0 0 1);  // default: -g/|g|
        // directionField n;   // or a cell field 0/n (e.g. the bed normal)
        // U       U;
    }
    // system/controlDict
    libs ("libgranularSegregation.so");
    \endverbatim

SourceFiles
    sizeDensity.C

\*---------------------------------------------------------------------------*/

#ifndef segregationModels_sizeDensity_H
#define segregationModels_sizeDensity_H

#include "segregationModel.H"
#include "segregationVelocity.H"
#include "fvMatrices.H"

namespace Foam
{
namespace segregationModels
{

class sizeDensity
:
    public segregationModel
{
    granularCore::segregationClosure closure_;
    granularCore::species rock_, ice_;
    word UName_;

    //- Pressure field [Pa] of mobility fluctuation
    word pName_;

    //- scheme vanLeer (else upwind) for the explicit flux()
    bool vanLeer_;

    //- Unit vector of the segregation (up)
    vector up_;

    //- Or a cell field of it (directionField), normalised; null if unused
    autoPtr<volVectorField> upField_;

    //- Face velocity flux of the segregation q (without C (1 - C)) and the
    //  face diffusivity alpha_f D_f, updated by correct()
    mutable surfaceScalarField phiQ_;
    mutable surfaceScalarField alphaD_;

    //- F_seg of the current step, computed by correct() from the C_i of
    //  that moment, so that every flux() call of a step (the C_i equation
    //  and the mass flux) returns the same face flux
    surfaceScalarField F_;

    //- Compute F_ from phiQ_, alphaD_ and the current C_i (upwind or
    //  vanLeer face values)
    void updateFlux();

    void readCoeffs(const dictionary& coeffs);

public:

    TypeName("sizeDensity");

    sizeDensity
    (
        const dictionary& coeffs,
        const volScalarField& alpha,
        const volScalarField& Ci
    );

    virtual ~sizeDensity() = default;

    virtual bool active() const
    {
        return true;
    }

    virtual void correct();

    //- F_seg through the faces [m3/s], explicit: q C_up (1 - C_down)
    //  - alpha_f D_f snGrad(C_i) |S_f| with the C_i of the last correct()
    //  (the face-flux interface of the C_i equation). Stable for a time step below
    //  dz/(2 max|q/|S_f||) and dz^2/(2 max D); correct() warns when the
    //  current step exceeds them.
    virtual tmp<surfaceScalarField> flux() const;

    virtual bool read(const dictionary& coeffs);

    //- The closure (for tests and reports)
    const granularCore::segregationClosure& closure() const noexcept
    {
        return closure_;
    }
};

} // End namespace segregationModels
} // End namespace Foam

#endif
