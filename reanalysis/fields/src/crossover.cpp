#include "grainlog/reanalysis/fields/crossover.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace grainlog::reanalysis {

namespace {

struct KinkFit {
  double sse = 0.0, rho = 0.0;
};

KinkFit fitAtKink(const Eigen::VectorXd& log_L, const Eigen::VectorXd& log_x, double kink) {
  const Eigen::Index n = log_L.size();
  Eigen::MatrixXd design(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    design(i, 0) = 1.0;
    design(i, 1) = std::max(0.0, kink - log_L[i]);
  }
  KinkFit fit;
  if (design.col(1).squaredNorm() == 0.0) {  // no point before the kink: a plateau alone
    fit.sse = (log_x.array() - log_x.mean()).square().sum();
    return fit;
  }
  const Eigen::Vector2d coefficients = design.colPivHouseholderQr().solve(log_x);
  fit.sse = (design * coefficients - log_x).squaredNorm();
  fit.rho = coefficients[1];
  return fit;
}

// Whether l* sits at a bound of the curve's range (crossover.h).
void classifyBound(Crossover& c, const std::vector<double>& L) {
  const double last_below_cell = L[L.size() - 2], second = L[1];
  if (c.l_star >= last_below_cell) {
    c.bound = CrossoverBound::kLower;
    c.l_star = last_below_cell;
  } else if (c.l_star < second) {
    c.bound = CrossoverBound::kUpper;
    c.l_star = second;
  }
  if (c.bound != CrossoverBound::kValue) c.l_star_err = 0.0;
}

}  // namespace

const char* boundName(CrossoverBound bound) {
  switch (bound) {
    case CrossoverBound::kLower: return "lower";
    case CrossoverBound::kUpper: return "upper";
    case CrossoverBound::kValue: break;
  }
  return "value";
}

Crossover fitCrossover(const std::vector<double>& L, const std::vector<double>& value) {
  Crossover result;
  std::vector<double> xs, ys;
  for (size_t i = 0; i < L.size() && i < value.size(); ++i)
    if (L[i] > 0.0 && value[i] > 0.0 && std::isfinite(value[i])) {
      xs.push_back(std::log(L[i]));
      ys.push_back(std::log(value[i]));
    }
  const Eigen::Index n = static_cast<Eigen::Index>(xs.size());
  if (n < 4) return result;
  const Eigen::VectorXd log_L = Eigen::Map<Eigen::VectorXd>(xs.data(), n);
  const Eigen::VectorXd log_x = Eigen::Map<Eigen::VectorXd>(ys.data(), n);
  const double lo = log_L.minCoeff(), hi = log_L.maxCoeff();
  constexpr int kTrials = 2001;
  std::vector<KinkFit> profile(kTrials);
  int best = 0;
  for (int k = 0; k < kTrials; ++k) {
    profile[k] = fitAtKink(log_L, log_x, lo + (hi - lo) * k / (kTrials - 1));
    if (profile[k].sse < profile[best].sse) best = k;
  }
  const double threshold = profile[best].sse * (1.0 + 1.0 / static_cast<double>(n - 3)) + 1e-300;
  int first = best, last = best;
  while (first > 0 && profile[first - 1].sse <= threshold) --first;
  while (last < kTrials - 1 && profile[last + 1].sse <= threshold) ++last;
  const auto at = [&](int k) { return std::exp(lo + (hi - lo) * k / (kTrials - 1)); };
  result.l_star = at(best);
  result.l_star_err = 0.5 * (at(last) - at(first));
  result.decay_exponent = profile[best].rho;
  result.valid = true;
  classifyBound(result, L);
  return result;
}

}  // namespace grainlog::reanalysis
