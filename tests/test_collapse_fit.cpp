// The collapse fits recover known exponents from synthetic l* data with
// noise, and their bootstrap errors cover the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grainlog/reanalysis/ensembles/collapse_fit.h"
#include "grainlog/reanalysis/ensembles/power_law_fit.h"

using namespace grainlog::reanalysis;

namespace {

// `logs` samples per size of l* = L^d / (x^e L^d + C) times log-normal noise.
std::vector<SampleCurve> syntheticCurves(const CollapseFit& truth, const std::vector<double>& sizes,
                                         const std::vector<double>& controls, int logs, double noise, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<SampleCurve> curves;
  for (double L : sizes)
    for (int s = 0; s < logs; ++s) {
      SampleCurve c{L, controls, {}, {}};
      for (double x : controls) c.l_star.push_back(collapseModel(truth, L, x) * std::exp(gauss(rng)));
      curves.push_back(c);
    }
  return curves;
}

CollapseFit model(double exponent, double c, double d) {
  CollapseFit m;
  m.exponent = exponent;
  m.c = c;
  m.d = d;
  return m;
}

}  // namespace

TEST(CollapseFit, RecoversTheFiniteSizeExponentsWithoutNoise) {
  const CollapseFit truth = model(1.3, 0.5, 1.0);  // the paper's nu, C, d
  std::vector<CollapsePoint> points;
  for (double L : {20.0, 40.0, 90.0})
    for (double delta : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4})
      points.push_back({L, delta, collapseModel(truth, L, delta)});
  const CollapseFit fit = fitCollapse(points);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.exponent, 1.3, 1e-6);
  EXPECT_NEAR(fit.c, 0.5, 1e-6);
  EXPECT_NEAR(fit.d, 1.0, 1e-6);
  EXPECT_LT(fit.rms_log_residual, 1e-8);
}

TEST(CollapseFit, RecoversExponentsFromNoisyEnsemblesWithBootstrapErrors) {
  const CollapseFit truth = model(1.3, 0.5, 1.0);  // the paper's nu, C, d
  const std::vector<SampleCurve> curves =
      syntheticCurves(truth, {20.0, 40.0, 90.0}, {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4}, 16, 0.15, 3);
  const CollapseEstimate e = estimateCollapse(curves, 100, 7);
  ASSERT_TRUE(e.fit.valid);
  EXPECT_GT(e.resamples, 90);
  EXPECT_GT(e.exponent_err, 0.0);
  EXPECT_LT(e.exponent_err, 0.3);
  EXPECT_NEAR(e.fit.exponent, 1.3, 3.5 * e.exponent_err + 0.02);
  EXPECT_NEAR(e.fit.c, 0.5, 3.5 * e.c_err + 0.02);
  EXPECT_NEAR(e.fit.d, 1.0, 3.5 * e.d_err + 0.02);
}

TEST(CollapseFit, RecoversTheStrainWindowExponent) {
  const CollapseFit truth = model(0.4, 0.5, 1.0);  // the paper's alpha
  const std::vector<SampleCurve> curves =
      syntheticCurves(truth, {30.0, 60.0}, {1.0, 3.0, 7.0, 15.0, 31.0}, 12, 0.05, 11);
  const CollapseEstimate e = estimateCollapse(curves, 60, 5);
  ASSERT_TRUE(e.fit.valid);
  EXPECT_NEAR(e.fit.exponent, 0.4, 3.5 * e.exponent_err + 0.02);
}

TEST(CollapseFit, OneSizeNeedsAFixedD) {
  const CollapseFit truth = model(1.3, 0.5, 1.0);  // the paper's nu, C, d
  std::vector<CollapsePoint> points;
  for (double delta : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4})
    points.push_back({40.0, delta, collapseModel(truth, 40.0, delta)});
  const CollapseFit fit = fitCollapse(points, 1.0);
  ASSERT_TRUE(fit.valid);
  EXPECT_DOUBLE_EQ(fit.d, 1.0);
  EXPECT_NEAR(fit.exponent, 1.3, 1e-6);
  EXPECT_NEAR(fit.c, 0.5, 1e-6);
  EXPECT_FALSE(fitCollapse({{40.0, 0.1, 3.0}, {40.0, 0.2, 2.0}}).valid) << "fewer points than parameters";
}

TEST(CollapseFit, EnsembleMeansAverageEachSizeAndControl) {
  const std::vector<SampleCurve> curves = {{20.0, {0.1, 0.2}, {2.0, 1.0}, {}},
                                           {20.0, {0.1, 0.2}, {4.0, 3.0}, {}},
                                           {40.0, {0.1, 0.2}, {8.0, 0.0}, {}}};  // l* = 0: no crossover, left out
  const std::vector<CollapsePoint> p = ensembleMeans(curves);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[0].l_star, 3.0);
  EXPECT_DOUBLE_EQ(p[1].l_star, 2.0);
  EXPECT_DOUBLE_EQ(p[2].size, 40.0);
  EXPECT_DOUBLE_EQ(p[2].l_star, 8.0);
}

