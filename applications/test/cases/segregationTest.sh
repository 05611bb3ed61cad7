#!/bin/bash
#------------------------------------------------------------------------------
# End-to-end tests of segregation:
#   - segregatingColumn (1D transient segregation with the quasi-steady NGF
#     shear) on tutorials/segregatingColumn/wellMixedR1: a well-mixed start
#     ends segregated (ice up, R = 1), the velocity profile sharpens, the
#     files are written, t_seg is reported;
#   - bad closure input: an error naming the key, exit non-zero, nothing
#     written;
#   - rockIceFoam with segregation sizeDensity (libgranularSegregation) on
#     the 2D chute wellMixed case (R = 0.7, C_i = 0.5, 20 deg, 3 s): the ice
#     volume int(alpha C_i) is conserved, C_i stays in [0, 1], ice rises;
#   - directionField: the same run with a cell field n = (0 0 1) in place of
#     the default direction -g/|g| gives the same C_i (to 1e-12); a field
#     with a zero vector, or both direction and directionField, is refused
#     naming the field / the entries.
#   - sizeDensity scheme vanLeer: the face flux of the model on a column
#     mesh against the exact flux of the closure for a smooth C_i(z)
#     (sizeDensityFluxCheck, 25 to 200 cells): first order with upwind,
#     second order with vanLeer, no flux through the walls, the cell sum of
#     the divergence zero to round-off; rockIceFoam on the 2D chute with
#     scheme vanLeer conserves the ice volume, keeps C_i in [0, 1], ice
#     rises; an unknown scheme is refused naming it.
# The unit tests of the closures and of the 1D solver are Test-segregation.
#------------------------------------------------------------------------------
. "$(dirname "$0")/testFunctions.sh"
PY="${ROCKICE_PYTHON:-/usr/bin/python3}"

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
setEntry "$b/system/segregatingColumnDict" closure "{ mobility fluidity; }"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "mobility" "$b/log" \
    && grep -q "fluidity" "$b/log" && grep -q "segregatingColumnDict" "$b/log" \
    && [ ! -e "$b/postProcessing" ]
then
    pass "mobility fluidity rejected, naming the key, the value and the file"
else
    fail "mobility fluidity: error message or output"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" closure "{ mobility fluctuation; beta -1; }"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "coefficient beta" "$b/log" \
    && grep -q "segregatingColumnDict" "$b/log" && [ ! -e "$b/postProcessing" ]
then
    pass "beta -1 rejected, naming the key and the file"
else
    fail "beta -1: error message or output"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" closure "{ densityFriction contact; }"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "densityFriction" "$b/log" \
    && grep -q "contactRatio" "$b/log" && [ ! -e "$b/postProcessing" ]
then
    pass "densityFriction contact rejected, naming the key and the valid words"
else
    fail "densityFriction contact: error message or output"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" closure "{ kapa 0.1; }"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "Unknown entry kapa" "$b/log" \
    && grep -q "nearest valid key: kappa" "$b/log" && [ ! -e "$b/postProcessing" ]
then
    pass "unknown closure entry kapa rejected, naming the nearest key kappa"
else
    fail "unknown closure entry: error message or output"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" closure "{ }"
setEntry "$b/system/segregatingColumnDict" segregation/scheme "linear"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "scheme linear" "$b/log" \
    && [ ! -e "$b/postProcessing" ]
then
    pass "unknown segregation scheme rejected, naming it, nothing written"
else
    fail "unknown segregation scheme"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" segregation/scheme "vanLeer"
setEntry "$b/system/segregatingColumnDict" segregation/endTime "-1"
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "endTime" "$b/log"
then
    pass "negative endTime rejected, naming the key"
else
    fail "negative endTime"; tail -5 "$b/log"
fi
setEntry "$b/system/segregatingColumnDict" segregation/endTime 40
setEntry "$b/system/segregatingColumnDict" mesh surfaceGraded
if ! segregatingColumn -case "$b" > "$b/log" 2>&1 && grep -q "mesh" "$b/log" \
    && grep -q "segregatingColumnDict" "$b/log" && [ ! -e "$b/postProcessing" ]
then
    pass "mesh surfaceGraded rejected (segregatingColumn solves on a uniform mesh), naming the key and the file"
else
    fail "mesh surfaceGraded"; tail -5 "$b/log"
fi

# --- no steady state: tan(theta) >= mu2bar (accelerating layer) ------------
a="$(copyCase "$ROCKICE_PROJECT/tutorials/segregatingColumn/wellMixedR1")"
setEntry "$a/system/segregatingColumnDict" theta 26
segregatingColumn -case "$a" > "$a/log" 2>&1
rc=$?
if [ $rc -eq 2 ] && grep -q "Nothing written" "$a/log" && [ ! -e "$a/postProcessing" ]
then
    pass "accelerating layer (26 deg) reported, exit 2, nothing written"
