"""rockice: the project's Python package for the validation studies, the
tutorials' helper scripts and the tests (etc/bashrc puts validation/ on
PYTHONPATH, so `from rockice import foam` works after `. etc/bashrc`).

Modules:
    reference   independent reference: Cui et al.'s Table 1, mu(I) (Eq. 1),
                mixture friction (Eq. 2), contact probabilities (Eqs. 3-5),
                NGF local fluidity and cooperativity length (Eqs. 8-9), the
                Bagnold profile of a steady local layer, the
                segregation closure, and the steady NGF column with
                solve_bvp; numpy only, never the C++
    dem         DEM reference cases (HDF5 profiles) and their mu(I) fits
    metrics     RMSLE and Theil's T (Appendix B), slab-averaged model speeds
    modelcases  ngfColumn and rockIceFoam chute2D cases of a DEM case: their
                dictionaries, runs and profiles
    runout      front, centre of mass, tip and deposit of release and
                collapse depth profiles, against a DEM release
    front       chute3D release: distance along the bed, front position and
                ice fraction of the front against time, granular volume
                balance
    foam        OpenFOAM ascii fields, logs, function-object output and the
                'key value;' entries of case dictionaries
    study       what the study drivers share: a command in the project's
                environment, a fresh copy of a tutorial, the run options,
                the machine, a study script imported by its tests
"""
