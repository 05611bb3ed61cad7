/*---------------------------------------------------------------------------*\
  rockIceFoam: sizeDensityFluxCheck

Application
    sizeDensityFluxCheck

Description
    Verification of the face flux of the sizeDensity segregation model
    (libgranularSegregation) on a column mesh (z up, walls at the base and
    the top): for a prescribed smooth ice concentration

        C_i(z) = Cbar + amplitude tanh((z - z0)/width)

    and a uniform shear rate gammaDot (U = (gammaDot z, 0, 0), alpha 1),
    the model's flux() on every internal face is compared with the exact
    face flux of the closure at the face centre,

        F_exact = [gammaDot C (1 - C) S(C) - D(C) dC/dz] (e_up . S_f),

    S and D from granularCore::segregationClosure with the model's own
    coefficients. Printed (one line, key value pairs, for the test script):
    the cell count, the mean and the max of |F - F_exact| over the internal
    faces, the max over the faces at least two cells from the walls, the
    max |F_exact|, and the net flux through the non-coupled boundaries
    (zero: no segregation through walls) together with the sum over the
    cells of the flux divergence times the cell volume (zero to round-off:
    conservation). A mesh study (several meshes, ratio of the errors) gives
    the order of the scheme (sizeDensityCoeffs scheme upwind or vanLeer).

    Reads system/sizeDensityFluxCheckDict:
        gammaDot 10; Cbar 0.5; amplitude 0.35; z0 0.05; width 0.02;
    and constant/granularProperties (species, sizeDensityCoeffs with a
    direction, e.g. direction (0 0 1)). Missing or bad entries: FatalIOError
    naming the entry and the file.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "granularProperties.H"
#include "segregationModel.H"
#include "segregationVelocity.H"
#include "sizeDensity.H"
#include "IOdictionary.H"

#include <cmath>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Face flux of segregation sizeDensity on a column mesh against the"
        " exact flux of the closure for a smooth C_i(z) (mesh study)"
    );
    argList::noParallel();
    argList::noFunctionObjects();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary checkDict
    (
        IOobject
        (
            "sizeDensityFluxCheckDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const scalar gd = checkDict.getCheck<scalar>("gammaDot", scalarMinMax(0, GREAT));
    const scalar Cbar = checkDict.getCheck<scalar>("Cbar", scalarMinMax(0, 1));
    const scalar amp = checkDict.getCheck<scalar>("amplitude", scalarMinMax(0, 1));
    const scalar z0 = checkDict.get<scalar>("z0");
    const scalar width = checkDict.getCheck<scalar>("width", scalarMinMax(SMALL, GREAT));
    if (Cbar - amp < 0 || Cbar + amp > 1)
    {
        FatalIOErrorInFunction(checkDict)
            << "Cbar +- amplitude must stay in [0, 1] in "
            << checkDict.objectPath() << nl << exit(FatalIOError);
    }

    // The scene's one parse, which sizeDensity also finds in the registry
    const granularProperties& scene = granularProperties::New(mesh);
    const dictionary& props = scene.dict();

    auto Cof = [&](scalar z) { return Cbar + amp*std::tanh((z - z0)/width); };
    auto dCof = [&](scalar z)
    {
        const scalar t = std::tanh((z - z0)/width);
        return amp*(1 - t*t)/width;
    };

    const volVectorField& cc = mesh.C();
    volScalarField alpha
    (
        IOobject("alpha.granular", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        calculatedFvPatchScalarField::typeName
    );
    volScalarField Ci
    (
        IOobject("Ci", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(Ci, i)
    {
        Ci[i] = Cof(cc[i].z());
    }
    Ci.correctBoundaryConditions();
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        calculatedFvPatchVectorField::typeName
    );
    forAll(U, i)
    {
        U[i] = vector(gd*cc[i].z(), 0, 0);
    }
    forAll(U.boundaryField(), patchi)
    {
        fvPatchVectorField& Up = U.boundaryFieldRef()[patchi];
        const vectorField& cf = mesh.C().boundaryField()[patchi];
        forAll(Up, i)
        {
            Up[i] = vector(gd*cf[i].z(), 0, 0);
        }
    }
    U.checkIn();

    const word& type = scene.segregation();
    const dictionary coeffs(scene.segregationCoeffs());
    autoPtr<segregationModel> model
    (
        segregationModel::New(type, coeffs, alpha, Ci)
    );
    const auto* sd = dynamic_cast<const segregationModels::sizeDensity*>(&model());
    if (!sd)
    {
        FatalIOErrorInFunction(props)
            << "segregation " << type << " in " << props.name()
            << ": sizeDensityFluxCheck checks segregation sizeDensity" << nl
            << exit(FatalIOError);
    }
    model->correct();
    const surfaceScalarField F(model->flux());

    const granularCore::species& rock = scene.mixtureRheology().rock();
    const granularCore::species& ice = scene.mixtureRheology().ice();
    const granularCore::segregationClosure& cl = sd->closure();
    const vector up(coeffs.get<vector>("direction")/mag(coeffs.get<vector>("direction")));

    // Wall positions: the extent of the mesh along z
    const scalar zMin = gMin(mesh.points().component(vector::Z)());
    const scalar zMax = gMax(mesh.points().component(vector::Z)());
    const label nCells = mesh.nCells();
    const scalar dz = (zMax - zMin)/nCells;

    const surfaceVectorField& Cf = mesh.Cf();
    const surfaceVectorField& Sf = mesh.Sf();
    scalar sumErr = 0, maxErr = 0, maxErrInner = 0, maxF = 0;
    label nInner = 0;
    forAll(F, f)
    {
        const scalar z = Cf[f].z();
        const scalar C = Cof(z);
        const scalar Fex =
            (
                gd*C*(1 - C)*cl.length(rock, ice, C)
              - cl.diffusivity(rock, ice, C, gd)*dCof(z)
            )*(up & Sf[f]);
        const scalar e = mag(F[f] - Fex);
        sumErr += e;
        maxErr = max(maxErr, e);
        maxF = max(maxF, mag(Fex));
        if (z - zMin > 2.5*dz && zMax - z > 2.5*dz)
        {
            maxErrInner = max(maxErrInner, e);
            ++nInner;
        }
    }

    // Net flux through the non-coupled boundaries, and the cell sum of the
    // divergence (conservation)
    scalar boundaryFlux = 0;
    forAll(F.boundaryField(), patchi)
    {
        if (!F.boundaryField()[patchi].coupled())
        {
            boundaryFlux += sum(mag(F.boundaryField()[patchi]));
        }
    }
    const volScalarField divF(fvc::div(F));
    const scalar netDiv = gSum(divF.primitiveField()*mesh.V().field());
    scalar sumAbsDiv = gSum(mag(divF.primitiveField())*mesh.V().field());

    Info<< "sizeDensityFluxCheck nCells " << nCells
        << " meanError " << sumErr/max(F.size(), 1)
        << " maxError " << maxErr
        << " maxErrorInner " << maxErrInner
        << " innerFaces " << nInner
        << " maxExactFlux " << maxF
        << " boundaryFlux " << boundaryFlux
        << " netDivergence " << netDiv
        << " absDivergence " << sumAbsDiv << nl;

    return 0;
}
