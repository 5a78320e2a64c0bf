// The power law alone at one size, l* = A Delta^-nu, fitted in log l*
// (ordinary least squares on log Delta) over the Delta whose samples are
// all values: a mean with a bound in it would bias the slope, and eq. 2's
// finite-size term is what bends l* at the small Delta. Seen size by size,
// nu's drift with N shows without eq. 2 (docs/reanalysis.md).
#pragma once

#include <cstdint>
#include <vector>

#include "grainlog/reanalysis/ensembles/collapse_fit.h"

namespace grainlog::reanalysis {

struct PowerLawFit {
  double exponent = 0.0;   // nu
  double amplitude = 0.0;  // A, Dmax
  double rms_log_residual = 0.0;
  int points = 0;      // the Delta fitted
  bool valid = false;  // at least two Delta
};

// Over the points that are values (bounds are left out).
PowerLawFit fitPowerLaw(const std::vector<CollapsePoint>& points);

struct PowerLawEstimate {
  PowerLawFit fit;  // on all samples
  double exponent_err = 0.0, amplitude_err = 0.0;  // bootstrap standard deviations
  int resamples = 0;                               // that gave a valid fit
};

// The logs of one size: the Delta are those whose ensemble mean is a value
// (every sample a value), kept in every resample.
PowerLawEstimate estimatePowerLaw(const std::vector<SampleCurve>& curves, int resamples, uint64_t seed);

}  // namespace grainlog::reanalysis
