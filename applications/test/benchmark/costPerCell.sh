#!/bin/bash
# Cost per cell per time step, side by side on one mesh:
#   1. Debian's interFoam, Newtonian granular phase (nu 0.1 m2/s)
#   2. rockIceFoam, local mu(I), one species (rock)
#   3. rockIceFoam, local mu(I), contact-probability mixture (C_i field)
#   4. rockIceFoam, NGF, contact-probability mixture (C_i and G fields)
# on the chute3D mesh (tutorials/chute3D/rockIceRelease, axis-aligned cells),
# from the released mass, a fixed time step of 1e-3 s, 100 steps; the cost is
# (ExecutionTime(step 100) - ExecutionTime(step 20))/(80 nCells), the
# fastest of two runs (the machine is shared). Serial, one run at a time.
#
#     applications/test/benchmark/costPerCell.sh [steps]
set -u
: "${ROCKICE_PROJECT:=$(cd "$(dirname "$0")/../../.." && pwd -P)}"
. "$ROCKICE_PROJECT/etc/bashrc" >/dev/null || exit 1
py=/usr/bin/python3
steps="${1:-100}"
work="$(mktemp -d)"
src="$ROCKICE_PROJECT/tutorials/chute3D/rockIceRelease"

# The mesh and initial fields, once
base="$work/base"
rockIceCopyCase "$src" "$base" || exit 1
(
    cd "$base" || exit 1
    rm -rf 0 && cp -r 0.orig 0
    blockMesh > log.blockMesh 2>&1 &&
    topoSet -dict system/topoSetDict.bed > log.topoSet.bed 2>&1 &&
    subsetMesh -overwrite fluid -patch bed > log.subsetMesh.bed 2>&1 &&
    topoSet -dict system/topoSetDict.band > log.topoSet.band 2>&1 &&
    subsetMesh -overwrite band -patch atmosphere > log.subsetMesh.band 2>&1 &&
    setFields > log.setFields 2>&1
) || { echo "mesh set-up failed" 1>&2; exit 1; }
nCells="$(checkMesh -case "$base" 2>/dev/null | sed -n 's/^ *cells: *//p')"

variant() {  # name -> case folder prepared for that variant
    local c="$work/$1"
    rm -rf "$c"
    cp -r "$base" "$c"
    foamDictionary -entry adjustTimeStep -set no "$c/system/controlDict" >/dev/null
    foamDictionary -entry deltaT -set 1e-3 "$c/system/controlDict" >/dev/null
    foamDictionary -entry endTime -set "$(awk -v n="$steps" 'BEGIN { print n*1e-3 }')" \
        "$c/system/controlDict" >/dev/null
    foamDictionary -entry writeInterval -set 100 "$c/system/controlDict" >/dev/null
    foamDictionary -entry functions -remove "$c/system/controlDict" >/dev/null
    local gp="$c/constant/granularProperties"
    case "$1" in
    interFoamNewtonian)
        foamDictionary -entry granular -set \
            '{ transportModel Newtonian; nu 0.1; rho 1500; }' \
            "$c/constant/transportProperties" >/dev/null
        printf 'FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }\nsimulationType laminar;\n' \
            > "$c/constant/turbulenceProperties"
        foamDictionary -entry solvers/pcorr -add \
            '{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }' \
            "$c/system/fvSolution" >/dev/null
        foamDictionary -entry solvers/pcorrFinal -add \
            '{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }' \
            "$c/system/fvSolution" >/dev/null
        rm -f "$c/0/Ci"
        ;;
    localOneSpecies)
        foamDictionary -entry mixture -set oneSpecies "$gp" >/dev/null
        rm -f "$c/0/Ci"
        ;;
    localMixture)
        ;;
    ngfMixture)
        foamDictionary -entry rheology -set nonLocal "$gp" >/dev/null
        foamDictionary -entry 'interpolationSchemes/interpolate(nu1)' -set harmonic \
            "$c/system/fvSchemes" >/dev/null
        for G in G GFinal
        do
            foamDictionary -entry "solvers/$G" -add \
                '{ solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }' \
                "$c/system/fvSolution" >/dev/null
        done
        sed -e 's/object      Ci;/object      G;/' \
            -e 's/\[0 0 0 0 0 0 0\]/[0 0 -1 0 0 0 0]/' "$c/0.orig/Ci" > "$c/0/G"
        "$py" - "$c/0/G" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s = re.sub(r"internalField\s+[^;]*;", "internalField   uniform 0;", s, count=1, flags=re.S)
s = re.sub(r'"\(bed\|back\|end\|sides\)"\s*\{[^}]*\}',
           '"(bed|back|end)" { type fixedValue; value uniform 0; }\n    sides { type zeroGradient; }', s)
s = re.sub(r"atmosphere\s*\{[^}]*\}", "atmosphere { type zeroGradient; }", s)
open(p, "w").write(s)
PY
        ;;
    esac
    echo "$c"
}

cost() {  # solver case -> seconds per step
    (cd "$2" && "$1" > log.solver 2>&1) || { echo "$1 failed in $2" 1>&2; tail -5 "$2/log.solver" 1>&2; return 1; }
    "$py" - "$2/log.solver" <<'PY'
import sys
t = [float(l.split()[2]) for l in open(sys.argv[1]) if l.startswith("ExecutionTime = ")]
print(f"{(t[-1] - t[19])/(len(t) - 20):.6f}")
PY
}

printf '%-22s %12s %16s %8s\n' variant "s/step" "us/(cell step)" ratio
ref=""
for v in interFoamNewtonian localOneSpecies localMixture ngfMixture
do
    solver=rockIceFoam
    [ "$v" = interFoamNewtonian ] && solver="$FOAM_APPBIN/interFoam"
    best=""
    for k in 1 2
    do
        c="$(variant "$v")"
        t="$(cost "$solver" "$c")" || continue
        best="$(awk -v a="$t" -v b="${best:-1e30}" 'BEGIN { print (a < b ? a : b) }')"
    done
    [ -n "$best" ] || { printf '%-22s failed\n' "$v"; continue; }
    [ -n "$ref" ] || ref="$best"
    awk -v v="$v" -v t="$best" -v n="$nCells" -v r="$ref" \
        'BEGIN { printf "%-22s %12.5f %16.3f %8.2f\n", v, t, 1e6*t/n, t/r }'
done
echo "($nCells cells, $steps steps of 1e-3 s, fastest of two runs)"
rm -rf "$work"
