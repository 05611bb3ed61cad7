#!/usr/bin/env python3
"""A 2D release run against its DEM reference (validation/dem/data/releases).

    compareRelease.py DEM.h5 RUN.json [RUN2.json ...] [--labels a,b] [--json OUT] [--png OUT]

RUN.json are releaseProfiles.py outputs of the same scene. Both sides are
compared on the same measures (rockice.runout), from their depth profiles h(x, t)
on common columns of --bin metres (the DEM's columns summed): the front x_q
(the --quantile of the solid volume along x, 0.95 by default, so the thin
film of diluted grains a VoF run leaves ahead of its front does not count),
the centre of mass of the depth profile, and the deposit h(x) at the last
time. Per run: the rms error of the front over the DEM's times, over the
DEM's flowing phase only (until its front has covered 99 % of its travel,
t_stop), at t_stop, and at the end (the run-out), all relative to the DEM
front's travel; the L2 error of the
deposit relative to the DEM's; the centre of mass' travel; the ice fraction
of the front 10 % against the DEM's where both have ice.

The tip is a second run-out measure that a sub-grain tail cannot carry: the
end of the deposit's contiguous part (from its centre of mass on) that is at
least --tip-depth deep, by default half the DEM's small diameter of solids.
A few grains rolling ahead of the deposit move the volume quantile of a
thin, spread deposit but not the tip.
"""
import argparse
import json
import os

from rockice.runout import compare, plot, read_dem_release, read_run


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dem")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels")
    ap.add_argument("--quantile", type=float, default=0.95)
    ap.add_argument("--bin", type=float, default=0.02)
    ap.add_argument("--tip-depth", type=float, help="solid depth that ends the deposit's tip [m] "
                    "(default half the DEM's small diameter)")
    ap.add_argument("--json")
    ap.add_argument("--png")
    a = ap.parse_args()
    dem = read_dem_release(a.dem)
    runs = [read_run(p) for p in a.runs]
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.dirname(os.path.abspath(p)))
                                                   for p in a.runs]
    c = compare(dem, runs, a.quantile, a.bin, a.tip_depth)
    c["labels"] = labels
    if a.json:
        json.dump(c, open(a.json, "w"), indent=1)
    if a.png:
        plot(c, labels, a.png, "%s: DEM run-out %.3f m" % (os.path.basename(a.dem), c["dem"]["runout_m"]))
    print("DEM %s: run-out x_%g %.3f m, tip %.3f m, front stops at %.2f s, centre of mass travel %.3f m"
          % (os.path.basename(a.dem), a.quantile, c["dem"]["runout_m"], c["dem"]["tip_m"], c["dem"]["t_stop_s"],
             c["runs"][0]["dem_com_travel_m"]))
    for r, lab in zip(c["runs"], labels):
        print("  %-22s front rms %.1f %% while the DEM flows, %+.1f %% at its stop; run-out %.3f m (%+.1f %%); "
              "tip %.3f m (%+.1f %%); deposit L2 %.1f %%; centre of mass travel %.3f m%s"
              % (lab, 100 * r["front_rms_rel_flowing"], 100 * r["front_err_rel_at_stop"], r["runout_m"],
                 100 * r["runout_err_rel"], r["tip_m"], 100 * r["tip_err_rel"], 100 * r["deposit_L2_rel"], r["com_travel_m"],
                                                  ", ice in the front 10 %% %.3f (DEM %.3f)" % (
                                                      r["Ci_front10"], c["dem"]["Ci_front10"])
                                                  if "Ci_front10" in r else ""))


if __name__ == "__main__":
    main()
