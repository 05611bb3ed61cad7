// rockIceFoam: the common tail of the pressure equation (pEqnInterFoam.H,
// pEqnConsistent.H): the flux-consistent pressure BCs, the p_rgh equation,
// the flux and velocity correction, p from p_rgh. Included inside the
// block of the including file, which defines
//     rAUp, rAUpf  the pressure coefficient (cell, face): interFoam's rAU,
//                  rAUf; SIMPLEC's rAtU, rAtUf (references: no copy, the
//                  same arithmetic as when this tail was written out)
//     HbyA, phiHbyA, phig

phiHbyA += phig;

// Update the pressure BCs to ensure flux consistency
constrainPressure(p_rgh, U, phiHbyA, rAUpf, MRF);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix p_rghEqn
    (
        fvm::laplacian(rAUpf, p_rgh) == fvc::div(phiHbyA)
    );

    p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

    p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - p_rghEqn.flux();

        p_rgh.relax();

        U = HbyA + rAUp*fvc::reconstructFlux((phig - p_rghEqn.flux())/rAUpf);
        U.correctBoundaryConditions();
        fvOptions.correct(U);
    }
}

#include "continuityErrs.H"

p == p_rgh + rho*gh;

#include "pRefCorrect.H"
