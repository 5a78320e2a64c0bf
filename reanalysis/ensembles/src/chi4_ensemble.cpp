#include "grainlog/reanalysis/ensembles/chi4_ensemble.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "grainlog/reanalysis/fields/crossover.h"
#include "grainlog/reanalysis/common/text_values.h"

namespace grainlog::reanalysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Q at window size `at` by log-linear interpolation between the windows.
double interpolateQ(const std::vector<double>& d, const std::vector<OverlapMoments>& m, double at) {
  for (size_t w = 1; w < d.size(); ++w)
    if (d[w] >= at) {
      const double f = (std::log(at) - std::log(d[w - 1])) / (std::log(d[w]) - std::log(d[w - 1]));
      return m[w - 1].q_mean + f * (m[w].q_mean - m[w - 1].q_mean);
    }
  return m.back().q_mean;
}

// tau at `step`, linear between the macro rows around it.
double tauAt(const std::vector<MacroRow>& macro, int64_t step) {
  const auto after = std::lower_bound(macro.begin(), macro.end(), step,
                                      [](const MacroRow& m, int64_t s) { return m.step < s; });
  if (after == macro.begin()) return macro.front().tau;
  if (after == macro.end()) return macro.back().tau;
  const MacroRow& before = *(after - 1);
  const double f = static_cast<double>(step - before.step) / static_cast<double>(after->step - before.step);
  return before.tau + f * (after->tau - before.tau);
}

// Mean of the finite values (NaN for none): a summary without the count to
// the end gives NaN there and is left out of that mean.
double mean(const std::vector<double>& v) {
  double sum = 0.0;
  size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      sum += x;
      ++n;
    }
  return n ? sum / static_cast<double>(n) : kNaN;
}

// Standard deviation of the finite values (NaN for fewer than two).
double spread(const std::vector<double>& v) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.size() < 2) return kNaN;
  const double m = mean(finite);
  double sum = 0.0;
  for (double x : finite) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(finite.size() - 1));
}

// The readings of chi4_summary.csv that get a bootstrap error, in column order.
constexpr int kErrorFields = 3;  // beta, never slid by tau_c, never slid to the end
std::array<double, kErrorFields> errorFields(const Chi4Reading& r) {
  return {r.valid ? r.beta : kNaN, r.never_slid_by_tau_c, r.never_slid_to_end};
}

}  // namespace

Chi4Ensemble::Chi4Ensemble(std::vector<double> windows, std::vector<double> deltas)
    : windows_(std::move(windows)), deltas_(std::move(deltas)) {
  if (windows_.empty()) throw std::invalid_argument("chi4 needs at least one window");
  for (double d : deltas_)
    if (!(d > 0.0 && d < 1.0)) throw std::invalid_argument("chi4: a Delta must lie in (0, 1), not " + showNumber(d));
}

size_t Chi4Ensemble::samples() const {
  size_t n = 0;
  for (const LogSamples& log : logs_) n += log.size();
  return n;
}

void Chi4Ensemble::add(const log::RunSummary& run) {
  const size_t windows = windows_.size();
  LogSamples samples;
  for (const log::OverlapSample& o : run.overlaps) {
    if (o.slid.size() != static_cast<size_t>(log::kOverlapNetworks) * windows)
      throw std::invalid_argument(run.source + ": its overlap counts are for " + std::to_string(o.slid.size()) +
                                  " windows and networks, not " +
                                  std::to_string(static_cast<size_t>(log::kOverlapNetworks) * windows));
    if (run.macro.empty() || !(run.overlap_tau_c > 0.0))
      throw std::invalid_argument(run.source + ": overlap samples without the macro series or tau_c they need");
    OverlapSampleQ s;
    s.delta = 1.0 - tauAt(run.macro, o.step) / run.overlap_tau_c;
    for (int k = 0; k < log::kOverlapNetworks; ++k) {
      const size_t count = static_cast<size_t>(o.contacts[k]);
      s.nc[k] = static_cast<double>(count);
      for (size_t w = 0; w < windows; ++w)
        s.q[k].push_back(overlapFromCounts(count, static_cast<size_t>(o.slid[k * windows + w])));
      s.q_to_tau_c[k] = overlapFromCounts(count, static_cast<size_t>(o.slid_by_tau_c[k]));
      s.q_to_end[k] = o.slid_to_end ? overlapFromCounts(count, static_cast<size_t>((*o.slid_to_end)[k])) : kNaN;
    }
    samples.push_back(std::move(s));
  }
  if (!samples.empty()) logs_.push_back(std::move(samples));
}

