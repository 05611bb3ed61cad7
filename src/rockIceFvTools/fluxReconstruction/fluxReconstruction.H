/*---------------------------------------------------------------------------*\
  rockIceFoam: rockIceFvTools

Class
    Foam::fluxReconstruction

Description
    Cell vectors from face fluxes: the least-squares reconstruction of
    OpenFOAM's fvc::reconstruct,

        U_c = T_c^-1 . sum_f (S_f/|S_f|) phi_f,   T_c = sum_f S_f S_f/|S_f|,

    the operator that turns the face-flux form of the pressure and buoyancy
    forces back into cell velocities in the interFoam family (balanced-force
    VoF, Francois et al. 2006, J. Comput. Phys. 213:141). It is exact for a
    uniform vector field on any mesh.

    Written out here rather than called through fvc::reconstruct for two
    reasons that matter on meshes that are not aligned with the coordinate
    axes (a bed following an incline, terrain):
      - v1912's fvc::reconstruct evaluates inv(tmp T) & tmp S, and the
        dot product of two temporaries writes its result into the storage
        of its vector operand while it still reads it, in a field loop
        whose pointers are declared __restrict__. Whether the compiled
        loop reads a whole element before writing it is then not defined:
        it differs between builds (Debian's interFoam, a source build of
        it, and a copy with unrelated code added gave different answers on
        the same mesh). With an off-diagonal T (any cell not aligned with
        the axes) a wrong answer is of order |T^-1| |T| times the field,
        and the pressure-velocity coupling amplifies it every time step.
        Here the sum and the product have separate storage.
      - On a 2D mesh T is singular in the empty direction. OpenFOAM's tensor
        inverse decides which directions to remove from the first cell's
        tensor; here the empty and wedge patch faces are added to T itself,
        so T is regular in every cell whatever the mesh orientation, and
        the empty faces carry no flux, so the result is unchanged in the
        solution plane.

    T^-1 is computed once per mesh (MeshObject; recomputed if the mesh
    moves).

SourceFiles
    fluxReconstruction.C

\*---------------------------------------------------------------------------*/

#ifndef fluxReconstruction_H
#define fluxReconstruction_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

class fluxReconstruction
:
    public MeshObject<fvMesh, MoveableMeshObject, fluxReconstruction>
{
    // Private data

        //- Per cell: T_c^-1, with the empty and wedge faces in T_c
        tensorField invT_;


    // Private Member Functions

        void calcInvT();


public:

    //- Runtime type information
    TypeName("fluxReconstruction");


    // Constructors

        explicit fluxReconstruction(const fvMesh& mesh);


    //- Destructor
    virtual ~fluxReconstruction() = default;


    // Member Functions

        //- T_c^-1 of each cell
        const tensorField& invT() const
        {
            return invT_;
        }

        //- The cell vectors of the face flux field ssf (dimensions of ssf
        //  per area); boundary values extrapolated as fvc::reconstruct's
        tmp<volVectorField> reconstruct(const surfaceScalarField& ssf) const;

        tmp<volVectorField> reconstruct
        (
            const tmp<surfaceScalarField>& tssf
        ) const;

        //- Recompute after mesh motion
        virtual bool movePoints();
};


// * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

namespace fvc
{
    //- fluxReconstruction::New(mesh).reconstruct(ssf)
    tmp<volVectorField> reconstructFlux(const surfaceScalarField& ssf);
    tmp<volVectorField> reconstructFlux(const tmp<surfaceScalarField>& tssf);
}

} // End namespace Foam

#endif
