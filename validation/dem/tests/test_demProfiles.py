#!/usr/bin/python3
"""Checks of demProfiles on hand-made LIGGGHTS dumps with known answers.

    /usr/bin/python3 validation/dem/tests/test_demProfiles.py [-v]

Needs numpy and h5py (Debian python3-numpy, python3-h5py) and the built
binary (applications/utilities/demProfiles/Allwmake); $DEMPROFILES overrides
its path.

- a simple-cubic lattice at rest, slabs holding whole layers: phi = pi/6
  exactly, and with every vertical contact carrying the force F, P = F/d^2
  exactly in the interior slabs (tau = 0), both from the per-atom virial
  (stress/atom columns, the default) and from the contact dump
  (--branch-stress);
- the same lattice in uniform shear u = g z: u(z) at the slab centres and
  gammaDot = g exactly, kinetic stress xx = rho_s phi (g d/2)^2;
- a known contact list over rock (type 2) and ice (type 3): exact fractions;
- truncated or malformed dumps and mismatched frames: exit status 1, an error
  naming the file and line, and no output file.
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
BIN = os.environ.get("DEMPROFILES", os.path.join(ROOT, "applications", "utilities", "demProfiles",
                                                  "build", "demProfiles"))

D = 0.005          # sphere diameter
NX, NY, NZ = 4, 3, 8
RHO = 2500.0


def lattice(types=None, shear=0.0):
    """Simple cubic lattice, spacing D, layers at z = D/2 + k D (k = 0..NZ-1)."""
    atoms = []
    i = 0
    for k in range(NZ):
        for jy in range(NY):
            for ix in range(NX):
                i += 1
                x, y, z = (ix + 0.5) * D, (jy + 0.5) * D, (k + 0.5) * D
                t = 2 if types is None else types(ix, jy, k)
                r = D / 2
                m = RHO * 4.0 / 3.0 * math.pi * r ** 3
                atoms.append((i, t, x, y, z, shear * z, 0.0, 0.0, r, m))
    return atoms


def aid(ix, jy, k):
    return 1 + ix + NX * (jy + NY * k)


def virial(atoms, contacts, box=(NX * D, NY * D)):
    """LIGGGHTS stress/atom of a contact list: -0.5 sum_b l (x) f per atom (xx yy zz xy xz yz)."""
    pos = {a[0]: np.array(a[2:5]) for a in atoms}
    s = {a[0]: np.zeros(6) for a in atoms}
    L = np.array(box)
    for c in contacts:
        l = pos[c[0]] - pos[c[1]]
        l[:2] -= L * np.round(l[:2] / L)
        f = np.array(c[3:6])
        T = np.outer(f, l)
        v = np.array([T[0, 0], T[1, 1], T[2, 2], T[0, 1], T[0, 2], T[1, 2]])
        s[c[0]] -= 0.5 * v
        s[c[1]] -= 0.5 * v
    return s


def write_atoms(path, frames, box=(NX * D, NY * D, 0.1), truncate_last=0, bad_line=None, contacts=None):
    """frames: (step, atoms); contacts: the contact list of each frame, for the c_sa columns."""
    with open(path, "w") as f:
        for n, (step, atoms) in enumerate(frames):
            vir = virial(atoms, contacts[n]) if contacts else {a[0]: np.zeros(6) for a in atoms}
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, len(atoms)))
            f.write("ITEM: BOX BOUNDS pp pp fm\n0 %g\n0 %g\n0 %g\n" % box)
            f.write("ITEM: ATOMS id type x y z vx vy vz radius mass c_sa[1] c_sa[2] c_sa[3] "
                    "c_sa[4] c_sa[5] c_sa[6]\n")
            rows = atoms[:len(atoms) - truncate_last] if n == len(frames) - 1 else atoms
            for a in rows:
                f.write("%d %d %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g" % a +
                        " %.12g %.12g %.12g %.12g %.12g %.12g\n" % tuple(vir[a[0]]))
            if bad_line is not None and n == len(frames) - 1:
                f.write(bad_line + "\n")


def write_contacts(path, frames, box=(NX * D, NY * D, 0.1)):
    with open(path, "w") as f:
        for step, cs in frames:
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ENTRIES\n%d\n" % (step, len(cs)))
            f.write("ITEM: BOX BOUNDS pp pp fm\n0 %g\n0 %g\n0 %g\n" % box)
            f.write("ITEM: ENTRIES c_cpl[1] c_cpl[2] c_cpl[3] c_cpl[4] c_cpl[5] c_cpl[6] "
                    "c_cpl[7] c_cpl[8] c_cpl[9]\n")
            for c in cs:
                f.write("%d %d %d %.10g %.10g %.10g %.10g %.10g %.10g\n" % c)


def vertical_contacts(F):
    """Every vertical neighbour pair, force F on the upper sphere (id1)."""
    cs = []
    for k in range(NZ - 1):
        for jy in range(NY):
            for ix in range(NX):
                cs.append((aid(ix, jy, k + 1), aid(ix, jy, k), 0, 0.0, 0.0, F,
                           (ix + 0.5) * D, (jy + 0.5) * D, (k + 1) * D))
    return cs


def run(args):
    return subprocess.run([BIN] + args, capture_output=True, text=True)


class DemProfilesTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.A = os.path.join(self.d, "atoms.dump")
        self.C = os.path.join(self.d, "contacts.dump")
        self.O = os.path.join(self.d, "out.h5")

    def tearDown(self):
        self.tmp.cleanup()

    def profiles(self, extra=()):
        r = run(["--atoms", self.A, "--contacts", self.C, "-o", self.O, "--dS", str(D)] + list(extra))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(self.O))
        return h5py.File(self.O, "r")

    def test_lattice_at_rest(self):
        F = 0.37
        at = lattice()
        cs = vertical_contacts(F)
        write_atoms(self.A, [(100, at), (200, at)], contacts=[cs, cs])
        write_contacts(self.C, [(100, cs), (200, cs)])
        self.check_lattice(F, self.profiles())
        # the same from the contact dump (branch vectors)
        os.remove(self.O)
        self.check_lattice(F, self.profiles(["--branch-stress"]))

    def check_lattice(self, F, f):
        with f:
            p = f["profiles"]
            phi = p["phi"][:]
            nslab = NZ // 2
            np.testing.assert_allclose(phi[:nslab], math.pi / 6, rtol=1e-9)
            np.testing.assert_allclose(phi[nslab:], 0.0, atol=1e-12)
            np.testing.assert_allclose(p["C_i"][:nslab], 0.0, atol=1e-12)
            P = p["P"][:]
            # interior slabs: every column has 2 D of branch inside the slab
            np.testing.assert_allclose(P[1:nslab - 1], F / D ** 2, rtol=1e-9)
            # bottom/top slab: 1.5 D of branch per column
            np.testing.assert_allclose(P[0], 0.75 * F / D ** 2, rtol=1e-9)
            np.testing.assert_allclose(p["tau"][:nslab], 0.0, atol=1e-9)
            np.testing.assert_allclose(p["P_kin"][:nslab], 0.0, atol=1e-12)
            np.testing.assert_allclose(p["u"][:nslab], 0.0, atol=1e-12)
            self.assertEqual(f.attrs["demProfiles.n_frames"], 2)
            np.testing.assert_allclose(p["f_rr"][:nslab - 1], 1.0)

    def test_uniform_shear(self):
        g = 7.0
        at = lattice(shear=g)
        write_atoms(self.A, [(10, at), (20, at), (30, at)])
        write_contacts(self.C, [(10, []), (20, []), (30, [])])
        with self.profiles() as f:
            p = f["profiles"]
            nslab = NZ // 2
            z = p["z"][:nslab]
            np.testing.assert_allclose(p["u"][:nslab], g * z, rtol=1e-9)
            np.testing.assert_allclose(p["u_rock"][:nslab], g * z, rtol=1e-9)
            np.testing.assert_allclose(p["gammaDot"][:nslab], g, rtol=1e-9)
            sk = p["sigma_kin_rock"][:nslab]
            np.testing.assert_allclose(sk[:, 0], RHO * math.pi / 6 * (g * D / 2) ** 2, rtol=1e-9)
            np.testing.assert_allclose(sk[:, 2], 0.0, atol=1e-12)

    def test_contact_fractions(self):
        # layers alternate rock (even k) and ice (odd k) -> vertical contacts are all rock-ice;
        # add horizontal x-neighbour contacts within layers: rock-rock in even, ice-ice in odd
        at = lattice(types=lambda ix, jy, k: 2 if k % 2 == 0 else 3)
        cs = vertical_contacts(0.1)
        for k in range(NZ):
            for jy in range(NY):
                for ix in range(NX - 1):
                    cs.append((aid(ix + 1, jy, k), aid(ix, jy, k), 0, 0.01, 0, 0,
                               (ix + 1) * D, (jy + 0.5) * D, (k + 0.5) * D))
        # one contact across the periodic x boundary, rock-rock in layer 0
        cs.append((aid(0, 0, 0), aid(NX - 1, 0, 0), 1, 0.01, 0, 0, 0.0, 0.5 * D, 0.5 * D))
        write_atoms(self.A, [(1, at)], contacts=[cs])
        write_contacts(self.C, [(1, cs)])
        with self.profiles() as f:
            p = f["profiles"]
            # slab 0 (z in [0, 2D)): layers 0 (rock) and 1 (ice); contact points at z = D/2 (rr),
            # 3D/2 (ii) and D (ri)
            nrr = NY * (NX - 1) + 1
            nii = NY * (NX - 1)
            nri = NX * NY
            tot = nrr + nii + nri
            self.assertAlmostEqual(p["f_rr"][0], nrr / tot, places=12)
            self.assertAlmostEqual(p["f_ii"][0], nii / tot, places=12)
            self.assertAlmostEqual(p["f_ri"][0], nri / tot, places=12)
            self.assertEqual(p["n_rr"][0], nrr)
            np.testing.assert_allclose(p["C_i"][:NZ // 2], 0.5, rtol=1e-12)
            # the periodic contact has a branch of length D along -x: s_xx = 0.01*D/V in slab 0
            # for every x-contact; check it equals the count times that
            V = NX * D * NY * D * 2 * D
            self.assertAlmostEqual(p["sigma"][0, 0], 0.01 * D * (nrr + nii) / V, places=9)

    def assert_fails(self, where):
        r = run(["--atoms", self.A, "--contacts", self.C, "-o", self.O])
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(where, r.stderr)
        self.assertFalse(os.path.exists(self.O))
        self.assertFalse(os.path.exists(self.O + ".tmp"))
        return r.stderr

    def test_truncated_atoms(self):
        at = lattice()
        write_atoms(self.A, [(1, at), (2, at)], truncate_last=5)
        write_contacts(self.C, [(1, []), (2, [])])
        err = self.assert_fails(self.A + ":")
        self.assertIn("truncated", err)

    def test_malformed_line(self):
        at = lattice()
        write_atoms(self.A, [(1, at[:-1])])
        with open(self.A) as f:
            lines = f.readlines()
        lines[12] = "13 2 0.1 0.2 abc 0 0 0 0.0025 0.0001 0 0 0 0 0 0\n"
        with open(self.A, "w") as f:
            f.writelines(lines)
        write_contacts(self.C, [(1, [])])
        err = self.assert_fails(self.A + ":13:")
        self.assertIn("abc", err)

    def test_mismatched_frames(self):
        at = lattice()
        write_atoms(self.A, [(1, at), (2, at)])
        write_contacts(self.C, [(1, []), (3, [])])
        self.assert_fails(self.C + ":")

    def test_missing_frames(self):
        at = lattice()
        write_atoms(self.A, [(1, at), (2, at)])
        write_contacts(self.C, [(1, [])])
        err = self.assert_fails(self.C + ":")
        self.assertIn("fewer frames", err)

    def test_unknown_atom_in_contact(self):
        at = lattice()
        write_atoms(self.A, [(1, at)])
        write_contacts(self.C, [(1, [(99999, 1, 0, 0, 0, 1, 0, 0, 0)])])
        self.assert_fails(self.C)

    def test_existing_output_kept_on_error(self):
        # a failed run must not leave a new or half-written file under the output name
        with open(self.O, "w") as f:
            f.write("old")
        at = lattice()
        write_atoms(self.A, [(1, at)], truncate_last=1)
        write_contacts(self.C, [(1, [])])
        r = run(["--atoms", self.A, "--contacts", self.C, "-o", self.O])
        self.assertEqual(r.returncode, 1)
        with open(self.O) as f:
            self.assertEqual(f.read(), "old")


if __name__ == "__main__":
    if not os.path.exists(BIN):
        sys.exit("demProfiles binary not found at %s (run applications/utilities/demProfiles/Allwmake)" % BIN)
    unittest.main()
