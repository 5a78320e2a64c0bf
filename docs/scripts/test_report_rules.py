#!/usr/bin/python3
"""The report's rules (report_rules.py): unconstrained fits, distances in
standard errors, and readings that follow them."""
import math
import os
import sys
import unittest

import report_rules as rules


class ThreeSignificantDigits(unittest.TestCase):
    def test_numbers_keep_three_digits(self):
        self.assertEqual(rules.sig3(1.59557), "1.6")
        self.assertEqual(rules.sig3(2.2518), "2.25")
        self.assertEqual(rules.sig3(0.000271667), "0.000272")
        self.assertEqual(rules.value_with_error(1.59557, 0.144583), "1.6 +- 0.145")
        self.assertEqual(rules.sig3(float("nan")), "n/a")


class UnconstrainedFits(unittest.TestCase):
    def test_an_error_above_the_value_is_unconstrained(self):
        # The stress-rate C and d of the collapse as they came out.
        self.assertEqual(rules.fit_text(170.616, 1.23123e11, 24, 20), "unconstrained (24 points, 20 bounds)")
        self.assertEqual(rules.fit_text(2.53744, 3.27128, 24, 20), "unconstrained (24 points, 20 bounds)")
        self.assertEqual(rules.fit_text(-2.0, 2.5, 5, 0), "unconstrained (5 points, 0 bounds)")

    def test_an_error_below_the_value_keeps_the_number(self):
        self.assertEqual(rules.fit_text(1.59557, 0.144583, 24, 20), "1.6 +- 0.145 (24 points, 20 bounds)")

    def test_a_failed_fit_says_so(self):
        self.assertEqual(rules.fit_text(float("nan"), float("nan"), 10, 3), "no valid fit (10 points, 3 bounds)")

    def test_the_reading_of_an_unconstrained_fit_gives_no_distance(self):
        self.assertEqual(rules.reading(170.6, 1.2e11, "0.5", fit_points=(24, 20)),
                         "unconstrained (24 points, 20 bounds)")


    def test_a_fit_over_logs_is_unconstrained_the_same_way(self):
        # chi4's beta of the major network by Delta at N = 45000 (4 logs).
        self.assertEqual(rules.reading(0.836, 1.7, "1.8", fit_points="4 logs"), "unconstrained (4 logs)")
        self.assertEqual(rules.reading(1.6, 0.123, "1.8", fit_points="4 logs"), "within 3 s.e. (-1.63 s.e.)")


class ParametersOfOneTerm(unittest.TestCase):
    # The stress-rate collapse fitting l*/l*_null over the paper's sizes: d ran
    # away, and C, whose error is below its value, followed it over decades.
    RUNAWAY = {"nu": (0.517, 0.0506), "C": (2.73e10, 1.78e10), "d": (7.67, 22.9)}

    def test_a_parameter_sharing_a_term_with_an_unconstrained_one_is_unconstrained(self):
        partners = rules.unconstrained_partners(self.RUNAWAY)
        self.assertEqual(partners, {"C": "d"})
        self.assertEqual(rules.fit_text(2.73e10, 1.78e10, 24, 16, partners["C"]),
                         "unconstrained with d (24 points, 16 bounds)")
        self.assertEqual(rules.reading(2.73e10, 1.78e10, "0.5", (24, 16), partners["C"]),
                         "unconstrained with d (24 points, 16 bounds)")

    def test_a_c_consistent_with_zero_frees_d(self):
        self.assertEqual(rules.unconstrained_partners({"C": (0.1, 0.3), "d": (1.1, 0.2)}), {"d": "C"})

    def test_a_term_whose_parameters_are_both_constrained_keeps_them(self):
        self.assertEqual(rules.unconstrained_partners({"nu": (1.8, 0.06), "C": (1.62, 0.78), "d": (0.8, 0.14)}), {})
        # nu is in no shared term: the runaway leaves it as its own error says.
        self.assertNotIn("nu", rules.unconstrained_partners(self.RUNAWAY))

    def test_both_free_name_no_partner(self):
        self.assertEqual(rules.unconstrained_partners({"C": (170.6, 1.2e11), "d": (2.5, 3.3)}), {})


class PairedDifferences(unittest.TestCase):
    def test_only_the_keys_both_have_pair_and_the_spread_between_pairs_cancels(self):
        before = {"seed_0001": 10.0, "seed_0002": 20.0, "seed_0003": 30.0, "seed_0009": 99.0}
        after = {"seed_0001": (11.0, False), "seed_0002": (21.5, True), "seed_0003": (30.5, False)}
        mean, error, pairs = rules.paired_difference(before, after)
        self.assertEqual(pairs, 3)
        self.assertAlmostEqual(mean, 1.0)
        self.assertAlmostEqual(error, math.sqrt(0.5 ** 2 * 2 / 2 / 3))
        self.assertEqual(rules.paired_difference(before, {"seed_0004": 1.0})[2], 0)


