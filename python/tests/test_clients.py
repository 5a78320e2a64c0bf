"""The exports opened by the clients researchers use, and checked value for
value against the log as the Python reader gives it:

    GRAINLOG_SIM=... GRAINLOG_REANALYZE=... /usr/bin/python3 -m unittest python/tests/test_clients.py

MDAnalysis opens the H5MD file (3D box, convert_units=False) and the LAMMPS
data file; VTK's XML reader opens both .pvd series (grains and contacts
apart, binary). Every file calls the total velocity vx, vy (or `velocity`)
and the fluctuating one ux, uy (`fluctuating_velocity`). A client that
Debian does not have installed here is skipped, saying so.
"""
import os
import shutil
import sys
import tempfile
import unittest
import warnings
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import grainlog  # noqa: E402

from programs import REANALYZE, SIM, run, short_biaxial_log  # noqa: E402


def client(name):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return __import__(name)
    except ImportError:
        return None


mda = client("MDAnalysis")
vtk = client("vtk")


class Exports(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="grainlog_clients_")
        # Loaded fast enough that the cell moves: total and fluctuating velocities differ.
        cls.log_dir = short_biaxial_log(cls.dir, 1e-4)
        cls.log = grainlog.open(cls.log_dir)
        cls.snaps = [s.read() for s in cls.log.snapshots]
        cls.moving = max(range(len(cls.snaps)), key=lambda k: np.abs(cls.snaps[k]["cell_rate"]).max())
        for fmt in ("h5md", "vtk", "lammps-dump", "csv"):
            run(REANALYZE, "export", cls.log_dir, "--snapshots", "all", "--format", fmt, "--author", "A. Tester",
                "--out", os.path.join(cls.dir, fmt))
        cls.state = cls.log.snapshots[cls.moving].path
        for ext in ("data", "csv"):
            run(SIM, "--convert", cls.state, os.path.join(cls.dir, "converted." + ext))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def test_the_cell_moves_in_the_chosen_snapshot(self):
        s = self.snaps[self.moving]
        self.assertGreater(np.abs(s["velocity"] - s["fluctuating_velocity"]).max(), 1e-6)

    @unittest.skipIf(mda is None, "python3-mdanalysis is not installed")
    def test_mdanalysis_opens_the_h5md_file(self):
        path = os.path.join(self.dir, "h5md", "trajectory.h5md")
        u = mda.Universe.empty(len(self.log.radius), trajectory=True)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            u.load_new(path, format="H5MD", convert_units=False)
        self.assertEqual(len(u.trajectory), len(self.snaps))
        for ts, s in zip(u.trajectory, self.snaps):
            self.assertEqual(ts.data["step"], s["step"])
            np.testing.assert_array_equal(ts.dimensions[:2].astype(float), s["cell"].astype(np.float32))
            self.assertAlmostEqual(float(ts.dimensions[2]), 2 * s["radius"].max(), places=5)
            np.testing.assert_allclose(u.atoms.positions[:, :2], s["position"], rtol=1e-6, atol=1e-6)
            np.testing.assert_allclose(u.atoms.velocities[:, :2], s["velocity"], rtol=1e-6, atol=1e-9)
            self.assertTrue((u.atoms.positions[:, 2] == 0).all())
        import h5py
        with h5py.File(path, "r") as f:
            self.assertEqual(f["h5md/author"].attrs["name"].decode(), "A. Tester")
            self.assertTrue(f["h5md/creator"].attrs["version"].decode().startswith("0."))
            self.assertIn("Dmax", f["parameters"].attrs["units"].decode())

    @unittest.skipIf(mda is None, "python3-mdanalysis is not installed")
    def test_mdanalysis_reads_the_lammps_data_file_with_total_velocities(self):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            u = mda.Universe(os.path.join(self.dir, "converted.data"), atom_style="id type diameter density x y z",
                             convert_units=False)
        s = self.snaps[self.moving]
        self.assertEqual(u.atoms.n_atoms, len(s["id"]))
        np.testing.assert_array_equal(u.atoms.ids, s["id"] + 1)  # LAMMPS ids are 1-based
        np.testing.assert_allclose(u.atoms.positions[:, :2], s["position"], rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(u.atoms.velocities[:, :2], s["velocity"], rtol=1e-5, atol=1e-9)

    @unittest.skipIf(vtk is None, "python3-vtk9 is not installed")
    def test_vtk_reads_the_grain_and_contact_series(self):
        from vtk.util.numpy_support import vtk_to_numpy
        for kind in ("grains", "contacts"):
            series = ET.parse(os.path.join(self.dir, "vtk", kind + ".pvd")).getroot().find("Collection")
            files = [d.get("file") for d in series.findall("DataSet")]
            self.assertEqual(len(files), len(self.snaps), kind)
            for name, s in zip(files, self.snaps):
                self.assertIn(kind, name)
                reader = vtk.vtkXMLUnstructuredGridReader()
                reader.SetFileName(os.path.join(self.dir, "vtk", name))
                reader.Update()
                grid = reader.GetOutput()
                self.assertIn(b"appended", open(os.path.join(self.dir, "vtk", name), "rb").read(2000))
                if kind == "grains":
                    data = grid.GetPointData()
                    points = vtk_to_numpy(grid.GetPoints().GetData())
                    np.testing.assert_array_equal(points[:, :2], s["position"])
                    np.testing.assert_array_equal(vtk_to_numpy(data.GetArray("diameter")), 2 * s["radius"])
                    np.testing.assert_array_equal(vtk_to_numpy(data.GetArray("velocity"))[:, :2], s["velocity"])
                    np.testing.assert_array_equal(vtk_to_numpy(data.GetArray("fluctuating_velocity"))[:, :2],
                                                  s["fluctuating_velocity"])
                    np.testing.assert_array_equal(vtk_to_numpy(data.GetArray("id")), s["id"])
                else:
                    touching = s["contacts"]["touching"]
                    self.assertEqual(grid.GetNumberOfCells(), int(touching.sum()))
                    np.testing.assert_array_equal(vtk_to_numpy(grid.GetCellData().GetArray("normal_force")),
                                                  s["contacts"]["fn"][touching])

    def test_every_table_names_the_total_velocity_vx(self):
        s = self.snaps[self.moving]
        dump = os.path.join(self.dir, "lammps-dump", "dump.lammpstrj")
        with open(dump) as f:
            lines = f.read().split("ITEM: TIMESTEP\n")
        frame = next(part for part in lines if part.startswith("%d\n" % s["step"]))
        header = frame.split("ITEM: ATOMS ")[1].split("\n")[0].split()
        atoms = np.array([r.split() for r in frame.split("ITEM: ATOMS ")[1].split("\n")[1:] if r], dtype=float)
        order = np.argsort(atoms[:, header.index("id")])
        np.testing.assert_allclose(atoms[order][:, [header.index("vx"), header.index("vy")]], s["velocity"],
                                   rtol=1e-12, atol=1e-15)
        grains = np.genfromtxt(os.path.join(self.dir, "csv", "grains_%012d.csv" % s["step"]), delimiter=",",
                               names=True)
        np.testing.assert_allclose(np.c_[grains["vx"], grains["vy"]], s["velocity"], rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(np.c_[grains["ux"], grains["uy"]], s["fluctuating_velocity"], rtol=1e-12, atol=1e-15)
        table = np.genfromtxt(os.path.join(self.dir, "converted.csv"), delimiter=",", names=True, skip_header=3)
        np.testing.assert_allclose(np.c_[table["vx"], table["vy"]], s["velocity"], rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(np.c_[table["ux"], table["uy"]], s["fluctuating_velocity"], rtol=1e-12, atol=1e-15)


if __name__ == "__main__":
    unittest.main()
