#!/usr/bin/python3
"""The tables of "Why tau_c differs" (why_tau_c_table.py) on series built by
hand: tau_c and the measures where the I rule puts them, paired shifts as
the mean and standard error of per-packing differences, a coarser macro
interval by subsampling, a strain-controlled run's peak of tau, and the
archive read back as the runs were."""
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import why_tau_c_table as table  # noqa: E402

M_MEAN = 0.25  # sqrt: I = 0.5 |d eps1/dt|


def made_series(rates, tau_step=0.01, every=1000):
    """A run whose strain rate over each 1000-step interval is `rates[k]`
    (dt = 1 per step), tau rising by tau_step per interval."""
    n = len(rates) + 1
    step = np.arange(n, dtype=float) * every
    eps1 = np.concatenate([[0.0], np.cumsum(np.asarray(rates) * every)])
    ly = 1.0 - eps1
    tau = tau_step * np.arange(n)
    onsets = np.arange(n, dtype=float) * 10
    return table.series(step, step.copy(), np.ones(n), 1.0 + tau, ly, M_MEAN, None, onsets)


class TheIRule(unittest.TestCase):
    def test_tau_c_is_the_sample_after_the_last_one_below_the_threshold(self):
        quiet, loud = 1e-4, 1e-3  # I = 0.5e-4 and 0.5e-3
        s = made_series([quiet] * 50 + [loud] * 10)
        m = table.measures(s)
        self.assertAlmostEqual(m["tau_c"], 0.51)  # row 51: the first interval with I above 1e-4
        self.assertAlmostEqual(m["first_tau_above"], 0.51)
        self.assertAlmostEqual(m["max_i_below_09"], 0.5e-4)
        self.assertAlmostEqual(m["eps1_at_tau_c"], s["eps1"][51])
        self.assertAlmostEqual(m["onsets_per_eps1"], 510 / s["eps1"][51])

    def test_a_burst_before_tau_c_is_its_largest_i_not_its_tau_c(self):
        s = made_series([1e-4] * 20 + [3e-4] + [1e-4] * 29 + [1e-3] * 10)
        m = table.measures(s)
        self.assertAlmostEqual(m["tau_c"], 0.51)
        self.assertAlmostEqual(m["first_tau_above"], 0.21)
        self.assertAlmostEqual(m["max_i_below_09"], 1.5e-4)

    def test_a_coarser_interval_averages_the_rate_over_it(self):
        s = made_series([1e-4] * 49 + [1e-3] + [1e-4] * 10 + [1e-3] * 10)
        coarse = table.resampled(s, 5000)
        np.testing.assert_array_equal(coarse["step"], s["step"][::5])
        self.assertAlmostEqual(coarse["inertial_number"][10], 0.5 * (4 * 1e-4 + 1e-3) / 5)


class PairedShifts(unittest.TestCase):
    def test_the_shift_is_the_mean_of_per_packing_differences(self):
        packings = {}
        for k, (a, b) in enumerate([(2.0, 2.2), (2.1, 2.2), (1.9, 2.2)]):
            packings["seed_%d" % k] = ("", {"scene": (None, {"tau_c": a}), "inertial": (None, {"tau_c": b})})
        packings["seed_9"] = ("", {"scene": (None, {"tau_c": 2.0})})  # unpaired: left out
        diffs = table.paired(packings, "scene", "inertial")
        self.assertEqual(len(diffs), 3)
        m, se, n = table.mean_se(diffs)
        self.assertAlmostEqual(m, 0.2)
        self.assertAlmostEqual(se, np.std([0.2, 0.1, 0.3], ddof=1) / math.sqrt(3))
        self.assertEqual(n, 3)


