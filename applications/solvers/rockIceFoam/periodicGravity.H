/*---------------------------------------------------------------------------*\
  rockIceFoam: gravity in periodic directions

    A translational cyclic pair makes p periodic, so the hydrostatic part of
    p along it cannot be carried by p_rgh = p - rho g.h (interFoam's split
    loses the driving force of a periodic inclined layer). The gravity
    vector is split into gPeriodic, its projection on the span of the
    cyclic separation vectors, and the rest, which stays in the
    gravitational potential (the registered g, hence gh, ghf and the prgh*
    boundary conditions). gPeriodic acts as the body force

        (rho - rho_air) gPeriodic

    i.e. the surrounding air is held by its own (unresolved) along-slope
    hydrostatic pressure gradient, and the granular phase feels its weight
    less the air's buoyancy. Applied as a face force, like ghf snGrad(rho),
    in UEqn.H and pEqn.H. Without cyclic patches gPeriodic = 0 and the
    solver is interFoam's.
\*---------------------------------------------------------------------------*/

dimensionedVector gPeriodic("gPeriodic", g.dimensions(), Zero);
{
    // Sum of e e^T over the unit separation vectors of translational
    // cyclic (and processorCyclic) patches, over all processors
    symmTensor M(Zero);
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(pp) && !isA<processorCyclicPolyPatch>(pp))
        {
            continue;
        }
        const coupledPolyPatch& cpp = refCast<const coupledPolyPatch>(pp);
        if (cpp.separated() && cpp.separation().size())
        {
            const vector s = cpp.separation()[0];
            if (mag(s) > VSMALL)
            {
                M += sqr(s/mag(s));
            }
        }
    }
    reduce(M, sumOp<symmTensor>());

    if (mag(M) > SMALL)
    {
        const vector lambdas = eigenValues(M);
        const tensor vectors = eigenVectors(M, lambdas);
        const scalar lambdaMax = cmptMax(cmptMag(lambdas));
        tensor P(Zero);
        for (direction k = 0; k < 3; ++k)
        {
            if (mag(lambdas[k]) > 1e-6*lambdaMax)
            {
                const vector e = vectors.row(k)/mag(vectors.row(k));
                P += e*e;
            }
        }
        gPeriodic.value() = P & g.value();
        if (mag(gPeriodic.value()) < 1e-12*mag(g.value()))
        {
            gPeriodic.value() = Zero;
        }
    }
}
const bool periodicGravity = mag(gPeriodic.value()) > 0;

if (periodicGravity)
{
    // The gravitational potential keeps only the non-periodic part
    const_cast<meshObjects::gravity&>(g).value() -= gPeriodic.value();
    Info<< "Periodic gravity: " << gPeriodic.value()
        << " applied as the body force (rho - rho_"
        << mixture.phase2Name() << ") gPeriodic; g.h uses "
        << g.value() << nl << endl;
}
