#!/bin/bash
# rockIceFoam simulates only the effects a scene names in
# constant/granularProperties, states them at start-up,
# and rejects bad input with an error naming the key and the file:
#   - one species, local: no C_i or G field, no C_i or G equation, and a
#     cost per time step within noise of the plain local model (the same
#     viscosity model in Debian's interFoam);
#   - local mixture: C_i (advected and solved; uniform without segregation:
#     written, its equation skipped), no G; NGF mixture: C_i and G;
#   - bad input: segregation without a mixture, an unknown segregation
#     model, a wrong bulk density, a missing G field, C_i outside [0, 1].
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
tut="$ROCKICE_PROJECT/tutorials/chute2D"
work="$(mktemp -d)"

prepare() {  # tutorial name -> case folder, meshed, with initial fields
    local c="$work/$2"
    rockIceCopyCase "$tut/$1" "$c" || return 1
    (
        cd "$c" || exit 1
        rm -rf 0 && cp -r 0.orig 0
        setEntry system/controlDict endTime 0.2
        setEntry system/controlDict writeInterval 0.2
        blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1
    ) || echo "prepare: $1 failed" 1>&2
    echo "$c"
}

# 1-3. Which fields and equations each scene has
check() {  # tutorial "CiWritten CiSolved(yes|no|uniform)" expectG summaryPattern
    local c
    c="$(prepare "$1" "$1")"
    if ! (cd "$c" && rockIceFoam > log.rockIceFoam 2>&1)
    then
        fail "$1: rockIceFoam failed"; tail -5 "$c/log.rockIceFoam"; return
    fi
    local hasCi=no hasG=no solvesCi=no solvesG=no
    [ -f "$c/0.2/Ci" ] && hasCi=yes
    [ -f "$c/0.2/G" ] && hasG=yes
    grep -q "Solving for Ci" "$c/log.rockIceFoam" && solvesCi=yes
    # a uniform C_i without segregation stays uniform: field, no equation
    grep -q "C_i equation not solved" "$c/log.rockIceFoam" && solvesCi=uniform
    grep -q "Solving for G" "$c/log.rockIceFoam" && solvesG=yes
    if [ "$hasCi $solvesCi" = "$2" ] && [ "$hasG$solvesG" = "$3$3" ]
    then pass "$1: C_i field and equation: $2, G field and equation: $3"
    else fail "$1: C_i written $hasCi solved $solvesCi, G written $hasG solved $solvesG (expected $2, $3)"
    fi
    if sed -n '/^Granular effects:/,/^    regularisation/p' "$c/log.rockIceFoam" | grep -Eq "$4"
    then pass "$1: start-up log states the effects ($4)"
    else fail "$1: start-up log lacks '$4'"
    fi
}
check rock "no no" no "rheology    local.*|mixture     oneSpecies \(rock\)"
check wellMixed "yes uniform" no "mixture     contactProbability"
check segregated "yes yes" yes "rheology    nonLocal \(nonLocalCoeffs: lambda 0.4"

