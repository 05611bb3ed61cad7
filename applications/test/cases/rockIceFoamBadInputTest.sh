#!/bin/bash
# Bad input to rockIceFoam's case dictionaries and schemes: each
# malformed input, made on a meshed copy of tutorials/chute2D/segregated
# (NGF mixture) or rock (one species), must make rockIceFoam
#   - exit non-zero,
#   - name the key (or the field) and the file in its error message,
#   - leave no new time folder (and no postProcessing output).
# Prints one line per input (PASS/FAIL, the input, the message that decided
# it) and 'N passed, N failed'; a documented gap prints a KNOWN line.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
tut="$ROCKICE_PROJECT/tutorials/chute2D"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

prepare() {  # tutorial -> meshed case with initial fields in $work/$1.orig
    local c="$work/$1.orig"
    rockIceCopyCase "$tut/$1" "$c" || return 1
    (
        cd "$c" || exit 1
        rm -rf 0 && cp -r 0.orig 0
        setEntry system/controlDict endTime 0.1
        setEntry system/controlDict writeInterval 0.1
        blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1
    ) || { echo "prepare: $1 failed" 1>&2; exit 1; }
}
prepare segregated
prepare rock

# bad base label keyPattern filePattern edit...
bad() {
    local base="$1" label="$2" key="$3" file="$4" c
    shift 4
    c="$work/bad.$nPass.$nFail"
    rm -rf "$c" && cp -r "$work/$base.orig" "$c"
    if ! (cd "$c" && eval "$@") > "$c/log.edit" 2>&1
    then
        fail "$label: the edit failed ($(tail -1 "$c/log.edit"))"; return
    fi
    local rc=0
    { (cd "$c" && timeout 60 rockIceFoam > log.rockIceFoam 2>&1); } 2>/dev/null || rc=$?
    local msg
    msg="$(grep -v '^\s*$' "$c/log.rockIceFoam" | sed -n '/FOAM FATAL/,/FOAM exiting/p' \
           | grep -v 'FOAM FATAL\|FOAM exiting\|From \|in file\|^\s*$' | tr -s ' ' | head -3 | paste -sd' ')"
    local left
    left="$(cd "$c" && ls -d [0-9]* 2>/dev/null | grep -Ex '[0-9.e+-]+' | grep -vx 0; \
            ls -d postProcessing 2>/dev/null)"
    if [ -n "${KNOWN_GAP:-}" ] && [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && [ -z "$left" ] \
       && ! grep -Eq -- "$file" "$c/log.rockIceFoam"
    then
        # a documented gap: rejected, nothing written, but the file is not
        # named; printed, not counted (see the comment at the call)
        printf 'KNOWN %s: exit %s, nothing written, %s not named: %s\n' \
            "$label" "$rc" "$file" "${msg:0:120}"
    elif [ "$rc" -eq 0 ]
    then
        fail "$label: accepted (exit 0)"
    elif [ "$rc" -eq 124 ]
    then
        fail "$label: hung (killed after 60 s)"
    elif ! grep -Eq -- "$key" "$c/log.rockIceFoam"
    then
        fail "$label: exit $rc, key /$key/ not named: $msg"
    elif ! grep -Eq -- "$file" "$c/log.rockIceFoam"
    then
        fail "$label: exit $rc, file /$file/ not named: $msg"
    elif [ -n "$left" ]
    then
        fail "$label: exit $rc, output left: $(echo $left)"
    else
        pass "$label: exit $rc, '${msg:0:150}'"
    fi
}

gp=constant/granularProperties
tp=constant/transportProperties
setCi='"$py" -c "import sys; from rockice import foam as ff; c = ff.internal_field(\"0/Ci\"); c[sys.argv[1:2] and int(sys.argv[1]) or 0] = float(sys.argv[2]); ff.write_internal_field(\"0/Ci\", c)"'

# transportProperties
bad segregated "transportModel misspelled (granualr)" "granualr" "transportProperties" \
    "setEntry $tp granular/transportModel granualr"
bad segregated "granular phase with transportModel Newtonian" "transportModel granular" "transportProperties" \
    "setEntry $tp granular/transportModel Newtonian; foamDictionary -entry granular/nu -add 1e-3 $tp"
bad segregated "granular rho missing" "rho" "transportProperties" \
    "foamDictionary -entry granular/rho -remove $tp"

# granularProperties
bad segregated "phi = 0 (solid fraction must be > 0)" "phi" "granularProperties" \
    "setEntry $gp phi 0"
bad segregated "species block missing" "species" "granularProperties" \
    "foamDictionary -entry species -remove $gp"
bad segregated "phi = 1.5 (out of (0, 1])" "phi" "granularProperties" \
    "setEntry $gp phi 1.5"
bad segregated "rock d = -0.005" "species.rock.d|\\bd\\b" "granularProperties" \
    "setEntry $gp species/rock/d -0.005"
bad segregated "rockRock mu1 = 0.8 >= mu2 = 0.74" "mu1|mu2" "granularProperties" \
    "setEntry $gp muI/rockRock/mu1 0.8"
bad segregated "iceIce I0 = -0.147" "I0" "granularProperties" \
    "setEntry $gp muI/iceIce/I0 -0.147"
bad segregated "rockIce law missing" "rockIce" "granularProperties" \
    "foamDictionary -entry muI/rockIce -remove $gp"
bad segregated "lambda = -0.4" "lambda" "granularProperties" \
    "setEntry $gp nonLocalCoeffs/lambda -0.4"
bad segregated "rheology misspelled (nonlocal)" "nonlocal" "granularProperties" \
    "setEntry $gp rheology nonlocal"
bad segregated "nonLocalCoeffs key misspelled (lamda): the nearest key named" "lamda.*did you mean 'lambda'" "granularProperties" \
    "foamDictionary -entry nonLocalCoeffs/lamda -add 0.4 $gp"
bad segregated "nonLocalCoeffs missing for rheology nonLocal" "nonLocalCoeffs|lambda" "granularProperties" \
    "foamDictionary -entry nonLocalCoeffs -remove $gp"
bad rock "an entry in localCoeffs (the local rheology has none)" "lambda.*takes no entries" "granularProperties" \
    "foamDictionary -entry localCoeffs -add '{ lambda 0.4; }' $gp"
bad segregated "unknown mixture (contactProb)" "contactProb" "granularProperties" \
    "setEntry $gp mixture contactProb"
bad segregated "unknown segregation model (grayThornton)" "grayThornton" "granularProperties" \
    "setEntry $gp segregation grayThornton"
bad segregated "regularisation pMin = -1" "pMin" "granularProperties" \
    "setEntry $gp regularisation/pMin -1"
bad segregated "muEpsilon 0.5 >= mu2 - mu1" "muEpsilon" "granularProperties" \
    "setEntry $gp regularisation/muEpsilon 0.5"
bad rock "one species: species granite" "granite" "granularProperties" \
    "setEntry $gp oneSpeciesCoeffs/species granite"
bad rock "faceViscosity misspelled (faceRheolgy)" "faceViscosity" "granularProperties" \
    "setEntry $gp faceViscosity faceRheolgy"
bad segregated "faceViscosity faceRheology with rheology nonLocal" "faceViscosity" "granularProperties" \
    "foamDictionary -entry faceViscosity -add faceRheology $gp"

# Fields
bad rock "mixture without a Ci field" "Ci" "0/Ci" \
    "setEntry $gp mixture contactProbability"
bad segregated "Ci = 1.5 uniform in 0/Ci" "Ci" "0/Ci" \
    "setEntry 0/Ci internalField 'uniform 1.5'"
bad segregated "Ci = -0.01 in one cell of 0/Ci" "Ci" "0/Ci" \
    "$setCi 3 -0.01"
bad segregated "NGF without a G field" "0/G" "0/G" "rm 0/G"
bad segregated "alpha.granular = 1.5 uniform in 0/alpha.granular" "alpha.granular" "0/alpha.granular" \
    "foamDictionary 0/alpha.granular -entry internalField -set 'uniform 1.5'"
bad segregated "alpha.granular = -0.3 uniform in 0/alpha.granular" "alpha.granular" "0/alpha.granular" \
    "foamDictionary 0/alpha.granular -entry internalField -set 'uniform -0.3'"
bad segregated "G = -1 uniform in 0/G" "G must be >= 0" "0/G" \
    "foamDictionary 0/G -entry internalField -set 'uniform -1'"

# constant/g
bad segregated "g with two components" "value|g" "constant/g" \
    "setEntry constant/g value '(2.7 -9.43)'"
bad segregated "g without value" "value" "constant/g" \
    "foamDictionary -entry value -remove constant/g"
bad segregated "g with the dimensions of a velocity" "dimensions" "constant/g" \
    "setEntry constant/g dimensions '[0 1 -1 0 0 0 0]'"

# misspelt keys would be ignored and their defaults used
bad segregated "misspelt key phii in granularProperties" "Unknown entry 'phii' .*did you mean 'phi'" "$gp" \
    "sed -i 's/^phi /phii /' $gp"
bad segregated "misspelt key mu in a contact law" "Unknown entry 'mu'" "$gp" \
    "sed -i 's/mu1 0.38;/mu 0.38;/' $gp"
bad segregated "misspelt key pmin in regularisation" "Unknown entry 'pmin'" "$gp" \
    "sed -i 's/pMin /pmin /' $gp"
bad segregated "viscosityAlpha 0" "viscosityAlpha" "$gp" \
    "sed -i 's/^phi /viscosityAlpha 0;\\nphi /' $gp"
bad segregated "viscosityAlpha 1.5" "viscosityAlpha" "$gp" \
    "sed -i 's/^phi /viscosityAlpha 1.5;\\nphi /' $gp"

# system/fvSchemes: C_i is bounded only with upwind face values
bad segregated "div(alphaPhi,Ci) Gauss linear" "div\(alphaPhi,Ci\)" "system/fvSchemes" \
    "setEntry system/fvSchemes 'divSchemes/div(alphaPhi,Ci)' 'Gauss linear'"

finish