else
    fail "accelerating layer: rc $rc"; tail -3 "$a/log"
fi

# --- sizeDensity face flux: mesh study of upwind and vanLeer ---------------
# A column case (z up, walls at both ends, the sides empty), N cells on 0.1 m
fluxCheckCase() {  # N scheme -> prints the case folder
    local d
    d="$(mktemp -d)/fluxCheck$1$2"
    mkdir -p "$d/system" "$d/constant"
    local head='FoamFile { version 2.0; format ascii; class dictionary; object'
    cat > "$d/system/blockMeshDict" <<BMEOF
$head blockMeshDict; }
scale 1;
vertices ((0 0 0) (0.01 0 0) (0.01 0.01 0) (0 0.01 0)
          (0 0 0.1) (0.01 0 0.1) (0.01 0.01 0.1) (0 0.01 0.1));
blocks (hex (0 1 2 3 4 5 6 7) (1 1 $1) simpleGrading (1 1 1));
boundary
(
    base { type wall; faces ((0 3 2 1)); }
    top { type wall; faces ((4 5 6 7)); }
    sides { type empty; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
);
BMEOF
    cat > "$d/system/controlDict" <<CDEOF
$head controlDict; }
application sizeDensityFluxCheck; startFrom startTime; startTime 0; stopAt endTime;
endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;
CDEOF
    cat > "$d/system/fvSchemes" <<FSEOF
$head fvSchemes; }
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default Gauss linear; } laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; } snGradSchemes { default corrected; }
FSEOF
    echo "$head fvSolution; }" > "$d/system/fvSolution"
    cat > "$d/system/sizeDensityFluxCheckDict" <<FCEOF
$head sizeDensityFluxCheckDict; }
gammaDot 10; Cbar 0.5; amplitude 0.35; z0 0.05; width 0.02;
FCEOF
    cat > "$d/constant/granularProperties" <<GPEOF
$head granularProperties; }
rheology local; mixture contactProbability;
species { rock { d 0.005; rho 2500; } ice { d 0.00714; rho 1000; } }
muI { rockRock { mu1 0.38; mu2 0.74; I0 0.412; } iceIce { mu1 0.144; mu2 0.44; I0 0.147; }
      rockIce { mu1 0.144; mu2 0.44; I0 0.147; } }
segregation sizeDensity;
sizeDensityCoeffs { direction (0 0 1); scheme $2; kappaRho 0.3; frictionFactor 0.5; }
GPEOF
    echo "$d"
}
if command -v sizeDensityFluxCheck >/dev/null 2>&1
then
    fcOut="$(mktemp)"
    fcOk=1
    for scheme in upwind vanLeer
    do
        for N in 25 50 100 200
        do
            d="$(fluxCheckCase $N $scheme)"
            if ( cd "$d" && blockMesh > log.blockMesh 2>&1 \
                 && sizeDensityFluxCheck > log.check 2>&1 )
            then
                echo "$scheme $(grep '^sizeDensityFluxCheck' "$d/log.check")" >> "$fcOut"
            else
                fcOk=0; tail -5 "$d/log.check"
            fi
        done
    done
    if [ $fcOk -eq 1 ]
    then
        "$PY" - "$fcOut" <<'PYEOF' && pass "sizeDensity face flux: upwind first order, vanLeer second order (25-200 cells), no wall flux, divergence sums to zero" || fail "sizeDensity face flux mesh study"
import sys, math
rows = {}
for line in open(sys.argv[1]):
    w = line.split()
    kv = dict(zip(w[2::2], w[3::2]))
    rows.setdefault(w[0], []).append({k: float(v) for k, v in kv.items()})
ok = True
for scheme, rs in rows.items():
    rs.sort(key=lambda r: r["nCells"])
    order = lambda key: [math.log2(a[key]/b[key]) for a, b in zip(rs, rs[1:])]
    om, oi = order("meanError"), order("maxErrorInner")
    print(f"  {scheme}: mean |F - F_exact|/max|F_exact| " +
          " ".join(f"{r['meanError']/r['maxExactFlux']:.2e}" for r in rs) +
          "; orders (mean) " + " ".join(f"{o:.2f}" for o in om) +
          ", (max, 2 cells from the walls) " + " ".join(f"{o:.2f}" for o in oi) +
          f"; max wall flux {max(r['boundaryFlux'] for r in rs):.1e}, max |sum div F V|/sum |div F| V "
          f"{max(abs(r['netDivergence'])/r['absDivergence'] for r in rs):.1e}")
    for r in rs:
        ok &= r["boundaryFlux"] == 0 and abs(r["netDivergence"]) < 1e-12*r["absDivergence"]
    if scheme == "upwind":
        ok &= all(0.8 < o < 1.2 for o in om[1:]) and all(0.8 < o < 1.2 for o in oi[1:])
    else:
        ok &= all(o > 1.8 for o in om[1:]) and all(o > 1.8 for o in oi[1:])
        # and more accurate than upwind on every mesh
        ok &= all(a["meanError"] < 0.5*b["meanError"] for a, b in zip(rs, rows["upwind"]))
