// rockIceFoam: p held at the reference value pRefValue in the reference
// cell when p_rgh has no fixed-value boundary (closed domains), and p_rgh
// made consistent with it: interFoam's statements after every pressure
// solution, here in one place (createFields.H, hydrostaticInitialisation.H,
// pEqnCorrect.H include it). Needs p, p_rgh, rho, gh, pRefCell, pRefValue.
if (p_rgh.needReference())
{
    p += dimensionedScalar
    (
        "p",
        p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell)
    );
    p_rgh = p - rho*gh;
}
