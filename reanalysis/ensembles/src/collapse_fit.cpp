#include "grainlog/reanalysis/ensembles/collapse_fit.h"

#include <unsupported/Eigen/NonLinearOptimization>

#include "grainlog/reanalysis/ensembles/bootstrap_spread.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace grainlog::reanalysis {

namespace {

// Residuals r_i = log l*_i - log model_i for MINPACK, parameters
// (exponent, C, d) or (exponent, C) with d fixed.
struct CollapseResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const std::vector<CollapsePoint>& points;
  double fixed_d;

  int inputs() const { return fixed_d > 0.0 ? 2 : 3; }
  int values() const { return static_cast<int>(points.size()); }
  double d(const Eigen::VectorXd& x) const { return fixed_d > 0.0 ? fixed_d : x[2]; }

  double logModel(const CollapsePoint& p, const Eigen::VectorXd& x) const {
    const double scaled = std::pow(p.control, x[0]) * std::pow(p.size, d(x));
    return d(x) * std::log(p.size) - std::log(scaled + x[1]);
  }

  // log l* - log model; a bound the model respects leaves no residual.
  static double censored(const CollapsePoint& p, double residual) {
    if (p.bound == CrossoverBound::kLower) return std::max(0.0, residual);
    if (p.bound == CrossoverBound::kUpper) return std::min(0.0, residual);
    return residual;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    for (size_t i = 0; i < points.size(); ++i)
      r[static_cast<Eigen::Index>(i)] = censored(points[i], std::log(points[i].l_star) - logModel(points[i], x));
    return 0;
  }

  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
    for (size_t i = 0; i < points.size(); ++i) {
      const CollapsePoint& p = points[i];
      const auto row = static_cast<Eigen::Index>(i);
      const bool active = censored(p, std::log(p.l_star) - logModel(p, x)) != 0.0 || p.bound == CrossoverBound::kValue;
      const double scaled = std::pow(p.control, x[0]) * std::pow(p.size, d(x));
      const double denominator = scaled + x[1];
      const double on = active ? 1.0 : 0.0;
      j(row, 0) = on * scaled * std::log(p.control) / denominator;
      j(row, 1) = on / denominator;
      if (fixed_d <= 0.0) j(row, 2) = -on * std::log(p.size) * x[1] / denominator;
    }
    return 0;
  }
};

CollapseFit fitFrom(const std::vector<CollapsePoint>& points, double fixed_d, double e0, double c0, double d0) {
  CollapseResiduals residuals{points, fixed_d};
  Eigen::VectorXd x(residuals.inputs());
  x[0] = e0;
  x[1] = c0;
  if (fixed_d <= 0.0) x[2] = d0;
  Eigen::LevenbergMarquardt<CollapseResiduals> lm(residuals);
  lm.parameters.maxfev = 2000;
  const auto status = lm.minimize(x);
  CollapseFit fit;
  fit.exponent = x[0];
  fit.c = x[1];
  fit.d = residuals.d(x);
  Eigen::VectorXd r(residuals.values());
  residuals(x, r);
  fit.rms_log_residual = std::sqrt(r.squaredNorm() / static_cast<double>(points.size()));
  // 1-4 converged; 6-8: tolerances below machine precision, at the minimum too.
  using namespace Eigen::LevenbergMarquardtSpace;
  const bool converged = (status >= RelativeReductionTooSmall && status <= CosinusTooSmall) ||
                         (status >= FtolTooSmall && status <= GtolTooSmall);
  fit.valid = converged && fit.exponent > 0.0 && fit.c > 0.0 && fit.d > 0.0 && std::isfinite(fit.rms_log_residual);
  return fit;
}

}  // namespace

double collapseModel(const CollapseFit& fit, double size, double control) {
  const double ld = std::pow(size, fit.d);
  return ld / (std::pow(control, fit.exponent) * ld + fit.c);
}

