#!/bin/bash
# ngfColumn -batch: the columns of a batch dictionary (a column as it is,
# overrides, sweeps, a second case, a C_i profile, Richardson) equal the
# single-case runs of the same binary exactly, dataset by dataset; bad batch
# input stops with a non-zero exit, an error naming the key and the file,
# and no batch file (nor its temporary) left behind.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
src="$ROCKICE_PROJECT/tutorials/ngfColumn/segregatedCreep"

c="$(copyCase "$src")"
root="$(dirname "$c")"
# A second case: well mixed, uniform C_i
w="$root/wellMixed"
rockIceCopyCase "$src" "$w" >/dev/null
setEntry "$w/constant/granularProperties" species/ice/d 0.005
setEntry "$w/system/ngfColumnDict" concentration/type uniform
setEntry "$w/system/ngfColumnDict" concentration/value 0.5
# The same C_i profile as the batch's override, as a case
s="$root/stepBelow"
rockIceCopyCase "$src" "$s" >/dev/null
setEntry "$s/system/ngfColumnDict" concentration/below 0.95
setEntry "$s/system/ngfColumnDict" concentration/above 0.3

cat > "$c/system/testBatch" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object testBatch; }
output "postProcessing/test/batch.h5";
columns
{
    asIs { }
    sweep { theta (16 20); lambda (0 0.4); nCells (57 400); }
    mixed { case "../wellMixed"; nCells 1131; theta 20; }
    profile { concentration { type step; zStep 0.05; below 0.95; above 0.3; } }
    extrapolated { nCells 40; richardson true; }
    steep { theta 40; }
}
DICT

# Single runs: group name, case, options
single() {
    local group="$1" case="$2"
    shift 2
    ngfColumn -case "$case" -quiet -output "postProcessing/single/$group" "$@" >/dev/null 2>&1
}
ok=1
single asIs "$c" || ok=0
k=0
for th in 16 20; do for la in 0 0.4; do for n in 57 400; do
    single "sweep_$k" "$c" -theta $th -lambda $la -nCells $n || ok=0
    k=$((k + 1))
done; done; done
single mixed "$w" -nCells 1131 -theta 20 || ok=0
single profile "$s" || ok=0
single extrapolated "$c" -nCells 40 -richardson || ok=0
# (steep: no steady state, exit 2; nothing to compare but the status)

if [ $ok -eq 1 ] && out="$(ngfColumn -case "$c" -batch system/testBatch 2>&1)"
then
    if "$py" - "$c" "$w" "$s" <<'PY'
import sys, h5py, numpy as np
c, w, s = sys.argv[1:4]
cases = {"mixed": w, "profile": s}
with h5py.File(c + "/postProcessing/test/batch.h5") as f:
    groups = sorted(f.keys())
    expect = sorted(["asIs", "mixed", "profile", "extrapolated", "steep"]
                    + [f"sweep_{k}" for k in range(8)])
    assert groups == expect, groups
    for g in expect:
        if g == "steep":
            assert len(f[g].keys()) == 0
            assert b"no steady state" in f[g].attrs["status"]
            continue
        with h5py.File(cases.get(g, c) + f"/postProcessing/single/{g}/profile.h5") as p:
            for k in p["profile"]:
                a, b = f[g][k][:], p["profile"][k][:]
                assert a.shape == b.shape and np.array_equal(a, b), (g, k)
            for k in ("theta_deg", "lambda", "nCells", "status", "richardson"):
                assert f[g].attrs[k] == p.attrs[k], (g, k, f[g].attrs[k], p.attrs[k])
    assert f["sweep_5"].attrs["theta_deg"] == b"20" and f["sweep_5"].attrs["lambda"] == b"0" \
        and f["sweep_5"].attrs["nCells"] == b"400"
print("13 groups equal to the single runs")
PY
    then pass "batch groups equal the single-case runs exactly (as is, sweep, second case, C_i profile, Richardson, no steady state)"
    else fail "batch against single runs"
    fi
else
    fail "single runs or batch failed"; echo "$out" | tail -8
fi

# badBatch NAME "PATTERN" BATCH-TEXT: non-zero exit, the pattern and the
# batch file named, no output
badBatch() {
    local name="$1" pattern="$2" text="$3"
    local b="$c/system/badBatch"
    rm -rf "$c/postProcessing/bad"
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object badBatch; }\noutput "postProcessing/bad/batch.h5";\n%s\n' "$text" > "$b"
    local out rc why=""
    out="$(ngfColumn -case "$c" -batch system/badBatch 2>&1)"; rc=$?
    [ $rc -ne 0 ] || why="exit status 0"
    echo "$out" | grep -q "badBatch" || why="$why; file not named"
    echo "$out" | grep -q -E -- "$pattern" || why="$why; '$pattern' not named"
    if ls "$c/postProcessing/bad/"* >/dev/null 2>&1; then why="$why; output left behind"; fi
    if [ -z "$why" ]; then pass "bad batch: $name (exit $rc)"
    else fail "bad batch: $name: ${why#; }"; echo "$out" | tail -8 | sed 's/^/      | /'
    fi
}
badBatch "missing columns"        "columns"  ""
badBatch "theta out of range"     "theta"    "columns { a { theta (16 95); } }"
badBatch "negative lambda"        "lambda"   "columns { a { lambda -0.4; } }"
badBatch "nCells not an integer"  "nCells"   "columns { a { nCells (100 150.5); } }"
badBatch "nCells too small"       "nCells"   "columns { a { nCells 1; } }"
badBatch "unknown key"            "thetas"   "columns { a { thetas 16; } }"
badBatch "entry not a dictionary" "\\ba\\b"  "columns { a 16; }"
badBatch "C_i out of range"       "value"    "columns { a { concentration { type uniform; value 1.5; } } }"
badBatch "empty list"             "nCells"   "columns { a { nCells (); } }"
badBatch "good then bad column"   "theta"    "columns { good { } bad { theta 0; } }"

# A bad entry in a listed case's own dictionary: that file is named
setEntry "$w/system/ngfColumnDict" H -0.1
rm -rf "$c/postProcessing/bad"
printf 'FoamFile { version 2.0; format ascii; class dictionary; object badBatch; }\noutput "postProcessing/bad/batch.h5";\ncolumns { good { } other { case "../wellMixed"; } }\n' > "$c/system/badBatch"
out="$(ngfColumn -case "$c" -batch system/badBatch 2>&1)"; rc=$?
if [ $rc -ne 0 ] && echo "$out" | grep -q "wellMixed/system/ngfColumnDict" \
   && echo "$out" | grep -q -w "H" && ! ls "$c/postProcessing/bad/"* >/dev/null 2>&1
then pass "bad H in a listed case: its ngfColumnDict and H named, nothing written (exit $rc)"
else fail "bad H in a listed case (rc $rc)"; echo "$out" | tail -8
fi

rm -rf "$root"
finish
