// The ensemble half of chi4 (susceptibility.h): every (log, eps1_init)
// sample of a set of run summaries of one grain count, pooled from their
// exact counts (Nc and the contacts slid per window), then <Q>, var Q and
// chi4 per network and window, and the crossover of chi4 ~ d^beta into its
// plateau at d eps_p with the fractions never slid. Logs of different grain
// counts must not be pooled: var Q would hold the spread of Nc between
// sizes. `grainlog-reanalyze chi4` groups the summaries and writes the tables.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "grainlog/log_format/run_summary.h"
#include "grainlog/reanalysis/susceptibility.h"

namespace grainlog::reanalysis {

class Chi4Ensemble {
 public:
  // The window sizes d eps1, ascending, as the summaries counted them.
  explicit Chi4Ensemble(std::vector<double> windows);

  void add(const log::RunSummary& run);
  // (log, eps1_init) samples so far.
  size_t samples() const { return inits_; }

  // chi4.csv: per network and window, <Q>, var Q, chi4, samples, <Nc>.
  std::string table() const;
  // chi4_summary.csv: per network, beta and d eps_p (with its bound), the
  // fractions never slid in the largest window and from eps1_init to
  // tau_c, and slid by d eps_p.
  std::string summaryTable() const;

 private:
  std::vector<OverlapMoments> moments(Network n) const;

  std::vector<double> windows_;
  // q[network][window]: one Q per sample; nc alike; q_to_tau_c[network]:
  // from eps1_init to tau_c.
  std::map<Network, std::vector<std::vector<double>>> q_, nc_;
  std::map<Network, std::vector<double>> q_to_tau_c_;
  size_t inits_ = 0;
};

}  // namespace grainlog::reanalysis
