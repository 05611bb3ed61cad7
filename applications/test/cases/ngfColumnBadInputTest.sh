#!/bin/bash
# ngfColumn on malformed input: each must stop with a non-zero exit, an
# error that names the offending key (or table line) and the file, and no
# profile file left behind.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

src="$ROCKICE_PROJECT/tutorials/ngfColumn/segregatedCreep"
props=constant/granularProperties
column=system/ngfColumnDict

# badCase NAME FILE-TO-NAME "PATTERN..." -- edit commands (eval'd in the case)
badCase() {
    local name="$1" file="$2" pattern="$3"
    shift 3
    local c
    c="$(copyCase "$src")"
    (cd "$c" && eval "$*") || { fail "$name: could not prepare the case"; return; }
    local out rc
    out="$(ngfColumn -case "$c" 2>&1)"
    rc=$?
    local why=""
    [ "$rc" -ne 0 ] || why="exit status 0"
    echo "$out" | grep -q -- "$file" || why="$why; file '$file' not named"
    echo "$out" | grep -q -E -- "$pattern" || why="$why; '$pattern' not named"
    if ls "$c/postProcessing/ngfColumn/"* >/dev/null 2>&1
    then
        why="$why; output left behind"
    fi
    if [ -z "$why" ]
    then
        pass "$name (exit $rc)"
    else
        fail "$name: ${why#; }"
        echo "$out" | tail -12 | sed 's/^/      | /'
    fi
    rm -rf "$(dirname "$c")"
}

badCase "mu1 >= mu2"            granularProperties "muI.rockRock.mu2" \
    "setEntry $props muI/rockRock/mu2 0.3"
badCase "missing I0"            granularProperties "I0" \
    "foamDictionary -entry muI/iceIce/I0 -remove $props >/dev/null"
badCase "negative I0"           granularProperties "I0" \
    "setEntry $props muI/rockIce/I0 -0.1"
badCase "misspelled rheology"   granularProperties "nonLocl" \
    "setEntry $props rheology nonLocl"
badCase "misspelled mixture"    granularProperties "contactProb" \
    "setEntry $props mixture contactProb"
badCase "negative diameter"     granularProperties "\bd\b" \
    "setEntry $props species/ice/d -0.005"
badCase "zero density"          granularProperties "rho" \
    "setEntry $props species/rock/rho 0"
badCase "phi above one"         granularProperties "phi" \
    "setEntry $props phi 1.5"
badCase "negative lambda"       granularProperties "lambda" \
    "setEntry $props nonLocalCoeffs/lambda -0.4"
badCase "misspelled lambda"     granularProperties "lamda.*did you mean 'lambda'" \
    "foamDictionary -entry nonLocalCoeffs/lamda -add 0.4 $props >/dev/null"
badCase "missing species entry" granularProperties "ice" \
    "foamDictionary -entry species/ice -remove $props >/dev/null"
badCase "wrong type for mu1"    granularProperties "mu1" \
    "setEntry $props muI/rockRock/mu1 rough"
badCase "no granularProperties" granularProperties "Cannot open" \
    "rm $props"
badCase "C_i above one"         ngfColumnDict "below" \
    "setEntry $column concentration/below 1.2"
badCase "slope above 90 deg"    ngfColumnDict "theta" \
    "setEntry $column theta 95"
badCase "missing H"             ngfColumnDict "\bH\b" \
    "foamDictionary -entry H -remove $column >/dev/null"
badCase "one cell"              ngfColumnDict "nCells" \
    "setEntry $column nCells 1"
badCase "richardson not a switch" ngfColumnDict "richardson" \
    "setEntry $column richardson maybe"
badCase "unknown mesh"          ngfColumnDict "graded" \
    "setEntry $column mesh graded"
badCase "unknown profile type"  ngfColumnDict "linear" \
    "setEntry $column concentration/type linear"
badCase "missing table file"    CiProfile "Cannot open" \
    "setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
badCase "NaN in table"          CiProfile "line 3" \
    "printf '0 0.3\n0.05 0.3\n0.06 nan\n0.1 0.95\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
badCase "malformed table line"  CiProfile "line 2" \
    "printf '0 0.3\n0.05 abc\n0.1 0.95\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
badCase "table C_i above one"   CiProfile "entry 2" \
    "printf '0 0.3\n0.05 1.3\n0.1 0.95\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
badCase "table z not increasing" CiProfile "entry 3" \
    "printf '0 0.3\n0.05 0.4\n0.05 0.95\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
badCase "empty table"           CiProfile "empty" \
    "printf '# nothing\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
# a table must reach within one row spacing of 0 and of H (0.1 m here)
badCase "table short of H"      CiProfile "covers z" \
    "printf '0 0.3\n0.02 0.4\n0.05 0.5\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'"
badCase "normalised table above the base" CiProfile "covers z" \
    "printf '0.3 0.2\n0.4 0.3\n1 0.9\n' > constant/CiProfile; setEntry $column concentration/type table; setEntry $column concentration/file '\"constant/CiProfile\"'; setEntry $column concentration/normalised true"

# and a table at the centres of ten slabs of [0, H] is accepted
c="$(copyCase "$src")"
(
    cd "$c" && for k in 0 1 2 3 4 5 6 7 8 9; do echo "0.0$k""5 0.$k"; done > constant/CiProfile \
    && setEntry $column concentration/type table && setEntry $column concentration/file '"constant/CiProfile"'
) && if ngfColumn -case "$c" > "$c/log.ngfColumn" 2>&1
then
    pass "a table at slab centres (first row half a spacing above 0, last half a spacing below H) runs"
else
    fail "a table at slab centres was refused"; tail -8 "$c/log.ngfColumn"
fi
rm -rf "$(dirname "$c")"

finish
