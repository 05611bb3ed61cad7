/*---------------------------------------------------------------------------*\
  rockIceFoam: granularRheology

Class
    Foam::granularRheologyModel

Description
    Abstract base of the granular rheologies that give the kinematic
    viscosity of the granular phase, run-time selected by the entry
    rheology of constant/granularProperties (local | nonLocal, or any
    model added to the table: a new rheology is a new class). Each reads
    its own <type>Coeffs of granularProperties in read(). The viscosity
    model viscosityModels::granular owns one and calls correct().

    Conventions, shared by all rheologies (granularCore/granularViscosity.H):
      - shear rate: gammaDot = viscosityModel::strainRate()
                  = sqrt(2)|symm(grad U)|, which equals du/dz in simple
        shear u = u(z) e_x (published OpenFOAM mu(I) codes differ by this
        factor sqrt(2); this one is the simple-shear rate of the paper);
      - granular pressure: P = max(p, 0) from the solver's pressure field p
        (entry fields.p; with p = 0 in the air at the free surface), then
        regularised to max(P, pMin); before p exists (the first call, when
        a solver builds its transport model before p) P = pMin;
      - kinematic viscosity nu = eta/rho, rho = the phase's transport
        entry rho (the bulk density phi rho_grain), capped at nuMax;
      - ice concentration C_i: the field fields.Ci (mixtures only), looked
        up, or read from the start time when no solver provides it; one
        species: C_i = 0 (rock) or 1 (ice), no field.

SourceFiles
    granularRheologyModel.C
    granularRheologyModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheologyModel_H
#define granularRheologyModel_H

#include "granularProperties.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class viscosityModel;

class granularRheologyModel
{
protected:

    //- The scene's description (owned by the viscosity model)
    const granularProperties& props_;

    //- The viscosity model using this rheology (for strainRate())
    const viscosityModel& owner_;

    const volVectorField& U_;

    const fvMesh& mesh_;

    //- Density that turns the dynamic into the kinematic viscosity
    const scalar rhoPhase_;

    //- Ice concentration field (mixtures only)
    const volScalarField* CiPtr_;


    //- The solver's pressure clipped at 0 (P = 0 where p does not exist)
    tmp<volScalarField> pressure() const;

    //- Ice concentration of a cell (a one-species scene: 0 or 1), in [0, 1]
    scalar concentration(const label celli) const
    {
        return CiPtr_ ? min(max((*CiPtr_)[celli], scalar(0)), scalar(1))
                      : props_.oneSpeciesConcentration();
    }

    //- Ice concentration on a boundary face
    scalar concentration(const label patchi, const label facei) const
    {
        return
            CiPtr_
          ? min(max((*CiPtr_).boundaryField()[patchi][facei], scalar(0)), scalar(1))
          : props_.oneSpeciesConcentration();
    }


public:

    //- Runtime type information
    TypeName("granularRheologyModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        granularRheologyModel,
        dictionary,
        (
            const granularProperties& props,
            const viscosityModel& owner,
            const volVectorField& U,
            const scalar rhoPhase
        ),
        (props, owner, U, rhoPhase)
    );


    granularRheologyModel
    (
        const granularProperties& props,
        const viscosityModel& owner,
        const volVectorField& U,
        const scalar rhoPhase
    );

    //- Select by props.rheology() from the run-time selection table
    static autoPtr<granularRheologyModel> New
    (
        const granularProperties& props,
        const viscosityModel& owner,
        const volVectorField& U,
        const scalar rhoPhase
    );

    virtual ~granularRheologyModel() = default;


    //- Update the kinematic viscosity nu (cells and boundary faces)
    virtual void correct(volScalarField& nu) = 0;

    //- Whether faceViscosity() is available (granularProperties
    //  faceViscosity faceRheology needs it)
    virtual bool hasFaceViscosity() const
    {
        return false;
    }

    //- The kinematic viscosity of the faces from the rheology at the faces
    //  (faceViscosity faceRheology); FatalError where not available
    virtual tmp<surfaceScalarField> faceViscosity() const;

    //- Re-read the model's coefficients (<type>Coeffs) after the scene's
    //  description was re-read
    virtual void read();
};


//- The ice concentration field of a mixture scene: the registered field
//  called props.CiName(), or read from the current time and registered
//  (checked to lie in [0, 1]) when no solver has created it
const volScalarField& lookupOrReadConcentration
(
    const granularProperties& props,
    const fvMesh& mesh
);

//- Check that a volume fraction (what: its name in the message) lies in
//  [-tol, 1 + tol] (FatalError naming the field's file otherwise)
void checkFraction(const volScalarField& f, const word& what, const scalar tol);

//- Check that a concentration field lies in [0, 1] (FatalError naming the
//  field's file otherwise)
void checkConcentration(const volScalarField& Ci);

} // End namespace Foam

#endif
