// rockIceFoam: ice concentration C_i of the granular phase (mixture
// contactProbability only), conservative in alpha C_i:
//
//     d(alpha C_i)/dt + div(alphaPhi C_i) + div(F_seg) = 0
//
// alphaPhi10 is the granular volume flux of the VoF equation just solved,
// so alpha C_i is transported with the granular phase; F_seg is the
// segregation model's flux (none: no term). A row stabilisation
// CiStabilisation*ddt(C_i) (1e-10) keeps air cells (alpha = 0, no flux)
// non-singular; its effect on the ice volume is below 1e-10 relative.
// The face fluxes of this equation add the ice's density deficit to the
// mass flux rhoPhi, consistently with rho = ... + alpha C_i drhoIce.
{
    volScalarField& Ci = CiPtr.ref();

    static const dimensionedScalar CiStabilisation("CiStabilisation", dimless, 1e-10);

    fvScalarMatrix CiEqn
    (
        fvm::ddt(alpha1, Ci)
      + fvm::div(alphaPhi10, Ci, "div(alphaPhi,Ci)")
      + fvm::ddt(CiStabilisation, Ci)
    );

    if (segregation->active())
    {
        segregation->correct();
        CiEqn += segregation->divFlux(Ci);
    }

    CiEqn.solve();

    rhoPhi += CiEqn.flux()*drhoIce;

    Info<< "Ice volume fraction of the granular phase = "
        << (fvc::domainIntegrate(alpha1*Ci)/fvc::domainIntegrate(alpha1)).value()
        << "  Min(" << Ci.name() << ") = " << gMin(Ci.primitiveField())
        << "  Max(" << Ci.name() << ") = " << gMax(Ci.primitiveField())
        << endl;
}