ok &= set(rows) == {"upwind", "vanLeer"}
sys.exit(0 if ok else 1)
PYEOF
    else
        fail "sizeDensityFluxCheck runs"
    fi
    d="$(fluxCheckCase 25 linear)"
    if ! ( cd "$d" && blockMesh > log.blockMesh 2>&1 && sizeDensityFluxCheck > log.check 2>&1 ) \
        && grep -q "scheme linear" "$d/log.check" && grep -q "granularProperties" "$d/log.check"
    then
        pass "sizeDensity scheme linear refused, naming it and the file"
    else
        fail "sizeDensity unknown scheme"; tail -5 "$d/log.check"
    fi
else
    echo "SKIP  sizeDensityFluxCheck not built"
fi

# --- rockIceFoam 2D with sizeDensity ------------------------------------------
# chute2D wellMixed with segregation sizeDensity { SCHEME-ENTRY } for 3 s;
# prints the case folder, status non-zero when the run fails
runSegregatingChute2D() {  # coeffs
    local f
    f="$(copyCase "$ROCKICE_PROJECT/tutorials/chute2D/wellMixed")"
    setEntry "$f/constant/granularProperties" segregation sizeDensity
    setEntry "$f/constant/granularProperties" sizeDensityCoeffs "{ $1 }"
    setEntry "$f/system/controlDict" libs '("libgranularSegregation.so")'
    setEntry "$f/system/controlDict" endTime 3
    setEntry "$f/system/fvSchemes" "divSchemes/div(phiSeg,Ci)" "Gauss upwind"
    echo "$f"
    (
        cd "$f" && rm -rf 0 && cp -r 0.orig 0 \
        && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 \
        && rockIceFoam > log.rockIceFoam 2>&1
    ) && grep -q "Segregation sizeDensity" "$f/log.rockIceFoam"
}
# ice volume conserved, C_i in [0, 1], ice rises (the final against the
# first time folder)
checkChute2DConservation() {  # case
    "$PY" - "$1" <<'PYEOF'
import sys, os, numpy as np
from rockice.foam import internal_field
case = sys.argv[1]
times = sorted((d for d in os.listdir(case) if d.replace(".", "").isdigit()), key=float)
n = 48; z = (np.arange(n) + 0.5) * 0.12 / n     # blockMesh (1 1 48), 0.12 m
def state(t):
    a = internal_field(f"{case}/{t}/alpha.granular") * np.ones(n)
    c = internal_field(f"{case}/{t}/Ci") * np.ones(n)
    return a, c
a0, c0 = state(times[0]); a1, c1 = state(times[-1])
v0, v1 = (a0 * c0).sum(), (a1 * c1).sum()
com = lambda a, c: (a * c * z).sum() / (a * c).sum()
comr = lambda a, c: (a * (1 - c) * z).sum() / (a * (1 - c)).sum()
g = a1 > 0.5
rel = abs(v1 - v0) / v0
d0 = com(a0, c0) - comr(a0, c0); d1 = com(a1, c1) - comr(a1, c1)
print(f"  t = {times[-1]} s: ice volume change {rel:.2e} (relative), C_i in [{c1[g].min():.4f}, {c1[g].max():.4f}], COM_i - COM_r {d0:.2e} -> {d1:.4e} m")
ok = rel < 1e-6 and c1[g].min() > -1e-6 and c1[g].max() < 1 + 1e-6 and d1 > d0 + 1e-4
sys.exit(0 if ok else 1)
PYEOF
}
if command -v rockIceFoam >/dev/null 2>&1 \
&& [ -f "$FOAM_USER_LIBBIN/libgranularSegregation.so" ]
then
    if f="$(runSegregatingChute2D "")"
    then
        pass "rockIceFoam runs with segregation sizeDensity (chute2D wellMixed, 3 s)"
        checkChute2DConservation "$f" && pass "2D: ice volume conserved, C_i bounded, ice rises" \
            || fail "2D conservation / boundedness / direction"
    else
        fail "rockIceFoam with sizeDensity"; tail -5 "$f/log.rockIceFoam"
    fi
    if v="$(runSegregatingChute2D "scheme vanLeer;")" \
        && grep -q "scheme vanLeer" "$v/log.rockIceFoam"
    then
        pass "rockIceFoam runs with sizeDensity scheme vanLeer (chute2D wellMixed, 3 s)"
        checkChute2DConservation "$v" && pass "2D vanLeer: ice volume conserved, C_i bounded, ice rises" \
            || fail "2D vanLeer conservation / boundedness / direction"
    else
        fail "rockIceFoam with sizeDensity scheme vanLeer"; tail -5 "$v/log.rockIceFoam"
    fi
    if w="$(runSegregatingChute2D "mobility fluctuation; beta 0.3; densityFriction contactRatio; nRho 1;")" \
        && grep -q "mobility fluctuation (beta 0.3)" "$w/log.rockIceFoam" \
        && grep -q "densityFriction contactRatio (nRho 1)" "$w/log.rockIceFoam"
    then
        pass "rockIceFoam runs with sizeDensity mobility fluctuation, densityFriction contactRatio (3 s)"
        checkChute2DConservation "$w" && pass "2D fluctuation: ice volume conserved, C_i bounded, ice rises" \
            || fail "2D fluctuation conservation / boundedness / direction"
    else
        fail "rockIceFoam with sizeDensity mobility fluctuation"; tail -5 "$w/log.rockIceFoam"
    fi
    if u="$(runSegregatingChute2D "kapa 0.2;")"
    then
        fail "sizeDensityCoeffs kapa rejected"
    elif grep -q "Unknown entry kapa" "$u/log.rockIceFoam" \
        && grep -q "nearest valid key: kappa" "$u/log.rockIceFoam"
    then
        pass "sizeDensityCoeffs kapa rejected by rockIceFoam, naming the nearest key kappa"
    else
        fail "sizeDensityCoeffs unknown entry: message"; tail -5 "$u/log.rockIceFoam"
    fi

    # directionField: a uniform (0 0 1) field must reproduce the default
    n="$(copyCase "$f")"
    setEntry "$n/constant/granularProperties" sizeDensityCoeffs "{ directionField n; }"
    writeN() {  # case, vector
        sed -e 's/class *volScalarField;/class volVectorField;/' -e 's/object *Ci;/object n;/' \
            -e "s/^internalField.*/internalField uniform ($2);/" \
            -e "s/uniform [-0-9.e]*;/uniform ($2);/g" "$1/0.orig/Ci" > "$1/0.orig/n"
    }
    writeN "$n" "0 0 1"
    (
        cd "$n" && rm -rf 0 [1-9]* && cp -r 0.orig 0 \
        && setFields > log.setFields 2>&1 && rockIceFoam > log.rockIceFoam 2>&1
    )
    if [ $? -eq 0 ] && grep -q "up field n" "$n/log.rockIceFoam"
    then
        "$PY" - "$f" "$n" <<'PYEOF' && pass "directionField n = (0 0 1) gives the C_i of the default direction" || fail "directionField (0 0 1) differs from the default"