TEST(CollapseFit, BoundsAreFittedAsBoundsNotAsValues) {
  // Where l* reached the cell, only l* >= that scale is known: here half the
  // true value at the two smallest Delta, and twice it where the curve was
  // flat (l* <= the second rung) at the largest.
  const CollapseFit truth = model(1.3, 0.5, 1.0);
  std::vector<CollapsePoint> censored, as_values;
  for (double L : {20.0, 40.0, 90.0})
    for (double delta : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4}) {
      CollapsePoint p{L, delta, collapseModel(truth, L, delta)};
      if (delta <= 0.01) {
        p.l_star *= 0.5;
        p.bound = CrossoverBound::kLower;
      } else if (delta == 0.4) {
        p.l_star *= 2.0;
        p.bound = CrossoverBound::kUpper;
      }
      censored.push_back(p);
      p.bound = CrossoverBound::kValue;
      as_values.push_back(p);
    }
  const CollapseFit fit = fitCollapse(censored);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.bounds, 9);
  EXPECT_NEAR(fit.exponent, 1.3, 1e-4) << "the truth respects every bound, so it fits exactly";
  EXPECT_NEAR(fit.c, 0.5, 1e-3);
  EXPECT_NEAR(fit.d, 1.0, 1e-3);
  EXPECT_LT(fit.rms_log_residual, 1e-6);
  const CollapseFit biased = fitCollapse(as_values);
  EXPECT_EQ(biased.bounds, 0);
  EXPECT_GT(biased.rms_log_residual, 0.05) << "read as values, the bounds cannot be fitted";
}

TEST(CollapseFit, TheMeanOfValuesAndBoundsOfOneKindIsABoundOfThatKind) {
  using B = CrossoverBound;
  const std::vector<SampleCurve> curves = {{20.0, {0.1, 0.2, 0.4}, {2.0, 1.0, 1.0}, {B::kValue, B::kLower, B::kUpper}},
                                           {20.0, {0.1, 0.2, 0.4}, {4.0, 3.0, 2.0}, {B::kLower, B::kValue, B::kLower}},
                                           {40.0, {0.1}, {5.0}, {}}};
  const std::vector<CollapsePoint> p = ensembleMeans(curves);
  ASSERT_EQ(p.size(), 3u) << "a mean over a lower and an upper bound is left out";
  EXPECT_DOUBLE_EQ(p[0].l_star, 3.0);
  EXPECT_EQ(p[0].bound, B::kLower);
  EXPECT_DOUBLE_EQ(p[1].l_star, 2.0);
  EXPECT_EQ(p[1].bound, B::kLower);
  EXPECT_DOUBLE_EQ(p[2].size, 40.0);
  EXPECT_EQ(p[2].bound, B::kValue) << "no bounds given: values";
}

// The power law alone at one size: l* = A Delta^-nu recovered exactly, a
// Delta where any sample is a bound left out (in every resample too), and
// fewer than two Delta no fit.
TEST(PowerLawFit, RecoversTheLawOverTheDeltaWhoseSamplesAreAllValues) {
  const std::vector<double> deltas = {0.005, 0.01, 0.02, 0.05, 0.1};
  std::vector<SampleCurve> curves;
  for (int s = 0; s < 4; ++s) {
    SampleCurve c{150.0, deltas, {}, {}};
    for (double delta : deltas) c.l_star.push_back(1.5 * std::pow(delta, -0.8) * (1.0 + 0.01 * s));
    c.bound.assign(deltas.size(), CrossoverBound::kValue);
    curves.push_back(c);
  }
  // One sample's l* at the two smallest Delta reached the cell: bounds, far below the law.
  curves[2].bound[0] = curves[2].bound[1] = CrossoverBound::kLower;
  curves[2].l_star[0] = curves[2].l_star[1] = 1.0;
  const PowerLawEstimate e = estimatePowerLaw(curves, 50, 3);
  ASSERT_TRUE(e.fit.valid);
  EXPECT_EQ(e.fit.points, 3);
  EXPECT_NEAR(e.fit.exponent, 0.8, 1e-9);
  EXPECT_NEAR(e.fit.amplitude, 1.5 * 1.015, 1e-9);  // the mean of the four samples' factors
  EXPECT_LT(e.fit.rms_log_residual, 1e-12);
  EXPECT_EQ(e.resamples, 50);
  EXPECT_LT(e.exponent_err, 1e-6) << "every resample has the same slope, to round-off";

  // Taken as values, the bounds would bend the law at the small Delta.
  std::vector<SampleCurve> as_values = curves;
  as_values[2].bound.assign(deltas.size(), CrossoverBound::kValue);
  EXPECT_GT(std::fabs(estimatePowerLaw(as_values, 0, 3).fit.exponent - 0.8), 0.05);

  std::vector<CollapsePoint> one = {{150.0, 0.1, 2.0, CrossoverBound::kValue}, {150.0, 0.05, 3.0, CrossoverBound::kLower}};
  EXPECT_FALSE(fitPowerLaw(one).valid);
}
