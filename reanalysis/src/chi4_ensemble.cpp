#include "grainlog/reanalysis/chi4_ensemble.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "grainlog/reanalysis/crossover.h"
#include "grainlog/reanalysis/text_values.h"

namespace grainlog::reanalysis {

namespace {

// Q at window size `at` by log-linear interpolation between the windows.
double interpolateQ(const std::vector<double>& d, const std::vector<OverlapMoments>& m, double at) {
  for (size_t w = 1; w < d.size(); ++w)
    if (d[w] >= at) {
      const double f = (std::log(at) - std::log(d[w - 1])) / (std::log(d[w]) - std::log(d[w - 1]));
      return m[w - 1].q_mean + f * (m[w].q_mean - m[w - 1].q_mean);
    }
  return m.back().q_mean;
}

}  // namespace

Chi4Ensemble::Chi4Ensemble(std::vector<double> windows) : windows_(std::move(windows)) {
  if (windows_.empty()) throw std::invalid_argument("chi4 needs at least one window");
  for (Network n : kNetworks) {
    q_[n].resize(windows_.size());
    nc_[n].resize(windows_.size());
    q_to_tau_c_[n];
  }
}

void Chi4Ensemble::add(const log::RunSummary& run) {
  const size_t windows = windows_.size();
  for (const log::OverlapSample& o : run.overlaps) {
    if (o.slid.size() != static_cast<size_t>(log::kOverlapNetworks) * windows)
      throw std::invalid_argument(run.source + ": its overlap counts are for " + std::to_string(o.slid.size()) +
                                  " windows and networks, not " +
                                  std::to_string(static_cast<size_t>(log::kOverlapNetworks) * windows));
    for (int k = 0; k < log::kOverlapNetworks; ++k) {
      const Network n = kNetworks[k];
      const size_t count = static_cast<size_t>(o.contacts[k]);
      for (size_t w = 0; w < windows; ++w) {
        q_[n][w].push_back(overlapFromCounts(count, static_cast<size_t>(o.slid[k * windows + w])));
        nc_[n][w].push_back(static_cast<double>(count));
      }
      q_to_tau_c_[n].push_back(overlapFromCounts(count, static_cast<size_t>(o.slid_by_tau_c[k])));
    }
    ++inits_;
  }
}

std::vector<OverlapMoments> Chi4Ensemble::moments(Network n) const {
  std::vector<OverlapMoments> m;
  for (size_t w = 0; w < windows_.size(); ++w) m.push_back(overlapMoments(q_.at(n)[w], nc_.at(n)[w]));
  return m;
}

std::string Chi4Ensemble::table() const {
  std::ostringstream table;
  table << "network,d_eps1,Q_mean,Q_var,chi4,n_samples,nc_mean\n";
  for (Network n : kNetworks) {
    const std::vector<OverlapMoments> m = moments(n);
    for (size_t w = 0; w < windows_.size(); ++w)
      table << networkName(n) << ',' << showNumber(windows_[w]) << ',' << showNumber(m[w].q_mean) << ','
            << showNumber(m[w].q_var) << ',' << showNumber(m[w].chi4) << ',' << m[w].samples << ','
            << showNumber(m[w].nc_mean) << '\n';
  }
  return table.str();
}

std::string Chi4Ensemble::summaryTable() const {
  std::ostringstream summary;
  summary << "network,beta,d_eps_p,d_eps_p_err,never_slid_in_largest_window,never_slid_by_tau_c,slid_by_d_eps_p,"
             "n_samples,d_eps_p_bound\n";
  for (Network n : kNetworks) {
    const std::vector<OverlapMoments> m = moments(n);
    std::vector<double> chi4;
    for (const OverlapMoments& x : m) chi4.push_back(x.chi4);
    // chi4 ~ d^beta up to d eps_p, then flat: the kink model of the crossover fit.
    const Crossover fit = fitCrossover(windows_, chi4);
    summary << networkName(n) << ',' << (fit.valid ? showNumber(-fit.decay_exponent) : "nan") << ','
            << (fit.valid ? showNumber(fit.l_star) : "nan") << ',' << (fit.valid ? showNumber(fit.l_star_err) : "nan")
            << ',' << showNumber(m.back().q_mean) << ','
            << showNumber(overlapMoments(q_to_tau_c_.at(n), nc_.at(n).back()).q_mean) << ','
            << (fit.valid ? showNumber(1.0 - interpolateQ(windows_, m, fit.l_star)) : "nan") << ',' << m.back().samples
            << ',' << (fit.valid ? boundName(fit.bound) : "nan") << '\n';
  }
  return summary.str();
}

}  // namespace grainlog::reanalysis
