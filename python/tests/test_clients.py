"""The exports opened by the clients researchers use, and checked value for
value against the log as the Python reader gives it: MDAnalysis opens the
H5MD file (3D box, convert_units=False), the LAMMPS dump (by its
extension, with masses and 3D forces) and the LAMMPS data file; VTK's XML
reader opens both .pvd series (grains and contacts apart, binary). Every
file calls the total velocity vx, vy (or `velocity`) and the fluctuating
one ux, uy (`fluctuating_velocity`). The clients are Debian's
python3-mdanalysis and python3-vtk9, which scripts/setup.sh installs."""
import os
import unittest
import warnings
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import grainlog
from conftest import client, run


class Exported(unittest.TestCase):
    """The moving log, every export of it, and its snapshots read (a
    TestCase for its assertion methods)."""

    def __init__(self, log_dir, sim, reanalyze, directory):
        super().__init__()
        self.dir, self.log_dir = directory, log_dir
        self.log = grainlog.open_log(log_dir)
        self.snaps = [s.read() for s in self.log.snapshots]
        self.moving = max(range(len(self.snaps)), key=lambda k: np.abs(self.snaps[k]["cell_rate"]).max())
        for fmt in ("h5md", "vtk", "lammps-dump", "csv"):
            run(reanalyze, "export", log_dir, "--snapshots", "all", "--format", fmt, "--author", "A. Tester",
                "--out", os.path.join(directory, fmt))
        self.state = self.log.snapshots[self.moving].path
        for ext in ("data", "csv"):
            run(sim, "--convert", self.state, os.path.join(directory, "converted." + ext))


@pytest.fixture(scope="module")
def exported(moving_log_dir, sim, reanalyze, tmp_path_factory):
    return Exported(moving_log_dir, sim, reanalyze, str(tmp_path_factory.mktemp("clients")))


def test_the_cell_moves_in_the_chosen_snapshot(exported):
    self = exported
    s = self.snaps[self.moving]
    assert np.abs(s["velocity"] - s["fluctuating_velocity"]).max() > 1e-6


def test_mdanalysis_opens_the_h5md_file(exported):
    mda = client("MDAnalysis", "python3-mdanalysis")
    self = exported
    path = os.path.join(self.dir, "h5md", "trajectory.h5md")
    # The model's units are no SI units, so the file names none, and then
    # MDAnalysis needs convert_units=False, which its Universe(path) does not
    # pass through in 2.4 (its atom count takes no keywords): an empty
    # Universe loads it.
    u = mda.Universe.empty(len(self.log.radius), trajectory=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        u.load_new(path, format="H5MD", convert_units=False)
    self.assertEqual(len(u.trajectory), len(self.snaps))
    for ts, s in zip(u.trajectory, self.snaps):
        self.assertEqual(ts.data["step"], s["step"])
        self.assertAlmostEqual(ts.time, s["time"], places=9)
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


def test_mdanalysis_reads_the_lammps_data_file_with_total_velocities(exported):
    mda = client("MDAnalysis", "python3-mdanalysis")
    self = exported
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        u = mda.Universe(os.path.join(self.dir, "converted.data"), atom_style="id type diameter density x y z",
                         convert_units=False)
    s = self.snaps[self.moving]
    self.assertEqual(u.atoms.n_atoms, len(s["id"]))
    np.testing.assert_array_equal(u.atoms.ids, s["id"] + 1)  # LAMMPS ids are 1-based
    np.testing.assert_allclose(u.atoms.positions[:, :2], s["position"], rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(u.atoms.velocities[:, :2], s["velocity"], rtol=1e-5, atol=1e-9)


def test_vtk_reads_the_grain_and_contact_series(exported):
    vtk = client("vtk", "python3-vtk9")
    self = exported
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
                np.testing.assert_array_equal(vtk_to_numpy(data.GetArray("force"))[:, :2], s["force"])
                np.testing.assert_array_equal(vtk_to_numpy(data.GetArray("torque")), s["torque"])
                fields = grid.GetFieldData()
                np.testing.assert_array_equal(vtk_to_numpy(fields.GetArray("cell"))[0], s["cell"])
                np.testing.assert_array_equal(vtk_to_numpy(fields.GetArray("cell_rate"))[0], s["cell_rate"])
            else:
                touching = s["contacts"]["touching"]
                self.assertEqual(grid.GetNumberOfCells(), int(touching.sum()))
                np.testing.assert_array_equal(vtk_to_numpy(grid.GetCellData().GetArray("normal_force")),
                                              s["contacts"]["fn"][touching])


def test_every_table_names_the_total_velocity_vx(exported):
    self = exported
    s = self.snaps[self.moving]
    dump = os.path.join(self.dir, "lammps-dump", "dump.lammpsdump")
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
    np.testing.assert_array_equal(np.c_[grains["fx"], grains["fy"]], s["force"])
    np.testing.assert_array_equal(grains["torque"], s["torque"])
    table = np.genfromtxt(os.path.join(self.dir, "converted.csv"), delimiter=",", names=True, skip_header=3)
    np.testing.assert_allclose(np.c_[table["vx"], table["vy"]], s["velocity"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(np.c_[table["ux"], table["uy"]], s["fluctuating_velocity"], rtol=1e-12, atol=1e-15)


def test_mdanalysis_opens_the_lammps_dump_by_its_name_with_masses_and_forces(exported):
    mda = client("MDAnalysis", "python3-mdanalysis")
    self = exported
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        u = mda.Universe(os.path.join(self.dir, "lammps-dump", "dump.lammpsdump"))
    self.assertEqual(len(u.trajectory), len(self.snaps))
    s = self.snaps[self.moving]
    u.trajectory[self.moving]
    order = np.argsort(u.atoms.ids)
    np.testing.assert_allclose(u.atoms.positions[order][:, :2], s["position"], rtol=1e-6, atol=1e-5)
    # The masses and 3D forces are in the file (this MDAnalysis's dump
    # parser keeps positions and velocities only).
    dump = open(os.path.join(self.dir, "lammps-dump", "dump.lammpsdump")).read()
    frame = next(p for p in dump.split("ITEM: TIMESTEP\n") if p.startswith("%d\n" % s["step"]))
    header = frame.split("ITEM: ATOMS ")[1].split("\n")[0].split()
    atoms = np.array([r.split() for r in frame.split("ITEM: ATOMS ")[1].split("\n")[1:] if r], dtype=float)
    atoms = atoms[np.argsort(atoms[:, header.index("id")])]
    np.testing.assert_allclose(atoms[:, [header.index("fx"), header.index("fy")]], s["force"], rtol=1e-12, atol=1e-15)
    self.assertTrue((atoms[:, header.index("fz")] == 0).all())
    # The slab is the H5MD box's: z within +-Rmax, its side the largest diameter.
    bounds = frame.split("ITEM: BOX BOUNDS pp pp ff\n")[1].split("\n")[2].split()
    self.assertEqual([float(b) for b in bounds], [-s["radius"].max(), s["radius"].max()])
    np.testing.assert_allclose(u.dimensions[2], 2 * s["radius"].max(), rtol=1e-6)
    np.testing.assert_allclose(atoms[:, header.index("mass")], s["mass"], rtol=1e-15)