size_t Chi4Ensemble::logsCountedToTheEnd() const {
  size_t n = 0;
  for (const LogSamples& log : logs_) n += std::isfinite(log.front().q_to_end[0]);
  return n;
}

std::vector<const Chi4Ensemble::LogSamples*> Chi4Ensemble::allLogs() const {
  std::vector<const LogSamples*> logs;
  for (const LogSamples& log : logs_) logs.push_back(&log);
  return logs;
}

Chi4Reading Chi4Ensemble::reading(const std::vector<OverlapMoments>& curve, double largest_q, double by_tau_c,
                                  double to_end) const {
  assert(curve.size() == windows_.size());
  std::vector<double> chi4;
  for (const OverlapMoments& x : curve) chi4.push_back(x.chi4);
  // chi4 ~ d^beta up to d eps_p, then flat: the kink model of the crossover fit.
  const Crossover fit = fitCrossover(windows_, chi4);
  Chi4Reading r;
  r.valid = fit.valid;
  if (fit.valid) {
    r.beta = -fit.decay_exponent;
    r.d_eps_p = fit.l_star;
    r.d_eps_p_err = fit.l_star_err;
    r.d_eps_p_bound = boundName(fit.bound);
    r.slid_by_d_eps_p = 1.0 - interpolateQ(windows_, curve, fit.l_star);
  }
  r.never_slid_in_largest_window = largest_q;
  r.never_slid_by_tau_c = by_tau_c;
  r.never_slid_to_end = to_end;
  return r;
}

std::vector<OverlapMoments> Chi4Ensemble::curveOf(const SampleSet& samples, int k) const {
  std::vector<OverlapMoments> curve;
  for (size_t w = 0; w < windows_.size(); ++w) {
    std::vector<double> q, nc;
    for (const OverlapSampleQ* s : samples) {
      q.push_back(s->q[k][w]);
      nc.push_back(s->nc[k]);
    }
    curve.push_back(overlapMoments(q, nc));
  }
  return curve;
}

Chi4Ensemble::SampleSet Chi4Ensemble::everySample(const std::vector<const LogSamples*>& logs) {
  SampleSet all;
  for (const LogSamples* log : logs)
    for (const OverlapSampleQ& s : *log) all.push_back(&s);
  return all;
}

Chi4Reading Chi4Ensemble::pooled(const std::vector<const LogSamples*>& logs, Network n) const {
  const int k = static_cast<int>(n);
  const SampleSet all = everySample(logs);
  std::vector<double> to_tau_c, to_end;
  for (const OverlapSampleQ* s : all) {
    to_tau_c.push_back(s->q_to_tau_c[k]);
    to_end.push_back(s->q_to_end[k]);
  }
  const std::vector<OverlapMoments> curve = curveOf(all, k);
  return reading(curve, curve.back().q_mean, mean(to_tau_c), mean(to_end));
}

std::vector<Chi4Ensemble::SampleSet> Chi4Ensemble::servingSamples(const std::vector<const LogSamples*>& logs) const {
  const double tolerance = std::log(kDeltaTolerance);
  std::vector<SampleSet> serving(deltas_.size());
  for (size_t d = 0; d < deltas_.size(); ++d)
    for (const LogSamples* log : logs) {
      const OverlapSampleQ* nearest = nullptr;
      double distance = tolerance;
      for (const OverlapSampleQ& s : *log) {
        if (!(s.delta > 0.0)) continue;
        const double from = std::fabs(std::log(s.delta / deltas_[d]));
        if (from <= distance) {
          distance = from;
          nearest = &s;
        }
      }
      if (nearest) serving[d].push_back(nearest);
    }
  return serving;
}

