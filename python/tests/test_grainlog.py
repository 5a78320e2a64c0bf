"""The Python reader against the C++ tools on a real log, value for value.

    GRAINLOG_SIM=... GRAINLOG_REANALYZE=... /usr/bin/python3 -m unittest python/tests/test_grainlog.py

A short biaxial test of 150 grains is simulated once; then the events and
the macro series read here must equal `grainlog-reanalyze events` and
`macro` (forces to float32's last bit: the CSV's 9 digits round-trip
float32), a step range must be the full read's slice, a snapshot must equal
`export --format csv`, and damage must be refused with its byte offset.
"""
import io
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import grainlog  # noqa: E402

from programs import REANALYZE, SIM, run, short_biaxial_log  # noqa: E402


def table(text):
    return np.genfromtxt(io.StringIO(text), delimiter=",", names=True, dtype=None, encoding=None)


class RealLog(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="grainlog_python_")
        cls.log_dir = short_biaxial_log(cls.dir, 2e-5)
        cls.log = grainlog.open(cls.log_dir)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def test_events_are_the_cpp_tools_value_for_value(self):
        ev = self.log.events()
        ref = table(run(REANALYZE, "events", self.log_dir))
        self.assertGreater(len(ref), 100)
        self.assertEqual(len(ev["step"]), len(ref))
        for column in ("step", "i", "j"):
            np.testing.assert_array_equal(ev[column], ref[column], err_msg=column)
        for column in ("fn", "ft"):
            np.testing.assert_array_equal(ev[column], ref[column].astype(np.float32), err_msg=column)
        self.assertEqual(self.log.stream_end[0], "complete")

    def test_a_step_range_is_the_full_reads_slice(self):
        ev = self.log.events()
        lo, hi = int(np.percentile(ev["step"], 30)), int(np.percentile(ev["step"], 60))
        part = self.log.events(from_step=lo, to_step=hi)
        keep = (ev["step"] >= lo) & (ev["step"] <= hi)
        self.assertGreater(keep.sum(), 10)
        for column in ev:
            np.testing.assert_array_equal(part[column], ev[column][keep], err_msg=column)

    def test_the_macro_series_is_the_cpp_tools(self):
        macro = self.log.macro()
        ref = table(run(REANALYZE, "macro", self.log_dir))
        self.assertEqual(len(macro), len(ref))
        for column in ref.dtype.names:
            if column == "phase":
                self.assertEqual(list(macro[column]), list(ref[column]))
            elif column in ("step", "contacts"):
                np.testing.assert_array_equal(macro[column], ref[column], err_msg=column)
            else:
                # The CSV prints 10 significant digits, 6 for some columns.
                np.testing.assert_allclose(macro[column], ref[column], rtol=5e-6, atol=1e-300, err_msg=column)
        self.assertEqual(self.log.config["biaxial.dsigma1"], "2e-05")
        self.assertEqual(self.log.outcome["stop_reason"], "biaxial.stop_tau")

    def test_a_snapshot_is_the_exported_one(self):
        snapshot = self.log.snapshots[len(self.log.snapshots) // 2]
        state = snapshot.read()
        out = os.path.join(self.dir, "export")
        run(REANALYZE, "export", self.log_dir, "--snapshots", "%d:%d" % (snapshot.step, snapshot.step),
            "--format", "csv", "--out", out)
        grains = table(open(os.path.join(out, "grains_%012d.csv" % snapshot.step)).read())
        np.testing.assert_array_equal(state["id"], grains["id"])
        np.testing.assert_allclose(state["position"][:, 0], grains["x"], rtol=1e-15)
        np.testing.assert_allclose(state["unwrapped"][:, 1], grains["y_unwrapped"], rtol=1e-15)
        np.testing.assert_allclose(state["velocity"][:, 0], grains["vx"], rtol=1e-14, atol=1e-300)
        np.testing.assert_allclose(state["fluctuating_velocity"][:, 1], grains["uy"], rtol=1e-15, atol=1e-300)
        np.testing.assert_allclose(state["spin"], grains["spin"], rtol=1e-15, atol=1e-300)
        self.assertEqual(state["step"], snapshot.step)
        self.assertTrue((state["contacts"]["i"] < state["contacts"]["j"]).all())

    def test_a_summary_holds_the_logs_biaxial_macro_series_and_its_slip_events_per_row(self):
        path = os.path.join(self.dir, "run.summary.h5")
        run(REANALYZE, "summarize", self.log_dir, "--out", path)
        s = grainlog.open_summary(path)
        m = self.log.macro()
        b = m[m["phase"] == "biaxial"]
        for name in b.dtype.names:
            np.testing.assert_array_equal(s.macro[name], b[name], err_msg=name)
        self.assertEqual(s.outcome, self.log.outcome)
        steps = self.log.events()["step"]
        rows = np.searchsorted(b["step"], steps, side="left")  # the first row at or after each onset
        expected = np.bincount(rows[rows < len(b)], minlength=len(b))
        np.testing.assert_array_equal(s.slip_events, expected)
        self.assertGreater(s.slip_events.sum(), 100)

    def test_the_docs_worked_example_runs_as_written(self):
        root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
        text = open(os.path.join(root, "docs", "python.md")).read()
        example = text.split("## Figure 2")[1].split("```python\n")[1].split("```")[0]
        example = example.replace('"runs/campaign_small/n2500/seed_0001"', repr(self.log_dir))
        example = example.replace('sys.path.insert(0, "python")', "sys.path.insert(0, %r)" % os.path.join(root, "python"))
        done = subprocess.run([sys.executable, "-c", example], cwd=self.dir, capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("slip onsets; tau_c =", done.stdout)
        self.assertGreater(os.path.getsize(os.path.join(self.dir, "figure2_python.png")), 10000)

    def test_damage_is_refused_with_its_byte_offset_and_an_incomplete_end_is_not(self):
        damaged = os.path.join(self.dir, "damaged")
        shutil.copytree(self.log_dir, damaged)
        stream = os.path.join(damaged, "stream.glog")
        data = bytearray(open(stream, "rb").read())
        data[60] ^= 0xFF  # inside the first block's payload (its header is 48 bytes)
        open(stream, "wb").write(bytes(data))
        with self.assertRaisesRegex(grainlog.FormatError, "block at byte 0: damaged payload"):
            grainlog.open(damaged).events()
        data[60] ^= 0xFF
        open(stream, "wb").write(bytes(data[:-7]))  # a log being written
        cut = grainlog.open(damaged)
        ev = cut.events()
        self.assertEqual(cut.stream_end[0], "truncated")
        self.assertLess(len(ev["step"]), len(self.log.events()["step"]))


if __name__ == "__main__":
    unittest.main()
