// The ensemble half of chi4 (susceptibility.h): the (log, eps1_init)
// samples of a set of run summaries of one grain count, from their exact
// counts (Nc and the contacts slid per window), reduced two ways:
//
// - by Delta (the paper's: "calculated from sample-to-sample fluctuations"
//   and then averaged over Delta): at each initial state Delta_k every log
//   gives its initial snapshot nearest to Delta_k (within a factor
//   kDeltaTolerance of it), <Q> and chi4 = <Nc> var Q are taken over those
//   logs, and the curves are averaged over the Deltas that at least two
//   logs serve;
// - pooled: <Q> and chi4 over every (log, eps1_init) sample at once, which
//   also holds the drift of <Q> between initial states.
//
// Each curve gives beta and d eps_p (chi4 ~ d^beta into a plateau) and the
// fractions never slid, to tau_c and to the end of the run (over the logs
// whose summaries hold that count); their errors are bootstrap standard
// deviations over the logs. Logs of different grain
// counts must not be pooled: var Q would hold the spread of Nc between
// sizes. `grainlog-reanalyze chi4` groups the summaries and writes the tables.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "grainlog/log_format/run_summary.h"
#include "grainlog/reanalysis/reductions/susceptibility.h"

namespace grainlog::reanalysis {

// A snapshot serves Delta_k when its Delta is within this factor of it.
inline constexpr double kDeltaTolerance = 1.25;

// One (log, eps1_init) sample, per network (all, major, minor).
struct OverlapSampleQ {
  double delta = 0.0;                                        // 1 - tau / tau_c at eps1_init
  std::array<std::vector<double>, log::kOverlapNetworks> q;  // per window
  std::array<double, log::kOverlapNetworks> nc{};
  std::array<double, log::kOverlapNetworks> q_to_tau_c{};
  std::array<double, log::kOverlapNetworks> q_to_end{};  // NaN where the summary lacks the count
};

// What one curve of <Q> and chi4 gives, for one network.
// NaN where the curve could not give it (no Delta served by two logs, no
// count to the end in the summaries).
struct Chi4Reading {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  bool valid = false;  // the crossover fit found chi4 ~ d^beta and its plateau
  double beta = kNone, d_eps_p = kNone, d_eps_p_err = kNone;
  const char* d_eps_p_bound = "nan";
  double never_slid_in_largest_window = kNone, never_slid_by_tau_c = kNone, never_slid_to_end = kNone;
  double slid_by_d_eps_p = kNone;
};

class Chi4Ensemble {
 public:
  // The window sizes d eps1, ascending, as the summaries counted them; the
  // initial states Delta_k of the by-Delta reduction.
  Chi4Ensemble(std::vector<double> windows, std::vector<double> deltas);

  void add(const log::RunSummary& run);
  // (log, eps1_init) samples so far, and logs.
  size_t samples() const;
  size_t logs() const { return logs_.size(); }

  // chi4.csv: pooled, per network and window, <Q>, var Q, chi4, samples, <Nc>.
  std::string table() const;
  // chi4_by_delta.csv: per network, Delta_k and window, the same over the
  // logs that serve Delta_k, and the rows "mean" averaged over the Deltas.
  std::string byDeltaTable() const;
  // chi4_summary.csv: per network, both reductions' readings with their
  // bootstrap errors over `resamples` resamplings of the logs.
  std::string summaryTable(int resamples = 200, uint64_t seed = 1) const;

 private:
  using LogSamples = std::vector<OverlapSampleQ>;
  using SampleSet = std::vector<const OverlapSampleQ*>;
  // The curves averaged over the Deltas that two samples or more serve.
  struct DeltaAverage {
    std::vector<OverlapMoments> curve;
    size_t deltas = 0;
    double q_to_tau_c = Chi4Reading::kNone, q_to_end = Chi4Reading::kNone;
  };
  Chi4Reading pooled(const std::vector<const LogSamples*>& logs, Network n) const;
  Chi4Reading byDelta(const std::vector<const LogSamples*>& logs, Network n) const;
  // Per Delta_k, the sample of each log that serves it.
  std::vector<SampleSet> servingSamples(const std::vector<const LogSamples*>& logs) const;
  DeltaAverage averageOverDeltas(const std::vector<SampleSet>& serving, int network) const;
  // <Q>, var Q, chi4 of the set per window.
  std::vector<OverlapMoments> curveOf(const SampleSet& samples, int network) const;
  static SampleSet everySample(const std::vector<const LogSamples*>& logs);
  Chi4Reading reading(const std::vector<OverlapMoments>& curve, double largest_q, double by_tau_c, double to_end) const;
  std::vector<const LogSamples*> allLogs() const;
  // Logs whose summaries hold the count to the end of the run (format 1.1).
  size_t logsCountedToTheEnd() const;

  std::vector<double> windows_;
  std::vector<double> deltas_;
  std::vector<LogSamples> logs_;
};

}  // namespace grainlog::reanalysis
