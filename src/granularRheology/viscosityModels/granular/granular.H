/*---------------------------------------------------------------------------*\
  rockIceFoam: granularRheology

Class
    Foam::viscosityModels::granular

Description
    Viscosity model of a granular phase (transportModel granular): the
    v1912 viscosityModel interface, so that a two-phase mixture (interFoam,
    rockIceFoam) selects it for its granular phase in
    constant/transportProperties:

    \verbatim
    phases (granular air);
    granular
    {
        transportModel  granular;
        rho             1500;     // bulk density phi rho_grain: must equal
                                  // phi rho of the species (one species)
                                  // or of rock (mixture)
    }
    \endverbatim

    Everything else (which rheology, the mixture, coefficients,
    regularisation, viscosity cap, field names) comes from the scene's one
    description, constant/granularProperties (Foam::granularProperties),
    whose entry rheology selects the granularRheologyModel (local: Eq. 1
    with Eq. 2 coefficients; nonLocal: Eqs. 6-9). Conventions (strain rate
    sqrt(2)|symm(grad U)| = du/dz in simple shear, P = max(p, 0) from the
    solver's p): granularRheologyModel.H.

    The scene's description is the mesh database's one granularProperties
    object (granularProperties::New), re-parsed when its file changes;
    correct() then has the rheology model re-read its <type>Coeffs, or
    builds the newly selected model when the entry rheology changed.
    read() re-reads the phase entry rho.

    Loaded into any incompressible solver with a transportModel, e.g.
    Debian's interFoam: libs ("libgranularRheology.so"); in controlDict.

SourceFiles
    granular.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_granular_H
#define viscosityModels_granular_H

#include "viscosityModel.H"
#include "granularProperties.H"
#include "granularRheologyModel.H"
#include "volFields.H"
#include "IOdictionary.H"

namespace Foam
{

namespace viscosityModels
{

class granular
:
    public viscosityModel
{
    //- The scene's description (shared: granularProperties::New)
    const granularProperties& props_;

    //- The revision of props_ the rheology model last read
    label revision_;

    //- Bulk density of the phase (entry rho of the phase)
    scalar rhoPhase_;

    //- Kinematic viscosity [m2/s]
    volScalarField nu_;

    //- The selected rheology
    autoPtr<granularRheologyModel> model_;

    //- Read and check the phase entry rho
    scalar readRho(const dictionary& viscosityProperties) const;

    //- The rheology model of props_: selected anew when the type changed,
    //  else told to re-read its coefficients; checks faceViscosity
    void updateModel();

public:

    //- Runtime type information: the value of transportModel
    TypeName("granular");

    granular
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~granular() = default;


    //- The scene's description
    const granularProperties& properties() const noexcept { return props_; }

    //- The selected rheology
    const granularRheologyModel& rheology() const { return *model_; }

    //- Bulk density the viscosity is divided by
    scalar rhoPhase() const noexcept { return rhoPhase_; }

    virtual tmp<volScalarField> nu() const
    {
        return nu_;
    }

    virtual tmp<scalarField> nu(const label patchi) const
    {
        return nu_.boundaryField()[patchi];
    }

    //- Update nu (the model first re-reads its coefficients when
    //  constant/granularProperties was re-read)
    virtual void correct()
    {
        if (props_.revision() != revision_)
        {
            updateModel();
        }
        model_->correct(nu_);
    }

    //- The face viscosity from the rheology at the faces (granularProperties
    //  faceViscosity faceRheology; local rheology only)
    tmp<surfaceScalarField> faceViscosity() const
    {
        return model_->faceViscosity();
    }

    virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
