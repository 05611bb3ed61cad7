#!/bin/bash
# The hard-case matrix of rockIceFoam (validation/hardCases/rockIceFoamMatrix.py):
# chute2D tutorial copies on the singular places of the mixture law (theta
# just above mu1bar, just below and above mu2bar), the concentration edges
# and steps, R = 0.5 and 2, thin layers, coarse and fine meshes, time steps
# near and above the Courant limit, lambda from 0 to 2, layers of 4 columns
# (x-uniform), a DEM mixture's C_i(z) with DEM-fitted laws on dz = d/8;
# alpha.granular bounded after every step. CI runs the reduced
# matrix (short runs, the fast cases from their steady state);
# ROCKICE_LONG_TESTS=1 runs the full one (rockIceFoamMatrix.py --full).
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"
full=()
[ "${ROCKICE_LONG_TESTS:-0}" = 1 ] && full=(--full)
exec "${ROCKICE_PYTHON:-/usr/bin/python3}" \
    "$ROCKICE_PROJECT/validation/hardCases/rockIceFoamMatrix.py" "${full[@]}"
