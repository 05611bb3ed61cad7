#!/bin/bash
# The DEM validation pipeline (validation/profiles) end to end, reduced (--ci: no timing
# repeats, no base-condition study; nothing is timed or asserted on time):
#
# 1. validation/profiles on synthetic DEM cases with known answers
#    (validation/profiles/syntheticDem.py): a segregated mixture creeping
#    below the rock yield whose u(z) comes from scipy's solve_bvp (the
#    paper's method, independent of ngfColumn), and pure rock at three
#    angles with a non-Table-1 mu(I) law and exact Bagnold profiles.
#    ngfColumn through the pipeline must reproduce them: this fails if the
#    DEM-to-column mapping (heights, H, C_i table, diameters, densities),
#    the metrics, the mu(I) fit or the model physics were wrong.
# 2. validation/profiles on a subset of the committed DEM reference data.
# 3. validation/accuracyCost on the same subset.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
v="$ROCKICE_PROJECT/validation"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
subset="rock_t25,mix_R0.7_C0.5_t16,rock_t19,ice_t7"   # those present
acSubset="rock_t25,mix_R0.7_C0.5_t16"

# ---- 1. synthetic cases with known answers
if "$py" "$v/profiles/syntheticDem.py" "$tmp/syn" >"$tmp/syn.log" 2>&1 \
   && "$v/profiles/run" --ci --no-plots --data "$tmp/syn" --out "$tmp/synOut" >"$tmp/synOut.log" 2>&1
then
    pass "profiles pipeline runs on the synthetic DEM cases"
else
    fail "profiles pipeline on the synthetic DEM cases"; tail -20 "$tmp"/syn*.log
fi

check() {   # check NAME RESULTS.JSON <<'PY' ... (python reading res, printing why on failure)
    local name="$1" json="$2"
    if "$py" - "$json" >"$tmp/check.log" 2>&1
    then pass "$name"
    else fail "$name"; cat "$tmp/check.log"
    fi
}

check "own mu(I) fit recovers the synthetic rock law (0.40, 0.70, 0.35) from three angles" \
      "$tmp/synOut/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f = r["fits"]["0.6"]
assert f["fitted"] and "3 angles" in f["mode"], f["mode"]
err = max(abs(a - b) for a, b in zip(f["law"], (0.40, 0.70, 0.35)))
print("fit", f["law"], "max error", err)
assert err < 1e-3, err
PY

check "pure rock: local model with the own fit matches the Bagnold data (T < 1e-3); Table 1 does not (mean T > 0.05)" \
      "$tmp/synOut/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
rows = [x for x in r["rows"] if x["case"].startswith("syn_rock") and x["case"] != "syn_rock_t19"
        and x["model"] == "local" and x["pressure"] == "phi0.6"]   # t19: at rest, no T
own = [x["T"] for x in rows if x["set"] == "own"]
t1 = [x["T"] for x in rows if x["set"] == "table1"]
print("own", own, "table1", t1)
assert len(own) == 3 and max(own) < 1e-3
assert sum(t1)/len(t1) > 0.05
PY

# NGF through the pipeline against solve_bvp: T and RMSLE bounded by the
# discretisation (N = 400) and solve_bvp's tolerance (1e-6); measured
# T ~ 2e-4, RMSLE ~ 3e-3 (the slowest creeping layers carry most of it)
check "segregated creeping mixture: pipeline NGF reproduces the solve_bvp data (T < 5e-3, RMSLE < 0.02)" \
      "$tmp/synOut/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
x = [x for x in r["rows"] if x["case"] == "syn_mix_creep" and x["model"] == "NGF"
     and x["set"] == "table1" and x["pressure"] == "phi0.6"][0]
print("T", x["T"], "RMSLE", x["RMSLE"])
assert x["T"] < 5e-3 and x["RMSLE"] < 0.02
PY

check "creeping base: the local models are exactly zero there, NGF is not; local T > 0.05" \
      "$tmp/synOut/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
c = r["creeping"]["syn_mix_creep"]["table1"]
print(c)
assert c["n"] >= 3
assert c["local"]["zero_layers"] >= 3 and c["cw-local"]["zero_layers"] >= 3
assert c["NGF"]["zero_layers"] == 0 and 0.5 < c["NGF"]["geo_ratio"] < 2
x = [x for x in r["rows"] if x["case"] == "syn_mix_creep" and x["model"] == "local"
     and x["set"] == "table1" and x["pressure"] == "phi0.6"][0]
