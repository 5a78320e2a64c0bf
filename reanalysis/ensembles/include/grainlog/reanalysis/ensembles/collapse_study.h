// The ensemble half of the paper's critical analysis: the run summaries'
// crossovers gathered into one curve per log and study (over the requested
// states and strain windows only), fitted over the logs' sizes
// (collapse_fit.h), and rho_tau(q) of <tau-dot^q>(L) ~ L^-rho at the
// smallest Delta averaged over the logs. `grainlog-reanalyze collapse`
// parses the request, feeds the summaries and writes the two tables.
#pragma once

#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "grainlog/log_format/run_summary.h"
#include "grainlog/reanalysis/ensembles/collapse_fit.h"

namespace grainlog::reanalysis {

struct CollapseRequest {
  std::vector<double> deltas;   // the states, as Delta
  std::vector<double> xis;      // the strain windows, as xi = (d eps1 - d eps_p) / d eps_p
  std::string measure = "raw";  // raw: l*; ratio: l*/l*_null
};

class CollapseStudy {
 public:
  explicit CollapseStudy(CollapseRequest request);

  // One log's crossovers and decay exponents; its summary must have them
  // (RunSummary::crossovers_done).
  void add(const log::RunSummary& run);
  size_t logs() const { return logs_; }

  // collapse_points.csv: every fitted point, with its log and bound.
  std::string pointsTable() const;
  // The fits, with `bootstrap` resamples from `seed`, each fitted once:
  // fit, collapse_fit.csv: eq. 2 for the stress rate and the strain, eq. 3
  // for the strain windows (one size fixes d = 1, as the paper's), then
  // rho_tau(q) with standard errors; readings, collapse_readings.csv: eq. 2
  // read three ways for the stress rate and the strain: censored (the bounds
  // fitted as bounds, the fit table's), values (every mean taken as a value,
  // bounds too: the paper's apparent way), d_fixed_1 (censored, d held at the
  // paper's 1); and beside them power_law, l* = A Delta^-nu at each size over
  // the Delta whose samples are all values (power_law_fit.h).
  struct Tables {
    std::string fit, readings;
  };
  Tables fitTables(int bootstrap, uint64_t seed);

 private:
  // One fit's input: a curve per log with its grain count, and its rows.
  struct FitInput {
    std::vector<SampleCurve> curves;
    std::vector<size_t> grains;
    std::ostringstream rows;
  };
  void addCurve(FitInput& in, const char* fit, const log::RunSummary& run, log::CrossoverStudy study);
  // The readings of one field whose censored fit is `censored`.
  std::string readingRows(const char* field, FitInput& in, const CollapseEstimate& censored, int bootstrap,
                          uint64_t seed) const;

  CollapseRequest request_;
  double smallest_delta_;
  FitInput stress_, strain_, window_;
  std::map<double, std::vector<double>> rho_by_q_;  // per log, at the smallest Delta
  size_t logs_ = 0;
};

}  // namespace grainlog::reanalysis