CollapseFit fitCollapse(const std::vector<CollapsePoint>& points, double fixed_d) {
  std::vector<CollapsePoint> usable;
  for (const CollapsePoint& p : points)
    if (p.size > 0.0 && p.control > 0.0 && p.l_star > 0.0) usable.push_back(p);
  CollapseFit best;
  for (const CollapsePoint& p : usable) best.bounds += p.bound != CrossoverBound::kValue;
  const size_t parameters = fixed_d > 0.0 ? 2 : 3;
  if (usable.size() <= parameters) return best;
  for (double e0 : {0.5, 1.0, 1.5, 2.5})
    for (double c0 : {0.1, 1.0, 10.0})
      for (double d0 : {0.5, 1.0, 1.5}) {
        const CollapseFit fit = fitFrom(usable, fixed_d, e0, c0, d0);
        if (fit.valid && (!best.valid || fit.rms_log_residual < best.rms_log_residual)) {
          const int bounds = best.bounds;
          best = fit;
          best.bounds = bounds;
        }
        if (fixed_d > 0.0) break;  // d0 unused
      }
  return best;
}

std::vector<CollapsePoint> ensembleMeans(const std::vector<SampleCurve>& curves) {
  struct Sum {
    double l_star = 0.0;
    int n = 0;
    bool lower = false, upper = false;
  };
  std::map<std::pair<double, double>, Sum> sums;
  for (const SampleCurve& c : curves)
    for (size_t k = 0; k < c.control.size(); ++k) {
      if (!(c.l_star[k] > 0.0)) continue;
      Sum& s = sums[{c.size, c.control[k]}];
      s.l_star += c.l_star[k];
      ++s.n;
      const CrossoverBound b = k < c.bound.size() ? c.bound[k] : CrossoverBound::kValue;
      s.lower = s.lower || b == CrossoverBound::kLower;
      s.upper = s.upper || b == CrossoverBound::kUpper;
    }
  std::vector<CollapsePoint> points;
  for (const auto& [key, sum] : sums) {
    if (sum.lower && sum.upper) continue;
    const CrossoverBound bound = sum.lower   ? CrossoverBound::kLower
                                 : sum.upper ? CrossoverBound::kUpper
                                             : CrossoverBound::kValue;
    points.push_back({key.first, key.second, sum.l_star / sum.n, bound});
  }
  return points;
}

std::vector<SampleCurve> resampleWithinSizes(const std::vector<SampleCurve>& curves, std::mt19937_64& rng) {
  std::map<double, std::vector<size_t>> by_size;
  for (size_t k = 0; k < curves.size(); ++k) by_size[curves[k].size].push_back(k);
  std::vector<SampleCurve> resampled;
  for (const auto& [size, members] : by_size) {
    std::uniform_int_distribution<size_t> pick(0, members.size() - 1);
    for (size_t k = 0; k < members.size(); ++k) resampled.push_back(curves[members[pick(rng)]]);
  }
  return resampled;
}

CollapseEstimate estimateCollapse(const std::vector<SampleCurve>& curves, int resamples, uint64_t seed,
                                  double fixed_d) {
  CollapseEstimate estimate;
  estimate.fit = fitCollapse(ensembleMeans(curves), fixed_d);
  if (!estimate.fit.valid) return estimate;
  std::mt19937_64 rng(seed);
  BootstrapSpread<3> spread;
  for (int b = 0; b < resamples; ++b) {
    const CollapseFit fit = fitCollapse(ensembleMeans(resampleWithinSizes(curves, rng)), fixed_d);
    if (fit.valid) spread.add({fit.exponent, fit.c, fit.d});
  }
  estimate.resamples = spread.count();
  const std::array<double, 3> errors = spread.deviations();
  estimate.exponent_err = errors[0];
  estimate.c_err = errors[1];
  estimate.d_err = errors[2];
  return estimate;
}

}  // namespace grainlog::reanalysis