assert x["n_zero"] >= 3 and x["T"] > 0.05 and x["RMSLE"] > 1, x
PY

check "synthetic rock at rest (19 deg): kept out of the fit, static in every model and coefficient set" \
      "$tmp/synOut/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["cases"]["syn_rock_t19"]["static"], r["cases"]["syn_rock_t19"]
assert "syn_rock_t19" not in r["fits"]["0.6"]["cases"], r["fits"]["0.6"]["cases"]
rows = [x for x in r["rows"] if x["case"] == "syn_rock_t19"]
got = sorted({(x["model"], x["set"], x["pressure"], x["status"]) for x in rows})
print(got)
assert {(m, s) for m, s, p, st in got} >= {("local", "table1"), ("NGF", "table1"), ("local", "own"), ("NGF", "own")}
assert all(x["status"] == "static" and x["u_surface"] == 0 for x in rows), got
fr = r["flowing_range"]
assert fr["syn_rock_t19"]["dem"] == "static" and fr["syn_rock_t19"]["agree"], fr["syn_rock_t19"]
# and the flowing synthetic cases flow in every model
assert all(fr[n]["agree"] for n in fr), {n: fr[n]["n_agree"] for n in fr}
PY

check "DEM phi(z) = 0.6 in every layer gives the phi = 0.6 result; Eqs. 3-5 contact data give zero misfit" \
      "$tmp/synOut/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
rows = r["rows"]
key = lambda x: (x["case"], x["model"], x["set"])
a = {key(x): x["T"] for x in rows if x["pressure"] == "phi0.6" and "T" in x}
b = {key(x): x["T"] for x in rows if x["pressure"] == "phiDEM" and "T" in x}
assert set(b) <= set(a) and len(b) >= 5, (len(a), len(b))
worst = max(abs(a[k] - b[k]) for k in b)
print("max |T(phi0.6) - T(phiDEM)|", worst)
assert worst < 1e-9
cf = r["contacts"]["syn_mix_creep"]
assert max(cf[k]["rms"] for k in ("f_rr", "f_ii", "f_ri")) < 1e-9, cf
PY

# ---- 2. the committed DEM reference data (a subset)
if "$v/profiles/run" --ci --cases "$subset" --out "$tmp/dem" >"$tmp/dem.log" 2>&1
then
    pass "profiles pipeline runs on the committed DEM data ($subset, those present)"
else
    fail "profiles pipeline on the committed DEM data"; tail -20 "$tmp/dem.log"
fi

check "every selected DEM case has its rows, profile plot and README line" "$tmp/dem/results.json" <<'PY'
import json, os, sys
r = json.load(open(sys.argv[1]))
d = os.path.dirname(sys.argv[1])
readme = open(os.path.join(d, "README.md")).read()
assert r["cases"], "no case"
for name in r["cases"]:
    assert any(x["case"] == name for x in r["rows"]), name
    assert os.path.getsize(os.path.join(d, "plots", f"profile_{name}.png")) > 10000, name
    assert f"| {name} |" in readme, name
assert "/work/" not in readme and "/tmp/" not in readme, "absolute path in README"
PY

# rock_t25 (pure rock, 25 deg, 20 d layer): the DEM flows faster than
# Table 1 predicts (bulk I 0.175 against Table 1's I(tan 25) = 0.130), a
# shape-preserving 25-35 % offset: Theil's T of the local model is 0.13.
# T in [0.05, 0.2] holds for the physics; a wrong diameter (x2), pressure
# (phi or g cos), density or height mapping moves it out of that band.
check "rock_t25, local model, Table 1: Theil's T in [0.05, 0.2] (measured 0.13)" "$tmp/dem/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
x = [x for x in r["rows"] if x["case"] == "rock_t25" and x["model"] == "local"
     and x["set"] == "table1" and x["pressure"] == "phi0.6"]
assert x, "rock_t25 missing"
print("T", x[0]["T"])
assert 0.05 < x[0]["T"] < 0.2
PY

check "DEM cases at rest (below the flowing range) are static in the local and NGF models, both coefficient sets" \
      "$tmp/dem/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
st = [n for n, c in r["cases"].items() if c["static"]]
print("static DEM cases:", st or "none yet")
for n in st:
    x = [x for x in r["rows"] if x["case"] == n and x["model"] in ("local", "NGF")]
    assert len(x) >= 4, (n, len(x))
    assert all(y["status"] == "static" for y in x), (n, [(y["model"], y["set"], y["status"]) for y in x])