Chi4Ensemble::DeltaAverage Chi4Ensemble::averageOverDeltas(const std::vector<SampleSet>& serving, int k) const {
  DeltaAverage average;
  average.curve.resize(windows_.size());
  std::vector<double> to_tau_c, to_end;
  for (const SampleSet& at : serving) {
    if (at.size() < 2) continue;  // no sample-to-sample fluctuation at this Delta
    ++average.deltas;
    std::vector<double> tau_c_q, end_q;
    for (const OverlapSampleQ* s : at) {
      tau_c_q.push_back(s->q_to_tau_c[k]);
      end_q.push_back(s->q_to_end[k]);
    }
    to_tau_c.push_back(mean(tau_c_q));
    to_end.push_back(mean(end_q));
    const std::vector<OverlapMoments> curve = curveOf(at, k);
    for (size_t w = 0; w < windows_.size(); ++w) {
      average.curve[w].q_mean += curve[w].q_mean;
      average.curve[w].q_var += curve[w].q_var;
      average.curve[w].chi4 += curve[w].chi4;
      average.curve[w].nc_mean += curve[w].nc_mean;
      average.curve[w].samples += curve[w].samples;
    }
  }
  if (average.deltas == 0) return average;
  const double used = static_cast<double>(average.deltas);
  for (OverlapMoments& m : average.curve) {
    m.q_mean /= used;
    m.q_var /= used;
    m.chi4 /= used;
    m.nc_mean /= used;
  }
  average.q_to_tau_c = mean(to_tau_c);
  average.q_to_end = mean(to_end);
  return average;
}

Chi4Reading Chi4Ensemble::byDelta(const std::vector<const LogSamples*>& logs, Network n) const {
  const DeltaAverage average = averageOverDeltas(servingSamples(logs), static_cast<int>(n));
  if (average.deltas == 0) return {};
  return reading(average.curve, average.curve.back().q_mean, average.q_to_tau_c, average.q_to_end);
}

namespace {

// One row's moments: "Q_mean,Q_var,chi4,n_samples,nc_mean" (NaN without samples).
std::string momentCells(const OverlapMoments& m, bool any) {
  std::ostringstream cells;
  cells << (any ? showNumber(m.q_mean) : "nan") << ',' << (any ? showNumber(m.q_var) : "nan") << ','
        << (any ? showNumber(m.chi4) : "nan") << ',' << m.samples << ',' << (any ? showNumber(m.nc_mean) : "nan");
  return cells.str();
}

}  // namespace

std::string Chi4Ensemble::table() const {
  std::ostringstream table;
  table << "network,d_eps1,Q_mean,Q_var,chi4,n_samples,nc_mean\n";
  const SampleSet all = everySample(allLogs());
  for (Network n : kNetworks) {
    const std::vector<OverlapMoments> curve = curveOf(all, static_cast<int>(n));
    for (size_t w = 0; w < windows_.size(); ++w)
      table << networkName(n) << ',' << showNumber(windows_[w]) << ',' << momentCells(curve[w], true) << '\n';
  }
  return table.str();
}

std::string Chi4Ensemble::byDeltaTable() const {
  std::ostringstream table;
  table << "network,delta,d_eps1,Q_mean,Q_var,chi4,n_samples,nc_mean\n";
  const std::vector<SampleSet> serving = servingSamples(allLogs());
  for (Network n : kNetworks) {
    const int k = static_cast<int>(n);
    for (size_t d = 0; d < deltas_.size(); ++d) {
      const std::vector<OverlapMoments> curve = curveOf(serving[d], k);
      for (size_t w = 0; w < windows_.size(); ++w)
        table << networkName(n) << ',' << showNumber(deltas_[d]) << ',' << showNumber(windows_[w]) << ','
              << momentCells(curve[w], !serving[d].empty()) << '\n';
    }
    const DeltaAverage average = averageOverDeltas(serving, k);
    for (size_t w = 0; w < windows_.size(); ++w)
      table << networkName(n) << ",mean," << showNumber(windows_[w]) << ','
            << momentCells(average.curve[w], average.deltas > 0) << '\n';
  }
  return table.str();
}