class TheStrength(unittest.TestCase):
    def test_a_strain_controlled_run_gives_its_peak_and_no_tau_c(self):
        s = made_series([1e-5] * 60)
        s["tau"] = np.concatenate([np.linspace(0.0, 2.3, 40), np.linspace(2.2, 2.1, 21)])
        m = table.run_measures("strength_defaults", s)
        self.assertEqual(set(m), {"peak_tau", "eps1_at_peak"})
        self.assertAlmostEqual(m["peak_tau"], 2.3)
        self.assertAlmostEqual(m["eps1_at_peak"], s["eps1"][39])

    def test_strength_runs_stay_out_of_the_stress_controlled_tables(self):
        runs = {"defaults": (None, {"tau_c": 2.2}), "strength_defaults": (None, {"peak_tau": 2.3})}
        packings = {"seed_1": ("", runs)}
        self.assertEqual(table.run_names(packings), ["defaults"])
        self.assertEqual(table.run_names(packings, strength=True), ["strength_defaults"])


class LammpsRuns(unittest.TestCase):
    def test_every_lammps_thermo_of_a_packing_is_a_run_listed_first(self):
        with tempfile.TemporaryDirectory() as seed_dir:
            with open(os.path.join(seed_dir, "packing.data"), "w") as f:
                f.write("x\n\n2 atoms\n\nAtoms # sphere\n\n1 1 1.0 1.5 0 0 0\n2 1 1.0 1.5 0.5 0.5 0\n")
            with open(os.path.join(seed_dir, "dt.txt"), "w") as f:
                f.write("0.1\n")
            for k, name in enumerate(table.LAMMPS_RUNS):
                with open(os.path.join(seed_dir, name + ".thermo"), "w") as f:
                    for row in range(60):  # I about 1e-6, then above 1e-4 in the last ten rows
                        ly = 10.0 - 0.001 * min(row, 50) - (k + 1) * 0.3 * max(row - 50, 0)
                        f.write("%d 1.0 %.6f 10.0 %.6f 0\n" % (1000 * row, 1.0 + 0.01 * row, ly))
            runs = table.runs_of(seed_dir)
            self.assertEqual(set(runs), set(table.LAMMPS_RUNS))
            packings = {"seed_1": (seed_dir, dict(runs, defaults=(None, {"tau_c": 2.2})))}
            self.assertEqual(table.run_names(packings), list(table.LAMMPS_RUNS) + ["defaults"])
            for name in table.LAMMPS_RUNS:  # the sample after the last quiet one, row 51
                series, measures = runs[name]
                self.assertAlmostEqual(measures["tau_c"], series["tau"][51], msg=name)
                self.assertLess(measures["max_i_below_09"], 1e-5, msg=name)


class TheArchive(unittest.TestCase):
    def test_runs_read_back_from_the_archive_give_the_same_measures(self):
        with tempfile.TemporaryDirectory() as work:
            seed_dir = os.path.join(work, "seed_1")
            os.makedirs(seed_dir)
            with open(os.path.join(seed_dir, "packing.data"), "w") as f:
                # Two disks of diameter 1, density 3/2 as LAMMPS writes it: mass pi/4 each.
                f.write("x\n\n2 atoms\n\nAtoms # sphere\n\n1 1 1.0 1.5 0 0 0\n2 1 1.0 1.5 0.5 0.5 0\n")
            s = made_series([1e-4] * 30 + [2e-3] * 5)
            packings = {"seed_1": (seed_dir, {"scene": (s, table.measures(s))})}
            out = os.path.join(work, "archive")
            table.archive(packings, out)
            back = table.runs_of(os.path.join(out, "seed_1"))
            self.assertEqual(set(back), {"scene"})
            mass = table.mean_mass(os.path.join(seed_dir, "packing.data"))
            expected = table.measures(table.series(s["step"], s["time"], s["sigma_xx"], s["sigma_yy"], s["ly"], mass,
                                                   None, s["onsets"]))
            for key, value in expected.items():
                self.assertAlmostEqual(back["scene"][1][key], value, places=9, msg=key)
            written = open(os.path.join(out, "seed_1", "scene.csv.gz"), "rb").read()
            table.archive(packings, out)
            self.assertEqual(open(os.path.join(out, "seed_1", "scene.csv.gz"), "rb").read(), written,
                             "archiving the same series again writes the same bytes")
            self.assertEqual(written[4:8], b"\0\0\0\0", "no time stamp in the gzip header")


if __name__ == "__main__":
    unittest.main()
