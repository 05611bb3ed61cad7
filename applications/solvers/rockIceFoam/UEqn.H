// rockIceFoam: interFoam's momentum equation (v1912 interFoam/UEqn.H) with
// the laminar stress of the mixture viscosity written out (the granular
// rheology is the constitutive law; no turbulence model) and the periodic
// gravity force (periodicGravity.H).

    MRF.correctBoundaryVelocity(U);

    const tmp<volScalarField> tmuEff(mixture.mu());
    const tmp<surfaceScalarField> tmuEfff(mixture.muf());

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
      + MRF.DDt(rho, U)
      - fvm::laplacian(tmuEfff(), U)
      - fvc::div(tmuEff()*dev2(T(fvc::grad(U))))
     ==
        fvOptions(rho, U)
    );

    UEqn.relax();

    fvOptions.constrain(UEqn);

    // Face force of the periodic gravity: (rho_f - rho_air) gPeriodic.Sf
    tmp<surfaceScalarField> tphigPeriodic;
    if (periodicGravity)
    {
        tphigPeriodic =
            (fvc::interpolate(rho) - rho2)*(gPeriodic & mesh.Sf());
    }

    if (pimple.momentumPredictor())
    {
        surfaceScalarField faceForce
        (
            (
                mixture.surfaceTensionForce()
              - ghf*fvc::snGrad(rho)
              - fvc::snGrad(p_rgh)
            ) * mesh.magSf()
        );
        if (periodicGravity)
        {
            faceForce += tphigPeriodic();
        }

        solve(UEqn == fvc::reconstructFlux(faceForce));

        fvOptions.correct(U);
    }