PY

# ---- 3. accuracy against cost on the same subset
if "$v/accuracyCost/run" --ci --cases "$acSubset" --out "$tmp/ac" >"$tmp/ac.log" 2>&1
then
    pass "accuracyCost pipeline runs on the committed DEM data"
else
    fail "accuracyCost pipeline"; tail -20 "$tmp/ac.log"
fi

check "accuracyCost: error against the finest solution falls with N (10 > 100 > 1000) for every model and mesh" \
      "$tmp/ac/results.json" <<'PY'
import json, os, sys
r = json.load(open(sys.argv[1]))
rows = [x for x in r["rows"] if "T_fine" in x]
assert rows
seen = 0
for case in {x["case"] for x in rows}:
    for model in {x["model"] for x in rows}:
        for mesh in ("uniform", "surfaceGraded"):
            t = {x["N"]: x["T_fine"] for x in rows
                 if x["case"] == case and x["model"] == model and x["mesh"] == mesh}
            if not t:
                continue
            seen += 1
            assert t[10] > t[100] > t[1000] == 0, (case, model, mesh, t)
assert seen >= 4, seen
d = os.path.dirname(sys.argv[1])
assert os.path.getsize(os.path.join(d, "plots", "pareto.png")) > 10000
assert "Cheapest setting" in open(os.path.join(d, "README.md")).read()
PY

# ---- 4. the rockIceFoam chute2D driver of the pipeline (one short run)
if "$py" - >"$tmp/chute.log" 2>&1 <<'PY'
import sys, tempfile
from rockice import dem, metrics, modelcases
ok, why = modelcases.chute2D_available()
if not ok:
    print("SKIP", why)
    sys.exit(3)
c = [c for c in dem.load_cases(pattern="rock_t25")][0]
laws, _ = dem.coefficient_set(c, "table1")
r, _ = modelcases.run_chute2D(c, laws, "NGF", tempfile.mkdtemp(), cells=40, end_time=10.0)
assert r["status"] == "flowing", r
up = metrics.slab_average(c, r["profile"]["z"], r["profile"]["u"])
# against ngfColumn's NGF on the same scene (T 0.204 against DEM): the
# 2D chute at 40 cells after 10 s must agree within T 0.03 (measured 0.013;
# 20 cells: 0.056) and keep alpha = 1
d = modelcases.write_case(tempfile.mkdtemp() + "/c", c, laws, "NGF")
n = modelcases.run_ngf(d)
ref = metrics.slab_average(c, n["profile"]["z"], n["profile"]["u"])
m = metrics.rmsle_theil(ref, up)
print("T(chute2D vs ngfColumn)", m["T"], "alpha", r["alpha_range"], "wall", r["process_s"])
assert m["T"] < 0.03 and abs(r["alpha_range"][0] - 1) < 0.01 and abs(r["alpha_range"][1] - 1) < 0.01
PY
then pass "chute2D driver: rockIceFoam NGF, rock_t25 scene, 40 cells, 10 s: agrees with ngfColumn (T < 0.03), alpha = 1"
else
    rc=$?
    if [ $rc -eq 3 ]; then echo "SKIP  chute2D driver: $(tail -1 "$tmp/chute.log")"
    else fail "chute2D driver"; tail -20 "$tmp/chute.log"
    fi
fi

# ---- a chute2D run is usable (bounded) only when alpha stayed at 1 AND it is steady at its end
if "$py" - >"$tmp/bounded.log" 2>&1 <<'PY'
from rockice.study import import_script
accuracyCost = import_script("validation/accuracyCost/accuracyCost.py")
bounded, STEADY_TOL = accuracyCost.bounded, accuracyCost.STEADY_TOL
ok = dict(alpha_min=1.0, alpha_max=1.0, steady_change=0.01)
assert bounded(ok)
assert not bounded(dict(ok, alpha_min=0.963)), "alpha below the bounds"
assert not bounded(dict(ok, alpha_max=1.036)), "alpha above the bounds"
assert not bounded(dict(ok, steady_change=2*STEADY_TOL)), "unsteady at its end"
assert not bounded(dict(ok, steady_change=float("nan"))), "steadiness unknown"
PY
then pass "accuracyCost: a chute2D run out of alpha bounds or unsteady at its end is broken"
else fail "accuracyCost bounded()"; cat "$tmp/bounded.log"
fi

finish