# 3b. The same mixture with C_i non-uniform (0.2 in the lower half): its
#     equation is solved and C_i stays in [0.2, 0.5]
c="$(prepare wellMixed wellMixedStep)"
if (cd "$c" && "$py" -c "
from rockice import foam as ff
import numpy as np
n = len(ff.internal_field('0/alpha.granular'))
c = np.full(n, 0.5)
c[: n // 2] = 0.2
ff.write_internal_field('0/Ci', c)" && rockIceFoam > log.rockIceFoam 2>&1)
then
    msg="$(cd "$c" && "$py" -c "
import numpy as np
from rockice import foam as ff
c = np.asarray(ff.internal_field('0.2/Ci'))
print(f'{c.min():.6f} {c.max():.6f}')")"
    if grep -q "Solving for Ci" "$c/log.rockIceFoam" && ! grep -q "C_i equation not solved" "$c/log.rockIceFoam" \
       && awk -v a="${msg% *}" -v b="${msg#* }" 'BEGIN { exit !(a >= 0.2 - 1e-9 && b <= 0.5 + 1e-9 && b - a > 0.1) }'
    then pass "wellMixed with C_i 0.2 below, 0.5 above: C_i equation solved, C_i in [$msg] at 0.2 s"
    else fail "wellMixed with a C_i step: solved $(grep -c 'Solving for Ci' "$c/log.rockIceFoam") times; C_i in [$msg]"
    fi
else
    fail "wellMixed with a C_i step: rockIceFoam failed"; tail -5 "$c/log.rockIceFoam"
fi

# 4-8. Bad input: exit non-zero, the key and the file named, nothing written
bad() {  # label pattern edit...
    local label="$1" pattern="$2" c
    shift 2
    c="$work/bad.$RANDOM"
    cp -r "$work/segregated.orig" "$c"
    (cd "$c" && eval "$@")
    if (cd "$c" && rockIceFoam > log.rockIceFoam 2>&1)
    then
        fail "$label: accepted"
    elif grep -Eq "$pattern" "$c/log.rockIceFoam" && ! ls -d "$c"/0.[0-9]* >/dev/null 2>&1
    then
        pass "$label: rejected ('$(grep -Eo "$pattern" "$c/log.rockIceFoam" | head -1)'), nothing written"
    else
        fail "$label: message or output"; grep -A3 "FATAL" "$c/log.rockIceFoam" | head -6
    fi
}
prepare segregated segregated.orig >/dev/null
bad "segregation without a mixture" "segregation.*granularProperties|segregation needs mixture" \
    'setEntry constant/granularProperties mixture oneSpecies; setEntry constant/granularProperties segregation gray'
bad "unknown segregation model" "Unknown segregation model gray" \
    'setEntry constant/granularProperties segregation gray'
bad "bulk density of the granular phase" "Invalid entry rho 2500 in .*transportProperties" \
    'setEntry constant/transportProperties granular/rho 2500'
bad "missing fluidity field" "cannot find file.*0/G" 'rm 0/G'
bad "C_i outside [0, 1]" "Ci must lie in \[0, 1\]" \
    '"$py" -c "from rockice import foam as ff; c = ff.internal_field(\"0/Ci\"); c[0] = 1.2; ff.write_internal_field(\"0/Ci\", c)"'

# 9. Cost per time step: rockIceFoam one species local against the same
#    viscosity model in Debian's interFoam, same mesh (40 columns), same
#    initial state (a Bagnold-shaped flow), fixed time step, the same
#    face viscosity (interpolated: Debian's interFoam has no face
#    rheology); the cost of the tutorial's faceViscosity faceRheology is
#    printed, not bounded
cost() {  # solver folder [faceViscosity] -> seconds per step over steps 21..120
    local c="$work/$2" fv="${3:-interpolated}"
    rockIceCopyCase "$tut/rock" "$c" || return 1
    (
        cd "$c" || exit 1
        rm -rf 0 && cp -r 0.orig 0
        setEntry constant/granularProperties faceViscosity "$fv"
        sed -i 's/(1 1 48)/(40 1 48)/' system/blockMeshDict
        setEntry system/controlDict adjustTimeStep no
        setEntry system/controlDict deltaT 1e-3
        setEntry system/controlDict endTime 0.12
        setEntry system/controlDict writeInterval 1
        foamDictionary -entry functions -remove system/controlDict >/dev/null 2>&1
        if [ "${1##*/}" = interFoam ]
        then
            printf 'FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }\nsimulationType laminar;\n' \
                > constant/turbulenceProperties
            setEntry system/controlDict libs '("libgranularRheology.so")'
            foamDictionary -entry solvers/pcorrFinal -add \
                '{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }' \
                system/fvSolution >/dev/null
        fi
        blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 || exit 1
        "$py" - <<'PY'
import numpy as np
from rockice import foam as ff
H, nz, nx, dz = 0.1, 48, 40, 0.0025
z = (np.arange(nz*nx)//nx + 0.5)*dz
U = np.zeros((nz*nx, 3)); U[:, 0] = 1.2*(1 - (np.maximum(H - z, 0)/H)**1.5)
ff.write_internal_field("0/U", U)
PY
        "$1" > log.solver 2>&1
    ) || { echo "cost: $1 failed" 1>&2; tail -5 "$c/log.solver" 1>&2; return 1; }
    "$py" - "$c/log.solver" <<'PY'
import sys
from rockice import foam as ff
t, e = ff.log_times(sys.argv[1])
print(f"{(e[119] - e[19])/100:.6f}")
PY
}
best() {  # the fastest of two runs (the machine is shared)
    local a b
    a="$(cost "$1" "$2.a" "${3:-}")" && b="$(cost "$1" "$2.b" "${3:-}")" || return 1
    awk -v a="$a" -v b="$b" 'BEGIN { print (a < b ? a : b) }'
}
tI="$(best "$FOAM_APPBIN/interFoam" interFoam)"
tR="$(best rockIceFoam rockIceFoam)"
tF="$(best rockIceFoam rockIceFoamFace faceRheology)"
if [ -n "$tI" ] && [ -n "$tR" ] \
   && awk -v a="$tR" -v b="$tI" 'BEGIN { exit !(a <= 1.25*b) }'
then pass "one species local: rockIceFoam $tR s/step, interFoam + granular model $tI s/step (1920 cells); rockIceFoam with faceViscosity faceRheology ${tF:-failed} s/step"
else fail "cost per step: rockIceFoam '${tR}', interFoam + granular model '${tI}'"
fi

rm -rf "$work"
finish
