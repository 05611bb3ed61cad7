#!/bin/bash
# The transient validation studies end to end, reduced to 2 cm cells, written
# to a temporary folder (--out, --work), never over the committed results:
#   1. validation/accuracyCostRelease/run on rock (local) and wellMixed
#      (local, sizeDensity and none): one row per run in README.md and
#      results.json, a comparison plot per scene, each run's errors equal to
#      compareRelease.py's on its own release.json, and segregation carrying
#      more ice to the front 10 % than the unsegregated run (which keeps the
#      mean, 0.5);
#   2. validation/columnCollapse/run with one aspect ratio, one material and
#      one DEM collapse: the DEM table in README.md and its entry in
#      results.json.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

if "$ROCKICE_PROJECT/validation/accuracyCostRelease/run" --scenes rock,wellMixed --cells 0.02 --rheologies local \
        --segregations sizeDensity,none --work "$work/acr" --out "$work/acrOut" > "$work/acr.log" 2>&1
then
    if out="$($py - "$work" 2>&1 <<'PYEOF'
import json, os, sys
root = os.environ["ROCKICE_PROJECT"]
from rockice import runout
w = sys.argv[1]
res = json.load(open(os.path.join(w, "acrOut", "results.json")))
readme = open(os.path.join(w, "acrOut", "README.md")).read()
keys = sorted((r["scene"], r["segregation"]) for r in res)
want = [("rock", "none"), ("wellMixed", "none"), ("wellMixed", "sizeDensity")]
print(("PASS" if keys == want else "FAIL") + f" accuracyCostRelease: runs {keys}")
rows = [l for l in readme.splitlines() if l.startswith("| rock | local |") or l.startswith("| wellMixed | local |")]
plots = [p for p in ("compare_rock.png", "compare_wellMixed.png", "accuracyCost.png")
         if os.path.getsize(os.path.join(w, "acrOut", p)) > 0]
print(("PASS" if len(rows) >= 3 and len(plots) == 3 else "FAIL")
      + f" README rows {len(rows)} (at least 3: runs and summary), plots {plots}")
worst = 0.0
for r in res:
    name = "%s_local_0.02" % r["scene"] + ("_none" if r["scene"] == "wellMixed" and r["segregation"] == "none" else "")
    run = runout.read_run(os.path.join(w, "acr", name, "release2D", r["scene"], "release.json"))
    dem = runout.read_dem_release(os.path.join(root, "validation", "dem", "data", "releases", r["dem"] + ".h5"))
    c = runout.compare(dem, [run])["runs"][0]
    worst = max(worst, abs(c["runout_err_rel"] - r["runout_err"]), abs(c["front_rms_rel_flowing"] - r["front_rms_flowing"]),
                abs(c["deposit_L2_rel"] - r["deposit_L2"]))
print(("PASS" if worst < 1e-12 else "FAIL") + f" the study's errors are compareRelease.py's on each run (largest difference {worst:.1e})")
seg = {r["segregation"]: r for r in res if r["scene"] == "wellMixed"}
a, b = seg["sizeDensity"]["Ci_front10"], seg["none"]["Ci_front10"]
print(("PASS" if a > b + 0.05 and abs(b - 0.5) < 0.01 else "FAIL")
      + f" ice in the front 10 %: sizeDensity {a:.3f}, none {b:.3f} (DEM {seg['none']['dem_Ci_front10']:.3f})")
PYEOF
)"
    then reportLines "$out"
    else reportLines "$out"; fail "the accuracyCostRelease checks did not run to their end"
    fi
else
    fail "accuracyCostRelease/run failed"; tail -20 "$work/acr.log"
fi

if "$ROCKICE_PROJECT/validation/columnCollapse/run" --aspect 1 --cell 0.02 --materials rock \
        --dem validation/dem/data/releases/col_rock_a1.h5 --dem-cells 0.02 --work "$work/cc" --out "$work/ccOut" \
        > "$work/cc.log" 2>&1
then
    if msg="$($py - "$work/ccOut" <<'PYEOF'
import json, os, sys
res = json.load(open(os.path.join(sys.argv[1], "results.json")))
readme = open(os.path.join(sys.argv[1], "README.md")).read()
ok = (len(res["sweep"]) == 1 and len(res["materials"]) == 1 and len(res["dem"]) == 1
      and "| col_rock_a1 | rock |" in readme and os.path.getsize(os.path.join(sys.argv[1], "collapse.png")) > 0)
d = res["dem"][0] if res["dem"] else {}
print(f"sweep {len(res['sweep'])}, materials {len(res['materials'])}, DEM {len(res['dem'])}; col_rock_a1 run-out "
      f"{d.get('continuum', {}).get('runout_tip', float('nan')):.2f} against the DEM's "
      f"{d.get('dem', {}).get('runout_tip', float('nan')):.2f} (2 cm, reported)")
sys.exit(0 if ok else 1)
PYEOF
)"
    then pass "columnCollapse: $msg"
    else fail "columnCollapse: $msg"
    fi
else
    fail "columnCollapse/run failed"; tail -20 "$work/cc.log"
fi

finish
