#!/bin/bash
# Mass of the 3D releases (tutorials/chute3D), end to end:
#   1. bodyFittedRelease (body-fitted bed, NGF, segregation sizeDensity) and
#      rockIceRelease (stair-stepped bed, local), the full 2.5 s: the
#      granular volume balances to 1e-4 relative with the outflow counted,
#      at most 0.1 % of it leaves through the atmosphere, alpha.granular
#      stays in [0, 1] (1e-6) after every time step (massCheck.py);
#   2. a scene with no granular material (bodyFittedRelease's mesh and
#      dictionaries, alpha.granular 0 everywhere): the run goes on to its
#      end time and reports an ice fraction of 0.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
tut="$ROCKICE_PROJECT/tutorials/chute3D"
work="$(mktemp -d)"

# the cases find ../chuteMesh.py, ../frontIce.py, ../plotFront.py and
# ../rockIceRelease beside them
for f in chuteMesh.py frontIce.py plotFront.py massCheck.py
do
    cp "$tut/$f" "$work/"
done
rockIceCopyCase "$tut/rockIceRelease" "$work/rockIceRelease" || exit 1

# 1. Mass
for name in bodyFittedRelease rockIceRelease
do
    c="$work/$name"
    [ -d "$c" ] || rockIceCopyCase "$tut/$name" "$c" || { fail "$name: copy"; continue; }
    opt=""
    [ "$name" = rockIceRelease ] && opt="-np 1"
    if ! (cd "$c" && ./Allrun $opt > log.Allrun 2>&1)
    then
        fail "$name: Allrun failed"; tail -20 "$c/log.Allrun"; continue
    fi
    if out="$($py "$work/massCheck.py" "$c" --maxOutflow 1e-3 --maxImbalance 1e-4 --alphaTol 1e-6)"
    then
        pass "$name: $out"
    else
        fail "$name: $out"
    fi
done

# 2. No granular material
c="$work/empty"
rockIceCopyCase "$tut/bodyFittedRelease" "$c" || exit 1
(
    cd "$c" || exit 1
    rm -rf 0 && cp -r 0.orig 0
    $py ../chuteMesh.py . > log.chuteMesh 2>&1 && blockMesh > log.blockMesh 2>&1 \
    && postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1 \
    && $py ../frontIce.py . --writeNormal n > log.writeNormal 2>&1
) || fail "empty scene: set-up"
setEntry "$c/system/controlDict" endTime 0.05
if (cd "$c" && rockIceFoam > log.rockIceFoam 2>&1) && grep -q "^End" "$c/log.rockIceFoam"
then
    reports="$(grep -c 'Ice volume fraction of the granular phase = 0 ' "$c/log.rockIceFoam")"
    others="$(grep 'Ice volume fraction of the granular phase = ' "$c/log.rockIceFoam" \
        | grep -vc 'granular phase = 0 ')"
    if [ "$reports" -gt 0 ] && [ "$others" -eq 0 ]
    then
        pass "empty scene: ran to t = 0.05 s, $reports reports of ice fraction 0, none other"
    else
        fail "empty scene: $reports reports of 0, $others others"
    fi
else
    fail "empty scene: rockIceFoam did not finish"; tail -10 "$c/log.rockIceFoam"
fi

rm -rf "$work"
finish
