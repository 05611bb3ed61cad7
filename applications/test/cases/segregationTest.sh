#!/bin/bash
#------------------------------------------------------------------------------
# End-to-end tests of segregation (issue 6):
#   - segregatingColumn (1D transient segregation with the quasi-steady NGF
#     shear) on tutorials/segregatingColumn/wellMixedR1: a well-mixed start
#     ends segregated (ice up, R = 1), the velocity profile sharpens, the
#     files are written, t_seg is reported;
#   - bad closure input: an error naming the key, exit non-zero, nothing
#     written;
# The unit tests of the closures and of the 1D solver are Test-segregation.
#------------------------------------------------------------------------------
. "$(dirname "$0")/testFunctions.sh"
PY="${ROCKICE_PYTHON:-/usr/bin/python3}"
CASES="$(cd "$(dirname "$0")" && pwd)"

# --- segregatingColumn -----------------------------------------------------
c="$(copyCase "$ROCKICE_PROJECT/tutorials/segregatingColumn/wellMixedR1")"
if segregatingColumn -case "$c" -endTime 20 > "$c/log" 2>&1
then
    pass "segregatingColumn runs (R = 1, C_i 0.5, 20 deg, 20 s)"
else
    fail "segregatingColumn runs"; tail -5 "$c/log"
fi
out="$c/postProcessing/segregatingColumn"
if [ -f "$out/timeseries.csv" ] && [ -f "$out/profile.csv" ]
then
    pass "timeseries.csv and profile.csv written"
else
    fail "output files missing"
fi
"$PY" - "$out" <<'PYEOF' && pass "well-mixed start ends segregated, u sharpens, t_seg reported" || fail "segregation outcome"
import sys, numpy as np
out = sys.argv[1]
def read(p):
    lines = [l for l in open(p) if not l.startswith("#")]
    names = lines[0].strip().split(",")
    d = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    return {n: d[:, k] for k, n in enumerate(names)}
ts = read(out + "/timeseries.csv"); pr = read(out + "/profile.csv")
head = [l for l in open(out + "/timeseries.csv") if l.startswith("# t_seg_s")][0].split()
tseg = float(head[head.index("t_seg_scaled") + 1])
ok = abs(ts["dCOM_over_fin"][0]) < 1e-12 and ts["dCOM_over_fin"][-1] > 0.8
ok &= np.all(np.diff(ts["dCOM_over_fin"]) > -1e-9)      # monotone rise
n = len(pr["z"]); half = pr["uOverSqrtGH"][n // 2] / pr["uOverSqrtGH"][-1]
ok &= half < 0.3                                          # shear in the ice-rich top
ok &= 10 < tseg < 400
print(f"  dCOM/dCOM_fin {ts['dCOM_over_fin'][-1]:.3f}, u(H/2)/u(H) {half:.3f}, t_seg {tseg:.1f} sqrt(H/g)")
sys.exit(0 if ok else 1)
PYEOF

# --- bad input ---------------------------------------------------------------
b="$(copyCase "$ROCKICE_PROJECT/tutorials/segregatingColumn/wellMixedR1")"
setEntry "$b/system/segregatingColumnDict" closure "{ kappa 1.5; }"
if segregatingColumn -case "$b" > "$b/log" 2>&1
then
    fail "kappa 1.5 rejected"
elif grep -q "kappa" "$b/log" && [ ! -e "$b/postProcessing" ]
then
    pass "kappa 1.5 rejected, naming the key, nothing written"
else
    fail "kappa 1.5: error message or output"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" closure "{ }"
setEntry "$b/system/segregatingColumnDict" segregation/endTime "-1"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "endTime" "$b/log"
then
    pass "negative endTime rejected, naming the key"
else
    fail "negative endTime"; tail -5 "$b/log"
fi

finish
