/*---------------------------------------------------------------------------*\
  rockIceFoam: segregation

Class
    Foam::segregationModels::none

Description
    No segregation: F_seg = 0, C_i is only advected with the granular
    phase. active() is false, so the solver adds no term and allocates
    nothing for it.

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef segregationModels_none_H
#define segregationModels_none_H

#include "segregationModel.H"

namespace Foam
{
namespace segregationModels
{

class none
:
    public segregationModel
{
public:

    //- Runtime type information
    TypeName("none");

    none
    (
        const dictionary& coeffs,
        const volScalarField& alpha,
        const volScalarField& Ci
    );

    virtual ~none() = default;

    virtual bool active() const
    {
        return false;
    }

    //- FatalError: never called for an inactive model
    virtual tmp<surfaceScalarField> flux() const;
};

} // End namespace segregationModels
} // End namespace Foam

#endif
