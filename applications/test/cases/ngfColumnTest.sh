#!/bin/bash
# ngfColumn end to end: the tutorial case writes complete CSV and HDF5
# profiles; a one-species local case read through the dictionaries matches
# the exact Bagnold profile; static and accelerating layers are reported.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
src="$ROCKICE_PROJECT/tutorials/ngfColumn/segregatedCreep"

# 1. The default rock-ice case
c="$(copyCase "$src")"
if out="$(ngfColumn -case "$c" -plot 2>&1)"
then
    if [ "$(head -c 4 "$c/postProcessing/ngfColumn/profile.png" | tail -c 3)" = "PNG" ]
    then pass "tutorial case: -plot writes a PNG"
    else fail "tutorial case: -plot wrote no PNG"
    fi
    if "$py" - "$c/postProcessing/ngfColumn" <<'PY'
import csv, sys, h5py, numpy as np
d = sys.argv[1]
rows = [r for r in open(d + "/profile.csv") if not r.startswith("#")]
t = {k: np.array([float(r[k]) for r in csv.DictReader(rows)]) for k in rows[0].strip().split(",")}
assert len(t["z"]) == 401, len(t["z"])
with h5py.File(d + "/profile.h5") as f:
    assert f.attrs["rheology"] == b"nonLocal" or f.attrs["rheology"] == "nonLocal"
    for k in t:
        assert np.allclose(f["profile/" + k][:], t[k], rtol=1e-9, atol=0), k
u, G = t["u"], t["G"]
assert np.all(np.isfinite(u)) and np.all(G >= 0) and np.all(np.diff(u) >= 0)
# creep below the step (z < H/2) is non-zero: the non-local effect
assert u[t["z"] < 0.05][1:].min() > 0
PY
    then pass "tutorial case: CSV and HDF5 complete and consistent"
    else fail "tutorial case: output check"
    fi
else
    fail "tutorial case: ngfColumn failed"; echo "$out" | tail -5
fi

# 2. One species, local model, through the dictionaries: Bagnold profile
setEntry "$c/constant/granularProperties" mixture oneSpecies
setEntry "$c/constant/granularProperties" rheology local
setEntry "$c/system/ngfColumnDict" theta 25
setEntry "$c/system/ngfColumnDict" mesh surfaceGraded
rm -rf "$c/postProcessing"
if ngfColumn -case "$c" >/dev/null 2>&1 && "$py" - "$c/postProcessing/ngfColumn/profile.csv" <<'PY'
import csv, math, sys
from rockice.reference import ROCK_ROCK, bagnold_velocity
rows = [r for r in open(sys.argv[1]) if not r.startswith("#")]
t = list(csv.DictReader(rows))
d, H, phi, g = 0.005, 0.1, 0.6, 9.81
worst = 0
for r in t[1:]:
    ue = float(bagnold_velocity(float(r["z"]), H, math.radians(25), d, phi, g, *ROCK_ROCK))
    worst = max(worst, abs(float(r["u"]) - ue)/ue)
print("max relative error", worst)
sys.exit(0 if worst < 1e-3 else 1)
PY
then pass "one-species local case matches Bagnold (max rel. error < 1e-3)"
else fail "one-species local case against Bagnold"
fi

# 3. Below the ice yield everywhere: zero profile, a message, exit 0
rm -rf "$c/postProcessing"
setEntry "$c/system/ngfColumnDict" theta 15
out="$(ngfColumn -case "$c" 2>&1)"; rc=$?
if [ $rc -eq 0 ] && echo "$out" | grep -q "static layer" \
   && "$py" -c "
import csv,sys
rows=[r for r in open('$c/postProcessing/ngfColumn/profile.csv') if not r.startswith('#')]
sys.exit(0 if all(float(r['u'])==0 for r in csv.DictReader(rows)) else 1)"
then pass "static rock layer at 15 deg: zero profile, exit 0"
else fail "static rock layer (rc $rc)"; echo "$out" | tail -3
fi

# 4. Above mu2 (tan 40 deg = 0.84 > 0.74): no steady state, exit 2, no output
rm -rf "$c/postProcessing"
setEntry "$c/system/ngfColumnDict" theta 40
out="$(ngfColumn -case "$c" 2>&1)"; rc=$?
if [ $rc -eq 2 ] && echo "$out" | grep -q "no steady state.*z = 0 m" \
   && ! ls "$c/postProcessing/ngfColumn/"* >/dev/null 2>&1
then pass "accelerating layer at 40 deg: 'no steady state' at the base, exit 2, nothing written"
else fail "accelerating layer (rc $rc)"; echo "$out" | tail -3
fi

rm -rf "$(dirname "$c")"
finish
