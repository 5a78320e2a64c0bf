// The paper's collapses of the correlation length, fitted by nonlinear
// least squares (Eigen's unsupported LevenbergMarquardt, MINPACK's lmder).
//
// Both have one form, l* = L^d / (x^e L^d + C):
//   finite size (eq. 2): x = Delta, e = nu;
//   strain window (eq. 3): x = xi = (d eps1 - d eps_p) / d eps_p, e = alpha;
// L is the system size in Dmax. Residuals are in log l* (l* spans decades
// and its error is relative). Several starts; the lowest residual wins.
// Uncertainties: a bootstrap over samples, resampling the logs of each size
// with replacement and refitting the ensemble means.
//
// A crossover that reached an end of its curve's range is a bound
// (crossover.h), and is fitted as one (censored least squares): a lower
// bound costs nothing while the model is above it and its log distance when
// the model falls below; an upper bound the other way round.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "grainlog/reanalysis/fields/crossover.h"

namespace grainlog::reanalysis {

struct CollapsePoint {
  double size = 0.0;     // L, Dmax
  double control = 0.0;  // Delta or xi
  double l_star = 0.0;   // Dmax
  CrossoverBound bound = CrossoverBound::kValue;
};

struct CollapseFit {
  double exponent = 0.0;  // nu or alpha
  double c = 0.0;
  double d = 0.0;
  double rms_log_residual = 0.0;
  bool valid = false;  // converged, with positive exponent, C and d
  int bounds = 0;      // of the fitted points, how many were bounds
};

// The model at one point.
double collapseModel(const CollapseFit& fit, double size, double control);

// Fits exponent, C and d; with `fixed_d` > 0, d is held there (one size
// alone cannot tell d).
CollapseFit fitCollapse(const std::vector<CollapsePoint>& points, double fixed_d = 0.0);

// One log's l* curve: the same controls for every log of a size.
struct SampleCurve {
  double size = 0.0;
  std::vector<double> control;
  std::vector<double> l_star;
  std::vector<CrossoverBound> bound;  // per control; empty: all values
};

// Per (size, control), the mean l* over the logs of that size. The mean of
// values and lower bounds is a lower bound (and so for upper ones); a mean
// over both kinds of bound says nothing and is left out.
std::vector<CollapsePoint> ensembleMeans(const std::vector<SampleCurve>& curves);

// The logs of each size drawn with replacement, as many as it has (the
// bootstrap's resample).
std::vector<SampleCurve> resampleWithinSizes(const std::vector<SampleCurve>& curves, std::mt19937_64& rng);

struct CollapseEstimate {
  CollapseFit fit;                                      // on all samples
  double exponent_err = 0.0, c_err = 0.0, d_err = 0.0;  // bootstrap standard deviations
  int resamples = 0;                                    // that gave a valid fit
};

CollapseEstimate estimateCollapse(const std::vector<SampleCurve>& curves, int resamples, uint64_t seed,
                                  double fixed_d = 0.0);

}  // namespace grainlog::reanalysis