std::string Chi4Ensemble::summaryTable(int resamples, uint64_t seed) const {
  const std::vector<const LogSamples*> logs = allLogs();
  // Bootstrap over logs: each resampling draws as many logs as there are,
  // with replacement; a log drawn twice serves each Delta twice.
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, logs.empty() ? 0 : logs.size() - 1);
  std::array<std::array<std::vector<double>, kErrorFields>, log::kOverlapNetworks> pooled_draws, delta_draws;
  for (int b = 0; b < resamples && logs.size() > 1; ++b) {
    std::vector<const LogSamples*> drawn;
    for (size_t k = 0; k < logs.size(); ++k) drawn.push_back(logs[pick(rng)]);
    for (Network n : kNetworks) {
      const int k = static_cast<int>(n);
      const std::array<double, kErrorFields> p = errorFields(pooled(drawn, n));
      const std::array<double, kErrorFields> d = errorFields(byDelta(drawn, n));
      for (int f = 0; f < kErrorFields; ++f) {
        pooled_draws[k][f].push_back(p[f]);
        delta_draws[k][f].push_back(d[f]);
      }
    }
  }
  auto show = [](bool valid, double x) { return valid && std::isfinite(x) ? showNumber(x) : std::string("nan"); };
  // By Delta, chi4 is a variance over the samples: a draw of one log has
  // none, so of two logs only the draws of both give it, every one the
  // ensemble itself, and their spread is no error.
  const bool varies_by_delta = logs.size() >= 3;
  std::ostringstream summary;
  summary << "network,beta,d_eps_p,d_eps_p_err,never_slid_in_largest_window,never_slid_by_tau_c,slid_by_d_eps_p,"
             "n_samples,d_eps_p_bound,beta_err,never_slid_by_tau_c_err,never_slid_to_end,never_slid_to_end_err,"
             "beta_by_delta,beta_by_delta_err,d_eps_p_by_delta,d_eps_p_by_delta_err,d_eps_p_by_delta_bound,"
             "never_slid_by_tau_c_by_delta,never_slid_by_tau_c_by_delta_err,never_slid_to_end_by_delta,"
             "never_slid_to_end_by_delta_err,slid_by_d_eps_p_by_delta,n_logs,resamples,n_logs_to_end\n";
  for (Network n : kNetworks) {
    const int k = static_cast<int>(n);
    const Chi4Reading p = pooled(logs, n), d = byDelta(logs, n);
    summary << networkName(n) << ',' << show(p.valid, p.beta) << ',' << show(p.valid, p.d_eps_p) << ','
            << show(p.valid, p.d_eps_p_err) << ',' << show(true, p.never_slid_in_largest_window) << ','
            << show(true, p.never_slid_by_tau_c) << ',' << show(p.valid, p.slid_by_d_eps_p) << ',' << samples() << ','
            << p.d_eps_p_bound << ',' << show(p.valid, spread(pooled_draws[k][0])) << ','
            << show(true, spread(pooled_draws[k][1])) << ',' << show(true, p.never_slid_to_end) << ','
            << show(true, spread(pooled_draws[k][2])) << ',' << show(d.valid, d.beta) << ','
            << show(d.valid && varies_by_delta, spread(delta_draws[k][0])) << ',' << show(d.valid, d.d_eps_p) << ','
            << show(d.valid, d.d_eps_p_err) << ',' << d.d_eps_p_bound << ',' << show(true, d.never_slid_by_tau_c) << ','
            << show(true, spread(delta_draws[k][1])) << ',' << show(true, d.never_slid_to_end) << ','
            << show(true, spread(delta_draws[k][2])) << ',' << show(d.valid, d.slid_by_d_eps_p) << ',' << logs.size()
            << ',' << (logs.size() > 1 ? resamples : 0) << ',' << logsCountedToTheEnd() << '\n';
  }
  return summary.str();
}

}  // namespace grainlog::reanalysis
