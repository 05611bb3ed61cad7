#!/bin/bash
# The hard-case matrix of ngfColumn (validation/hardCases/ngfColumnMatrix.py):
# singular places of the mixture law, concentration edges and steps, size
# ratios, thin layers, coarse and fine meshes, lambda from 0 to 2.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"
exec "${ROCKICE_PYTHON:-/usr/bin/python3}" \
    "$ROCKICE_PROJECT/validation/hardCases/ngfColumnMatrix.py"
