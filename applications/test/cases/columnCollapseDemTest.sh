#!/bin/bash
# rockIceFoam against a DEM column collapse (validation/columnCollapse, part
# 3) on the committed DEM case col_rock_a1 (rock, a = 1), 1 cm cells:
#   1. the continuum column holds the DEM's solid volume (the height is set
#      from it at the model's phi) within 2 %, measured on the first written
#      deposit;
#   2. its run-out (the tip, where the solid depth falls below half a grain,
#      both measured on the DEM's columns) is within 10 % of the DEM's;
#      H_inf is reported;
#   3. a DEM release on an incline is not taken for a collapse.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

if out="$($py - "$work" <<'PYEOF'
import os, sys
import numpy as np
root = os.environ["ROCKICE_PROJECT"]
from rockice import runout, study
cc = study.import_script("validation/columnCollapse/columnCollapse.py")
rel = os.path.join(root, "validation", "dem", "data", "releases")
r = cc.dem_comparison([os.path.join(rel, "col_rock_a1.h5")], [0.01], sys.argv[1], True)
if len(r) != 1:
    sys.exit("FAIL the comparison ran no case")
r = r[0]
d = runout.read_dem_collapse(os.path.join(rel, "col_rock_a1.h5"))
m = __import__("json").load(open(os.path.join(sys.argv[1], "dem_col_rock_a1_c0.01", "columnCollapse", "column",
                                              "collapse.json")))
phi = cc.material_phi("rock")
dx = m["x"][1] - m["x"][0]
v_dem = float(d["h0"].sum() * d["bin"])
v_run = phi * float(np.sum(m["frames"][0]["h"])) * dx
dv = abs(v_run / v_dem - 1)
print(("PASS" if dv <= 0.02 else "FAIL") + f" solid volume: continuum {v_run:.5f}, DEM {v_dem:.5f} m2 ({100 * dv:.2f} %, limit 2)")
e = (r["continuum"]["runout_tip"] - r["dem"]["runout_tip"]) / r["dem"]["runout_tip"]
print(("PASS" if abs(e) <= 0.10 else "FAIL") + f" run-out (x_tip - L0)/L0: continuum {r['continuum']['runout_tip']:.2f}, "
      f"DEM {r['dem']['runout_tip']:.2f} ({100 * e:+.1f} %, limit 10); H_inf/L0 {r['continuum']['H_inf_over_L0']:.2f} "
      f"against {r['dem']['H_inf_over_L0']:.2f} (reported)")
inc = runout.read_dem_collapse(os.path.join(rel, "rel_rock_t30.h5"))
print(("PASS" if inc is None else "FAIL") + " a release on a 30 deg incline is not taken for a collapse")
PYEOF
)"
then
    reportLines "$out"
else
    reportLines "$out"; fail "the DEM comparison did not run to its end"
fi

finish
