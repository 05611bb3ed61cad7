#!/bin/bash
# Cost per cell per time step, side by side on one mesh:
#   1. Debian's interFoam, Newtonian granular phase (nu 0.1 m2/s)
#   2. rockIceFoam, local mu(I), one species (rock)
#   3. rockIceFoam, local mu(I), contact-probability mixture (C_i field)
#   4. rockIceFoam, NGF, contact-probability mixture (C_i and G fields)
#   5. rockIceFoam, NGF, mixture, segregation sizeDensity (the closure of
#      tutorials/chute3D/bodyFittedRelease, along -g)
#   6. the same as 5 on 2 MPI ranks (decomposePar, scotch or hierarchical)
# on the chute3D mesh (tutorials/chute3D/rockIceRelease, axis-aligned cells),
# from the released mass, a fixed time step of 1e-3 s, 100 steps; the cost is
# (ExecutionTime(step 100) - ExecutionTime(step 20))/(80 nCells), the
# median of three runs, one run at a time; the load average before each
# variant and the largest resident set size (per rank) are printed.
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
    ngfMixture|ngfSegregation|ngfSegregation2)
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
        if [ "$1" != ngfMixture ]
        then
            sed -n '/^sizeDensityCoeffs/,/^}/p' \
                "$ROCKICE_PROJECT/tutorials/chute3D/bodyFittedRelease/constant/sizeDensityCoeffs" \
                | sed '/directionField/d' > "$c/constant/sizeDensityCoeffs"
            sed -i 's/^segregation *none;.*/segregation sizeDensity;\n#include "sizeDensityCoeffs"/' "$gp"
            grep -q '^segregation sizeDensity;' "$gp" || echo "variant $1: segregation not switched on" 1>&2
            foamDictionary -entry libs -add '("libgranularSegregation.so")' \
                "$c/system/controlDict" >/dev/null
        fi
        if [ "$1" = ngfSegregation2 ]
        then
            foamDictionary -entry numberOfSubdomains -set 2 "$c/system/decomposeParDict" >/dev/null
            foamDictionary -entry coeffs/n -set "(2 1 1)" "$c/system/decomposeParDict" >/dev/null
            decomposePar -case "$c" > "$c/log.decomposePar" 2>&1 || echo "decomposePar failed" 1>&2
        fi
        ;;
    esac
    echo "$c"
}

cost() {  # solver case [np] -> seconds per step; largest RSS [kB] in $2/rss
    local run=("$1")
    if [ "${3:-1}" -gt 1 ]
    then
        [ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
        run=(mpirun -np "$3" -x WM_PROJECT_DIR -x LD_LIBRARY_PATH "$1" -parallel)
    fi
    (cd "$2" && /usr/bin/time -f "%M" -o rss "${run[@]}" > log.solver 2>&1) \
        || { echo "$1 failed in $2" 1>&2; tail -5 "$2/log.solver" 1>&2; return 1; }
    "$py" - "$2/log.solver" <<'PY'
import sys
t = [float(l.split()[2]) for l in open(sys.argv[1]) if l.startswith("ExecutionTime = ")]
print(f"{(t[-1] - t[19])/(len(t) - 20):.6f}")
PY
}

printf '%-22s %12s %16s %8s %10s %12s\n' variant "s/step" "us/(cell step)" ratio "RSS [MB]" "load avg"
ref=""
for v in interFoamNewtonian localOneSpecies localMixture ngfMixture ngfSegregation ngfSegregation2
do
    solver=rockIceFoam
    np=1
    [ "$v" = interFoamNewtonian ] && solver="$FOAM_APPBIN/interFoam"
    [ "$v" = ngfSegregation2 ] && np=2
    load="$(cut -d' ' -f1 /proc/loadavg)"
    times=()
    rss=0
    for k in 1 2 3
    do
        c="$(variant "$v")"
        t="$(cost "$solver" "$c" "$np")" || continue
        times+=("$t")
        r="$(tail -1 "$c/rss")"
        [ "$r" -gt "$rss" ] && rss="$r"
        rm -rf "$c"
    done
    [ "${#times[@]}" -gt 0 ] || { printf '%-22s failed\n' "$v"; continue; }
    med="$(printf '%s\n' "${times[@]}" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1)/2] : 0.5*(a[NR/2] + a[NR/2 + 1])) }')"
    [ -n "$ref" ] || ref="$med"
    awk -v v="$v" -v t="$med" -v n="$nCells" -v r="$ref" -v m="$rss" -v l="$load" \
        'BEGIN { printf "%-22s %12.5f %16.3f %8.2f %10.1f %12s\n", v, t, 1e6*t/n, t/r, m/1024, l }'
done
echo "($nCells cells, $steps steps of 1e-3 s, median of three runs; ngfSegregation2: 2 MPI ranks,"
echo " its time is the master rank's ExecutionTime, which MPI's busy waiting keeps at the wall time;"
echo " RSS: the largest resident set of one process)"
echo "machine: $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
rm -rf "$work"
