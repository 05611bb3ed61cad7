/*---------------------------------------------------------------------------*\
  rockIceFoam: segregation

Class
    Foam::segregationModel

Description
    Abstract base of the segregation models: the flux term of the ice
    concentration equation that rockIceFoam solves for the granular phase,

        d(alpha C_i)/dt + div(alphaPhi C_i) + div(F_seg) = 0,

    where alphaPhi is the granular phase's volumetric face flux (from the
    VoF equation) and F_seg the ice volume flux relative to the granular
    bulk that the model adds (size, density or friction driven, e.g. Gray &
    Ancey 2015, Tunuguntla et al. 2014, Duan et al. 2021). Rock moves by
    -F_seg, so the granular phase fraction is not changed by segregation.

    Run-time selected by the entry segregation of constant/granularProperties
    (coefficients in <segregation>Coeffs); only read for mixture
    contactProbability. A new model is a new class derived from this one
    (addToRunTimeSelectionTable) built into libsegregation or any library
    loaded through controlDict libs: the solver does not change. A model
    finds what it needs (U, p, gammaDot, G, ...) in the mesh's registry.

    Interface:
      - active(): false means the solver adds no term (model none);
      - flux(): F_seg, the ice volume flux through the faces [m3/s],
        added to the advective flux alphaPhi C_i,f of the (explicit,
        conservative) alpha C_i update; a model keeps its own time-step
        limit (e.g. a diffusive part) within the solver's Courant limit;
      - correct(): called once per time step before the C_i update.

SourceFiles
    segregationModel.C
    segregationModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef segregationModel_H
#define segregationModel_H

#include "volFields.H"
#include "surfaceFields.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class segregationModel
{
protected:

    //- The model's coefficients (<name>Coeffs)
    dictionary coeffs_;

    //- The granular phase's fraction and the ice concentration
    const volScalarField& alpha_;
    const volScalarField& Ci_;

public:

    //- Runtime type information
    TypeName("segregationModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        segregationModel,
        dictionary,
        (
            const dictionary& coeffs,
            const volScalarField& alpha,
            const volScalarField& Ci
        ),
        (coeffs, alpha, Ci)
    );


    segregationModel
    (
        const dictionary& coeffs,
        const volScalarField& alpha,
        const volScalarField& Ci
    );

    //- Select the model called modelType
    static autoPtr<segregationModel> New
    (
        const word& modelType,
        const dictionary& coeffs,
        const volScalarField& alpha,
        const volScalarField& Ci
    );

    virtual ~segregationModel() = default;


    //- Whether the model adds a term to the C_i equation
    virtual bool active() const = 0;

    //- Update the model's state (once per time step)
    virtual void correct()
    {}

    //- The segregation flux F_seg of ice volume through the faces [m3/s]
    //  (only called when active())
    virtual tmp<surfaceScalarField> flux() const = 0;

    //- Re-read the coefficients
    virtual bool read(const dictionary& coeffs);
};

} // End namespace Foam

#endif
