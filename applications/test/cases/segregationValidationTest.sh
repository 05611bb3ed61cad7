#!/bin/bash
#------------------------------------------------------------------------------
# The segregation validation pipeline (validation/segregation/run --ci): a
# synthetic 'DEM' mixture built from segregatingColumn itself must be
# reproduced exactly (final Delta COM / Delta COM_fin, t_seg, RMSLE = T = 0
# over its flowing layers), a one-species case must be skipped, and the
# table, results.json and the plot must be written.
#------------------------------------------------------------------------------
. "$(dirname "$0")/testFunctions.sh"
out="$(mktemp -d)"
if "$ROCKICE_PROJECT/validation/segregation/run" --ci --out "$out" > "$out/log" 2>&1
then
    pass "validation/segregation --ci: synthetic case reproduced, single-phase skipped"
else
    fail "validation/segregation --ci"; tail -5 "$out/log"
fi
for f in README.md results.json plots/syn_mix_R0.7_C0.5_t20.png
do
    [ -s "$out/$f" ] && pass "wrote $f" || fail "missing $f"
done
finish
