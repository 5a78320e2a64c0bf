// The crossover scale l* of a multi-scale curve <x>(L): where the
// small-scale decay meets the large-scale plateau.
//
// Method: in log-log, the curve is fitted by a power-law decay that turns
// into a plateau at l*, continuous at the kink:
//   log <x> = p + rho * max(0, log l* - log L).
// For each trial l* (a fine grid in log L over the curve's range) p and rho
// are a linear least-squares problem (Eigen's QR), so the fit is the
// profile of the residual over l*: its minimum is the estimate, and the
// trial values whose residual stays within SSE_min (1 + 1/(n - 3)) (a change
// of chi^2 by one, the noise estimated from the best fit with its three
// parameters) give the interval; l_star_err is half its width. A nonlinear
// solver is of no help at the kink, where the model is not differentiable in
// l*; the profile is exact there.
//
// Where the curve reaches an end of its range, l* is a bound, not a value:
// a curve that still decays at the last rung below the whole cell (the best
// kink at or past that rung's L) has a crossover at least that large
// (`lower`, l* = that rung's L); one that is flat from its second rung on
// (the best kink below the second rung's L) has one at most that large
// (`upper`, l* = the second rung's L). A bound has no error (0).
#pragma once

#include <vector>

namespace grainlog::reanalysis {

enum class CrossoverBound { kValue, kLower, kUpper };

// "value", "lower", "upper": the crossover table's l_star_bound column.
const char* boundName(CrossoverBound bound);

struct Crossover {
  double l_star = 0.0;
  double l_star_err = 0.0;
  double decay_exponent = 0.0;                    // rho, the slope of the decay
  bool valid = false;                             // needs 4 points with positive values
  CrossoverBound bound = CrossoverBound::kValue;  // kLower, kUpper: l_star is the bound
};

// `L` ascending, its last point the whole cell.
Crossover fitCrossover(const std::vector<double>& L, const std::vector<double>& value);

}  // namespace grainlog::reanalysis
