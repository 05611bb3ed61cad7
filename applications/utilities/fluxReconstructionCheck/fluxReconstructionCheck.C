/*---------------------------------------------------------------------------*\
  rockIceFoam: fluxReconstructionCheck

Description
    Checks the face-flux reconstruction of rockIceFoam (fluxReconstruction,
    Foam::fvc::reconstructFlux) on the case's mesh: for uniform vector
    fields V in each solution direction, reconstructFlux(flux(V)) must
    return V in every cell (the reconstruction is exact for uniform fields
    on any mesh). Prints the largest relative error of reconstructFlux and,
    for comparison, of this OpenFOAM build's fvc::reconstruct, and exits
    non-zero when reconstructFlux's exceeds -tol (default 1e-12).

Usage
    fluxReconstructionCheck [-case DIR] [-tol 1e-12]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fluxReconstruction.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Checks that reconstructFlux(flux(V)) == V for uniform V on the mesh"
    );
    argList::noParallel();
    argList::addOption("tol", "scalar", "relative tolerance (1e-12)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar tol = args.getOrDefault<scalar>("tol", 1e-12);
    const Vector<label>& solD = mesh.solutionD();

    scalar worstOwn = 0;
    scalar worstFoam = 0;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] < 0)
        {
            continue;
        }
        // a uniform field along axis d with a small component along the
        // other solution directions, so that off-diagonal terms count
        vector v(Zero);
        for (direction e = 0; e < vector::nComponents; ++e)
        {
            if (solD[e] > 0)
            {
                v[e] = (e == d ? 1.0 : 0.3);
            }
        }
        const volVectorField V
        (
            IOobject("V", runTime.timeName(), mesh),
            mesh,
            dimensionedVector("V", dimVelocity, v)
        );
        const surfaceScalarField phiV(fvc::flux(V));

        const scalar eOwn =
            gMax(mag(fvc::reconstructFlux(phiV)() - V)().primitiveField())
           /mag(v);
        const scalar eFoam =
            gMax(mag(fvc::reconstruct(phiV)() - V)().primitiveField())
           /mag(v);

        Info<< "V = " << v
            << ": max relative error reconstructFlux " << eOwn
            << ", fvc::reconstruct " << eFoam << endl;

        worstOwn = max(worstOwn, eOwn);
        worstFoam = max(worstFoam, eFoam);
    }

    Info<< nl << "reconstructFlux max relative error " << worstOwn
        << " (tolerance " << tol << ")" << nl
        << "fvc::reconstruct max relative error " << worstFoam << nl << endl;

    if (!(worstOwn <= tol))
    {
        FatalErrorInFunction
            << "reconstructFlux is not exact for uniform fields on this mesh:"
            << " relative error " << worstOwn << " > " << tol
            << exit(FatalError);
    }

    Info<< "End\n" << endl;
    return 0;
}
