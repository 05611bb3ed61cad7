#!/bin/bash
# The terrain tutorial end to end on a coarse grid (tutorials/terrain/valley
# with 0.8 m raster cells, 6 layers, 0.8 s of flow), and terrain.py's checks:
#   1. the mesh follows the ground: checkMesh passes, the lowest points of
#      every column lie on the raster's bilinear surface;
#   2. the hazard maps are rasters on the input grid (GDAL reads the .asc
#      and .tif back with the elevation grid's size and origin), finite,
#      h_max >= h_dep everywhere, h_max > 0 on the release area, arrival
#      times within [0, end time] where reached and nodata elsewhere;
#      summary.txt gives the run-out and H/L; the PNG and VTK exist;
#   3. mass: balance to 1e-4 with all outflow counted, at most 0.1 % as
#      mist through the top, alpha.granular in [0, 1] (1e-6) every step;
#   4. bad input: a terrainDict without 'band', a release depth <= 0 and a
#      missing elevation raster stop terrain.py with a message naming the
#      key or the file, and write nothing.
. "$ROCKICE_PROJECT/applications/test/cases/testFunctions.sh"

py=/usr/bin/python3
terrain="$ROCKICE_PROJECT/applications/utilities/terrain/terrain.py"
work="$(mktemp -d)"
cp "$ROCKICE_PROJECT/tutorials/terrain/makeValley.py" "$work/"
mkdir -p "$work/chute3D" && cp "$ROCKICE_PROJECT/tutorials/chute3D/massCheck.py" "$work/chute3D/"
mkdir -p "$work/terrain"
mv "$work/makeValley.py" "$work/terrain/"
c="$work/terrain/valley"
rockIceCopyCase "$ROCKICE_PROJECT/tutorials/terrain/valley" "$c" || exit 1
setEntry "$c/system/terrainDict" nLayers 6
setEntry "$c/system/terrainDict" grading 4
if (cd "$c" && ./Allrun -endTime 0.8 -cell 0.8 > log.Allrun 2>&1)
then
    pass "valley (0.8 m cells, 0.8 s): Allrun ran; $(grep -m1 '^release:' "$c/log.Allrun")"
else
    fail "valley: Allrun failed"; tail -20 "$c/log.Allrun"
fi

# 1-2. Mesh and maps
if out="$($py - "$c" <<'PYEOF'
import os, re, sys
import numpy as np
from osgeo import gdal
from rockice.study import import_script
gdal.UseExceptions()
T = import_script("applications/utilities/terrain/terrain.py")
c = sys.argv[1]
r = T.Raster(os.path.join(c, "constant", "terrain.asc"))
_, _, p = T.read_points(c)
# lowest point of each column on the ground
cols = {}
for x, y, z in p:
    k = (round(x, 6), round(y, 6))
    cols[k] = min(cols.get(k, z), z)
xy = np.array(list(cols.keys())); zl = np.array(list(cols.values()))
err = np.abs(zl - r.bilinear(xy[:, 0], xy[:, 1])).max()
assert err < 1e-6, f"ground points off the raster surface by {err:g} m"
msgs = [f"mesh: {len(cols)} columns on the ground within {err:.1e} m"]
h = os.path.join(c, "hazard")
maps = {}
for name in ("maxThickness", "maxSpeed", "arrivalTime", "deposit"):
    for ext in (".asc", ".tif"):
        ds = gdal.Open(os.path.join(h, name + ext))
        a = ds.GetRasterBand(1).ReadAsArray().astype(float)
        assert (ds.RasterXSize, ds.RasterYSize) == (r.ncols, r.nrows), f"{name}{ext}: size"
        gt = ds.GetGeoTransform()
        assert abs(gt[0] - r.x0) < 1e-6 and abs(gt[3] - r.y1) < 1e-6 and abs(gt[1] - r.dx) < 1e-9, f"{name}{ext}: origin"
        assert np.isfinite(a).all(), f"{name}{ext}: not finite"
        maps[name + ext] = a
for ext in (".asc", ".tif"):
    assert np.allclose(maps["maxThickness" + ext], maps["maxThickness.tif"], atol=1e-3), "asc and tif differ"
hmax, hdep, tarr = maps["maxThickness.tif"], maps["deposit.tif"], maps["arrivalTime.tif"]
assert (hmax >= hdep - 1e-9).all(), "deposit above the maximum thickness"
mask = T.Raster(os.path.join(c, "constant", "release.asc")).z > 0.5
assert (hmax[mask] > 0).all(), "release cells with no thickness"
reached = hmax > 0.02
assert ((tarr[reached] >= 0) & (tarr[reached] <= 0.8 + 1e-9)).all(), "arrival times out of range"
assert (tarr[~reached] == -9999).all(), "arrival time where never reached"
s = open(os.path.join(h, "summary.txt")).read()
m = re.search(r"H/L = (-?[0-9.]+)", s)
assert m, "no H/L in summary.txt"
assert float(m.group(1)) > 0, f"H/L {m.group(1)}: the deposit toe lies above the top of the release"
for f in ("hazardMaps.png", "hazard.vtk"):
    assert os.path.getsize(os.path.join(h, f)) > 0, f
msgs.append(f"maps on the {r.ncols} x {r.nrows} input grid: {int(reached.sum())} cells reached, "
            f"h_max {hmax.max():.3f} m, v_max {maps['maxSpeed.tif'].max():.2f} m/s, H/L {m.group(1)}")
print("; ".join(msgs))
PYEOF
)"
then
    pass "$out"
else
    fail "mesh and maps: $out"
fi

# 3. Mass
if out="$($py "$work/chute3D/massCheck.py" "$c" --maxOutflow 1e-3 --maxImbalance 1e-4 --alphaTol 1e-6)"
then
    pass "valley: $out"
else
    fail "valley: $out"
fi

# 4. Bad input
bad() {  # label key-edit expected-pattern action
    local b="$work/bad_$1"
    rm -rf "$b" && rockIceCopyCase "$ROCKICE_PROJECT/tutorials/terrain/valley" "$b" || return
    cp "$c/constant/terrain.asc" "$c/constant/release.asc" "$b/constant/"
    eval "$2"
    local msg
    msg="$($py "$terrain" "$4" "$b" 2>&1)"
    if [ $? -ne 0 ] && echo "$msg" | grep -q "$3" && [ ! -f "$b/system/blockMeshDict" ]
    then
        pass "bad input ($1): $msg"
    else
        fail "bad input ($1): '$msg'"
    fi
}
bad noBand "sed -i '/^band/d' \$b/system/terrainDict" "terrainDict: missing entry 'band'" blockMeshDict
bad depth0 "sed -i 's/depth   0.4;/depth   0;/' \$b/system/terrainDict" "'depth' must be > 0" blockMeshDict
bad noRaster "rm \$b/constant/terrain.asc" "cannot read the raster" blockMeshDict

rm -rf "$work"
finish
