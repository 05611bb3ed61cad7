# Shared helpers of the end-to-end case tests (sourced, not run by ctest:
# the test glob in CMakeLists.txt takes *Test.sh only)
set -u
: "${ROCKICE_PROJECT:?ROCKICE_PROJECT must be set (ctest sets it)}"
. "$ROCKICE_PROJECT/etc/bashrc" >/dev/null || exit 1

nPass=0
nFail=0

pass() { nPass=$((nPass + 1)); printf 'PASS  %s\n' "$*"; }
fail() { nFail=$((nFail + 1)); printf 'FAIL  %s\n' "$*"; }

# A fresh copy of a case in a temporary folder; prints the folder
copyCase() {
    local dst
    dst="$(mktemp -d)/$(basename "$1")"
    cp -r "$1" "$dst"
    rm -rf "$dst/postProcessing" "$dst"/log.*
    echo "$dst"
}

# Set KEY to VALUE in a dictionary file with foamDictionary
setEntry() {
    foamDictionary -entry "$2" -set "$3" "$1" >/dev/null 2>&1 \
        || { echo "setEntry: cannot set $2 in $1" 1>&2; return 1; }
}

finish() {
    echo "$nPass passed, $nFail failed"
    [ "$nFail" -eq 0 ]
}
