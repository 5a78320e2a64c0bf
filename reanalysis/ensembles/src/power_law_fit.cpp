#include "grainlog/reanalysis/ensembles/power_law_fit.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "grainlog/reanalysis/ensembles/bootstrap_spread.h"
#include "grainlog/vocabulary/assertions.h"

namespace grainlog::reanalysis {

namespace {

// The points at these controls only.
std::vector<CollapsePoint> at(const std::vector<CollapsePoint>& points, const std::set<double>& controls) {
  std::vector<CollapsePoint> kept;
  for (const CollapsePoint& p : points)
    if (controls.count(p.control) > 0) kept.push_back(p);
  return kept;
}

}  // namespace

PowerLawFit fitPowerLaw(const std::vector<CollapsePoint>& points) {
  std::vector<double> x, y;
  for (const CollapsePoint& p : points)
    if (p.bound == CrossoverBound::kValue && p.control > 0.0 && p.l_star > 0.0) {
      x.push_back(std::log(p.control));
      y.push_back(std::log(p.l_star));
    }
  PowerLawFit fit;
  fit.points = static_cast<int>(x.size());
  if (x.size() < 2) return fit;
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    mx += x[k] / n;
    my += y[k] / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  if (!(sxx > 0.0)) return fit;  // one Delta, several times
  const double slope = sxy / sxx;
  fit.exponent = -slope;
  fit.amplitude = std::exp(my - slope * mx);
  double squares = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double r = y[k] - (my + slope * (x[k] - mx));
    squares += r * r;
  }
  fit.rms_log_residual = std::sqrt(squares / n);
  fit.valid = std::isfinite(fit.exponent) && std::isfinite(fit.amplitude);
  return fit;
}

PowerLawEstimate estimatePowerLaw(const std::vector<SampleCurve>& curves, int resamples, uint64_t seed) {
  GRAINLOG_ASSERT(std::all_of(curves.begin(), curves.end(),
                             [&](const SampleCurve& c) { return c.size == curves.front().size; }),
                 "a power law is fitted at one size");
  const std::vector<CollapsePoint> means = ensembleMeans(curves);
  std::set<double> values;
  for (const CollapsePoint& p : means)
    if (p.bound == CrossoverBound::kValue) values.insert(p.control);
  PowerLawEstimate estimate;
  estimate.fit = fitPowerLaw(at(means, values));
  if (!estimate.fit.valid) return estimate;
  std::mt19937_64 rng(seed);
  BootstrapSpread<2> spread;
  for (int b = 0; b < resamples; ++b) {
    // Every sample at these Delta is a value, in any resample too.
    const PowerLawFit fit = fitPowerLaw(at(ensembleMeans(resampleWithinSizes(curves, rng)), values));
    if (fit.valid) spread.add({fit.exponent, fit.amplitude});
  }
  estimate.resamples = spread.count();
  const std::array<double, 2> errors = spread.deviations();
  estimate.exponent_err = errors[0];
  estimate.amplitude_err = errors[1];
  return estimate;
}

}  // namespace grainlog::reanalysis