class DistancesInStandardErrors(unittest.TestCase):
    def test_paper_values_are_parsed(self):
        self.assertEqual(rules.paper_number("~2"), (2.0, None))
        self.assertEqual(rules.paper_number("1.3 +- 0.1"), (1.3, 0.1))
        self.assertEqual(rules.paper_number("1e-5"), (1e-5, None))
        self.assertIsNone(rules.paper_number("-"))
        self.assertIsNone(rules.paper_number("none at 5e-6"))

    def test_the_distance_combines_both_errors(self):
        self.assertAlmostEqual(rules.distance(2.252, 0.029, "~2"), 0.252 / 0.029)
        self.assertAlmostEqual(rules.distance(1.6, 0.14, "1.3 +- 0.1"), 0.3 / math.hypot(0.14, 0.1))
        self.assertIsNone(rules.distance(1.6, float("nan"), "1.3"))
        self.assertIsNone(rules.distance(1.6, 0.1, "-"))

    def test_beyond_three_standard_errors_the_row_differs(self):
        # tau_c at N = 10000: 8.7 standard errors above "about 2".
        self.assertEqual(rules.reading(2.252, 0.029, "~2"), "differs by +0.252 (8.69 s.e.)")
        self.assertEqual(rules.reading(0.5295, 0.0032, "~0.5"), "differs by +0.0295 (9.22 s.e.)")

    def test_within_three_standard_errors_the_row_never_says_agrees(self):
        text = rules.reading(1.33, 0.11, "1.3 +- 0.1")
        self.assertEqual(text, "within 3 s.e. (0.202 s.e.)")
        self.assertNotIn("agree", text)

    def test_a_row_without_an_error_bar_says_so(self):
        self.assertEqual(rules.reading(0.93, float("nan"), "0.55"), "no error bar: differs by +0.38, unweighed")
        self.assertEqual(rules.reading(0.93, 0.01, "-"), "no paper value to compare")

    def test_mean_and_error_skips_missing_values(self):
        m, e, n = rules.mean_and_error([1.0, float("nan"), 3.0, None])
        self.assertEqual((m, n), (2.0, 2))
        self.assertAlmostEqual(e, 1.0)
        self.assertEqual(rules.mean_and_error([4.0])[2], 1)


NAN = (float("nan"), float("nan"))


class EquationTwoReadings(unittest.TestCase):
    # The stress rate over N = 2500, 10000, 45000 as they came out.
    stress_rate = {
        "censored": {"nu": NAN, "C": NAN, "d": NAN},
        "values": {"nu": (1.52707, 0.0384941), "C": (3.07531, 0.644683), "d": (1.08497, 0.0494335)},
        "d_fixed_1": {"nu": NAN, "C": NAN, "d_fixed": NAN},
        "power_law": [(2500, {"nu": NAN}), (10000, {"nu": (1.8816, 0.836817)}), (45000, {"nu": (1.01065, 0.0890615)})],
    }

    def test_a_minimum_only_with_bounds_read_as_values_leaves_the_term_unmeasured(self):
        text = rules.eq2_reading(self.stress_rate)
        self.assertIn("the censored fit (bounds as bounds) finds no valid minimum", text)
        self.assertIn("taking the bounds as values, nu = 1.53 +- 0.0385, C = 3.08 +- 0.645, d = 1.08 +- 0.0494", text)
        self.assertIn("with d held at 1, none", text)
        self.assertTrue(text.endswith("So the data support eq. 2 only with bounds read as values, so its "
                                      "finite-size term is not measured: it rests on lower bounds."), text)

    def test_a_censored_minimum_with_c_and_d_constrained_measures_the_term(self):
        strain = {"censored": {"nu": (1.84, 0.042), "C": (1.31, 0.59), "d": (0.751, 0.101)},
                  "values": {"nu": (1.86, 0.043), "C": (2.23, 0.59), "d": (0.857, 0.061)},
                  "d_fixed_1": {"nu": (1.85, 0.042), "C": (3.98, 0.14), "d_fixed": (1.0, 0.0)}}
        text = rules.eq2_reading(strain)
        self.assertIn("the censored fit finds nu = 1.84 +- 0.042, C = 1.31 +- 0.59, d = 0.751 +- 0.101", text)
        self.assertIn("with d held at 1, nu = 1.85 +- 0.042, C = 3.98 +- 0.14", text)
        self.assertTrue(text.endswith("eq. 2 with its finite-size term measured (a value, not a bound)."), text)

    def test_a_censored_minimum_with_d_free_does_not_measure_the_term(self):
        loose = {"censored": {"nu": (1.6, 0.14), "C": (170.6, 1.2e11), "d": (2.5, 3.3)}, "values": {"nu": NAN}}
        self.assertFalse(rules.finite_size_term(loose["censored"]))
        text = rules.eq2_reading(loose)
        self.assertIn("finds nu = 1.6 +- 0.14 with C L^-d unconstrained", text)
        self.assertTrue(text.endswith("no reading of eq. 2 fits: the finite-size term is not measured."), text)

    def test_the_power_law_says_whether_nu_drifts_with_n(self):
        drifting = rules.eq2_reading(dict(self.stress_rate, power_law=[
            (10000, {"nu": (0.3, 0.03)}), (45000, {"nu": (1.0, 0.09)})]))
        self.assertIn("nu = 0.3 +- 0.03 at N = 10000 and 1 +- 0.09 at N = 45000: it drifts (7.38 s.e.)", drifting)
        steady = rules.eq2_reading(dict(self.stress_rate, power_law=[
            (10000, {"nu": (1.0, 0.1)}), (45000, {"nu": (1.1, 0.1)})]))
        self.assertIn("it does not drift beyond 3 s.e. (0.707 s.e.)", steady)
        # N = 10000's nu of two Delta is constrained (its error below its value); N = 2500 has none.
        self.assertIn("1.88 +- 0.837 at N = 10000 and 1.01 +- 0.0891 at N = 45000", rules.eq2_reading(self.stress_rate))


if __name__ == "__main__":
    unittest.main()
