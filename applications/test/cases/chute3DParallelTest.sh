#!/bin/bash
# chute3D on 2 MPI ranks (decomposePar, -parallel, reconstructPar) gives the
# same front position as the serial run within one cell, at every written
# time; in both runs the granular volume balances to 1e-6: its change plus
# the outflow through the atmosphere (a mist of alpha leaves with the air).
# CI variant: the tutorial mesh, the first 0.25 s (the mass is on the chute);
# ROCKICE_LONG_TESTS=1 runs 1.5 s (through the foot of the chute).
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
tut="$ROCKICE_PROJECT/tutorials/chute3D"
endTime=0.25
[ "${ROCKICE_LONG_TESTS:-0}" = 1 ] && endTime=1.5

runCase() {  # np -> case folder
    local c
    c="$(copyCase "$tut/rockIceRelease")"
    cp "$tut/plotFront.py" "$(dirname "$c")/"
    setEntry "$c/system/controlDict" endTime "$endTime"
    setEntry "$c/system/controlDict" writeInterval 0.05
    (cd "$c" && ./Allrun -np "$1" > log.Allrun 2>&1) \
        || { echo "Allrun -np $1 failed" 1>&2; tail -20 "$c/log.Allrun" 1>&2; }
    echo "$c"
}

serial="$(runCase 1)"
parallel="$(runCase 2)"

if [ -f "$serial/front.csv" ] && [ -f "$parallel/front.csv" ]
then
    if out="$("$py" - "$serial" "$parallel" <<'PY'
import math, re, sys, numpy as np
s = np.genfromtxt(sys.argv[1] + "/front.csv", delimiter=",", names=True)
p = np.genfromtxt(sys.argv[2] + "/front.csv", delimiter=",", names=True)
geo = open(sys.argv[1] + "/system/chuteGeometry").read()
cell = float(re.search(r"\bcell\s+([\d.eE+-]+)", geo).group(1))
theta = math.radians(float(re.search(r"\btheta\s+([\d.eE+-]+)", geo).group(1)))
ds = cell/math.cos(theta)           # one cell along the chute
assert len(s) == len(p) and np.allclose(s["t"], p["t"]), "different output times"
d = np.abs(s["sFront"] - p["sFront"])
moved = s["sFront"][-1] - s["sFront"][0]
print(f"max |s_serial - s_parallel| = {d.max():.4f} m (one cell {ds:.4f} m),"
      f" front moved {moved:.3f} m")
sys.exit(0 if d.max() <= ds + 1e-9 and moved > 2*ds else 1)
PY
)"
    then pass "2 ranks against serial: $out"
    else fail "2 ranks against serial: $out"
    fi
else
    fail "front.csv missing (serial or parallel run failed)"
fi

for c in "$serial" "$parallel"
do
    label="$([ "$c" = "$serial" ] && echo serial || echo '2 ranks')"
    r="$(sed -n 's/^granular volume balance.*: \([-0-9.e+]*\) relative; outflow \(.*\)$/\1 \2/p' "$c/log.plotFront")"
    read -r err outflow <<< "$r"
    if [ -n "$err" ] && awk -v e="$err" 'BEGIN { exit !(e < 1e-6 && e > -1e-6) }'
    then pass "$label: granular volume balance $err relative (outflow through the atmosphere $outflow)"
    else fail "$label: granular volume balance '${err:-missing}'"
    fi
done

rm -rf "$(dirname "$serial")" "$(dirname "$parallel")"
finish
