#!/bin/bash
# The local mu(I) model loads into Debian's stock interFoam through
# libs ("libgranularRheology.so"): a one-species rock column, a few time
# steps from a sheared state, and the written viscosity nu1 is the mu(I)
# value of the strain rate and pressure of the step before, with the
# conventions of granularRheologyModel.H (gammaDot = sqrt(2)|symm(grad U)|
# = du/dz in simple shear; P = max(p, 0)).
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
interFoam="$FOAM_APPBIN/interFoam"

c="$(copyCase "$ROCKICE_PROJECT/tutorials/chute2D/rock")"
cd "$c" || exit 1
rm -rf 0 && cp -r 0.orig 0

# interFoam needs a turbulence model (laminar) and loads the library
cat > constant/turbulenceProperties <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }
simulationType laminar;
DICT
setEntry system/controlDict application interFoam
setEntry system/controlDict libs '("libgranularRheology.so")'
setEntry system/controlDict adjustTimeStep no
setEntry system/controlDict deltaT 1e-4
setEntry system/controlDict endTime 3e-4
setEntry system/controlDict writeControl timeStep
setEntry system/controlDict writeInterval 1
foamDictionary -entry functions -remove system/controlDict >/dev/null 2>&1
foamDictionary -entry solvers/pcorrFinal -add \
    '{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }' \
    system/fvSolution >/dev/null

blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 \
    || { fail "case set-up"; finish; exit; }

# A Bagnold-shaped velocity in the layer (variable shear rate), uniform above
"$py" - <<'PY'
import numpy as np
from rockice import foam as ff
H, n, dz = 0.1, 48, 0.0025
z = (np.arange(n) + 0.5)*dz
u = 1.2*(1 - (np.maximum(H - z, 0)/H)**1.5)
U = np.zeros((n, 3)); U[:, 0] = u
ff.write_internal_field("0/U", U)
PY

if "$interFoam" > log.interFoam 2>&1
then
    pass "Debian interFoam runs with transportModel granular from libgranularRheology.so"
else
    fail "interFoam run"; tail -20 log.interFoam
    finish; exit
fi

if grep -q "Selecting incompressible transport model granular" log.interFoam
then
    pass "interFoam selected the granular transport model"
else
    fail "granular transport model not selected"
fi

# nu1 at step 3 from U and p at step 2 (interFoam updates the viscosity
# after the alpha equation, before the momentum equation of a step)
if "$py" - <<'PY'
import math, sys, numpy as np
from rockice import foam as ff
from rockice.reference import ROCK_ROCK, muI
H, dz = 0.1, 0.0025
d, rhoS, rho1 = 0.005, 2500.0, 1500.0
pMin, gdMin, nuMax = 1.0, 1e-6, 1e3
U = ff.internal_field("0.0002/U")[:, 0]
p = ff.internal_field("0.0002/p")
nu = ff.internal_field("0.0003/nu1")
# Gauss linear gradient on the uniform column: central differences
j = np.arange(1, 37)                     # cells away from base and surface
gd = np.abs(U[j + 1] - U[j - 1])/(2*dz)  # du/dz
def nuModel(g):
    P = np.maximum(np.maximum(p[j], 0), pMin)
    g = np.maximum(g, gdMin)
    I = g*d*np.sqrt(rhoS/P)
    mu = muI(I, *ROCK_ROCK)
    return np.minimum(mu*P/(g*rho1), nuMax)
err = np.max(np.abs(nu[j] - nuModel(gd))/nuModel(gd))
alt = np.max(np.abs(nu[j] - nuModel(gd/math.sqrt(2)))/nuModel(gd/math.sqrt(2)))
print(f"max relative difference to mu(I) with gammaDot = du/dz: {err:.2e}; "
      f"with |symm(grad U)| = gammaDot/sqrt(2): {alt:.2e}")
sys.exit(0 if err < 1e-6 and alt > 1e-2 else 1)
PY
then pass "nu1 = mu(I) P/(rho gammaDot), gammaDot = du/dz (not du/dz/sqrt(2)), P = p"
else fail "nu1 against the mu(I) formula"
fi

rm -rf "$(dirname "$c")"
finish
