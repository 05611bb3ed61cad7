// rockIceFoam: ice concentration C_i of the granular phase (two-species
// mixtures only: contactProbability or concentrationWeighted),
//
//     d(alpha C_i)/dt + div(alphaPhi C_i + F_seg) = 0,
//
// with alphaPhi10 the granular volume flux of the VoF equation just solved
// (the ice moves with the granular phase) and F_seg the segregation
// model's flux (none: no term).
//
// Discretisation: implicit, in the bounded form that subtracts
// C_i (d(alpha)/dt + div(alphaPhi)) (zero by the VoF equation):
//
//     (alpha0+ + eps)(C_i - C_i0)/dt + div(alphaPhi C_i) - C_i div(alphaPhi) = 0
//
// alpha0+ = max(alpha, 0) at the old time, eps = 1e-10. With upwind face
// values (div(alphaPhi,Ci) Gauss upwind) the matrix is an M-matrix whatever
// the alpha fluxes, so 0 <= C_i <= 1 everywhere, also in the nearly empty
// interface cells where the MULES alpha can be slightly negative and its
// fluxes need not match the cell content (a conservative alpha C_i update
// then leaves C_i unbounded there, and a negative density follows). The ice
// volume int(alpha C_i) then changes only by the residual of the alpha
// equation, the alpha undershoots and eps (below 1e-8 relative per run in
// the tests). The face fluxes of the equation add the ice's density deficit
// to the mass flux rhoPhi, consistently with rho = ... + alpha+ C_i drhoIce.
{
    volScalarField& Ci = CiPtr.ref();

    // constant/granularProperties re-read (runTimeModifiable): the model
    // re-reads its <segregation>Coeffs (the model type stays the one the
    // run started with)
    if (granular.revision() != segregationRevision)
    {
        segregation->read(granular.segregationCoeffs());
        segregationRevision = granular.revision();
    }

    // Without segregation a uniform C_i (cells and boundaries) stays uniform:
    // the bounded form has that exact solution. The solve is skipped, as a
    // uniform field also defeats the solver's residual normalisation (it
    // would iterate to maxIter every step without changing C_i).
    scalar CiMin = gMin(Ci.primitiveField());
    scalar CiMax = gMax(Ci.primitiveField());
    forAll(Ci.boundaryField(), patchi)
    {
        CiMin = min(CiMin, min(Ci.boundaryField()[patchi]));
        CiMax = max(CiMax, max(Ci.boundaryField()[patchi]));
    }
    reduce(CiMin, minOp<scalar>());
    reduce(CiMax, maxOp<scalar>());

    if (!segregation->active() && CiMax - CiMin <= 1e-12)
    {
        rhoPhi += fvc::flux(alphaPhi10, Ci, "div(alphaPhi,Ci)")*drhoIce;
        Info<< "Ice concentration uniform (" << CiMin << ") without "
            << "segregation: C_i equation not solved" << endl;
    }
    else
    {
        const dimensionedScalar rDeltaT(1/runTime.deltaT());
        const volScalarField::Internal alpha0
        (
            "alpha0",
            max(alpha1.oldTime()(), dimensionedScalar(dimless, Zero))
          + dimensionedScalar("CiStabilisation", dimless, 1e-10)
        );

        fvScalarMatrix CiEqn
        (
            fvm::Sp(rDeltaT*alpha0 - fvc::div(alphaPhi10)(), Ci)
          + fvm::div(alphaPhi10, Ci, "div(alphaPhi,Ci)")
         ==
            rDeltaT*alpha0*Ci.oldTime()()
        );

        if (segregation->active())
        {
            segregation->correct();
            CiEqn += fvc::div(segregation->flux());
        }

        CiEqn.solve();

        rhoPhi += CiEqn.flux()*drhoIce;
        if (segregation->active())
        {
            rhoPhi += segregation->flux()*drhoIce;
        }
    }

    // 0 once no granular material is left (a mass run out of the domain)
    const scalar granularVolume = fvc::domainIntegrate(alpha1).value();
    const scalar iceVolume = fvc::domainIntegrate(alpha1*Ci).value();
    Info<< "Ice volume fraction of the granular phase = "
        << (
               granularVolume > SMALL*gSum(mesh.V())
             ? iceVolume/granularVolume
             : scalar(0)
           )
        << "  Min(" << Ci.name() << ") = " << gMin(Ci.primitiveField())
        << "  Max(" << Ci.name() << ") = " << gMax(Ci.primitiveField())
        << endl;
}