import sys, os, numpy as np
from rockice.foam import internal_field
a, b = sys.argv[1], sys.argv[2]
last = max((d for d in os.listdir(a) if d.replace(".", "").isdigit()), key=float)
ca, cb = internal_field(f"{a}/{last}/Ci"), internal_field(f"{b}/{last}/Ci")
d = float(np.max(np.abs(ca - cb)))
print(f"  t = {last} s: max |C_i(directionField) - C_i(default)| = {d:.2e}")
sys.exit(0 if d < 1e-12 else 1)
PYEOF
    else
        fail "rockIceFoam with directionField n"; tail -5 "$n/log.rockIceFoam"
    fi
    z="$(copyCase "$n")"
    writeN "$z" "0 0 0"
    ( cd "$z" && rm -rf 0 [1-9]* && cp -r 0.orig 0 && rockIceFoam > log.rockIceFoam 2>&1 )
    if [ $? -ne 0 ] && grep -q "directionField n" "$z/log.rockIceFoam" \
        && grep -q "zero vector" "$z/log.rockIceFoam"
    then
        pass "directionField with a zero vector refused, naming the field"
    else
        fail "directionField with a zero vector"; tail -5 "$z/log.rockIceFoam"
    fi
    setEntry "$z/constant/granularProperties" sizeDensityCoeffs "{ directionField n; direction (0 0 1); }"
    writeN "$z" "0 0 1"
    ( cd "$z" && rm -rf 0 [1-9]* && cp -r 0.orig 0 && rockIceFoam > log.rockIceFoam 2>&1 )
    if [ $? -ne 0 ] && grep -q "Both direction and directionField" "$z/log.rockIceFoam"
    then
        pass "direction and directionField together refused"
    else
        fail "direction and directionField together"; tail -5 "$z/log.rockIceFoam"
    fi
else
    echo "SKIP  rockIceFoam or libgranularSegregation not built"
fi

finish
