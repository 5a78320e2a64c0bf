#include "grainlog/reanalysis/timeline/run_timeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grainlog/reanalysis/common/text_values.h"
#include "grainlog/vocabulary/run_phase.h"

namespace grainlog::reanalysis {

RunTimeline::RunTimeline(const log::RunLogReader& reader, const BlockVisitor& visit) {
  reader.scanSound([&](const log::BlockInfo&, const log::IntervalRecord& block) {
    if (visit) visit(block);
    for (const MacroRow& m : block.macro)
      if (m.phase == RunPhase::kBiaxial) macro_.push_back(m);
  });
  if (macro_.empty()) throw std::runtime_error("the log has no biaxial samples: nothing to analyse");
  biaxial_start_ = macro_.front().step;  // the phase's first sample is taken at its start
  for (const log::SnapshotEntry& s : reader.snapshots())
    if (s.step >= biaxial_start_) snapshots_.push_back(s);
}

double RunTimeline::interpolate(int64_t step, double MacroRow::*column) const {
  if (macro_.empty()) throw std::runtime_error("the log has no macro series");
  const auto after = std::lower_bound(macro_.begin(), macro_.end(), step,
                                      [](const MacroRow& m, int64_t s) { return m.step < s; });
  if (after == macro_.begin()) return macro_.front().*column;
  if (after == macro_.end()) return macro_.back().*column;
  const MacroRow& b = *after;
  const MacroRow& a = *(after - 1);
  const double w = static_cast<double>(step - a.step) / static_cast<double>(b.step - a.step);
  return a.*column + w * (b.*column - a.*column);
}

double RunTimeline::tauAt(int64_t step) const {
  return interpolate(step, &MacroRow::tau);
}
double RunTimeline::eps1At(int64_t step) const {
  return interpolate(step, &MacroRow::eps1);
}

double detectCriticalTau(const std::vector<MacroRow>& macro, double quasi_static_inertial_number) {
  long last_quasi_static = -1;
  bool any_biaxial = false;  // the series may hold other phases
  for (size_t i = 0; i < macro.size(); ++i) {
    if (macro[i].phase != RunPhase::kBiaxial) continue;
    any_biaxial = true;
    if (macro[i].inertial_number < quasi_static_inertial_number) last_quasi_static = static_cast<long>(i);
  }
  const std::string range = "I < " + showNumber(quasi_static_inertial_number);
  if (!any_biaxial) throw std::runtime_error("no critical point: the log has no biaxial samples");
  if (last_quasi_static < 0)
    throw std::runtime_error("no critical point: I is never in the quasi-static range (" + range +
                             "); give tau_c with --tau-c");
  const size_t next = static_cast<size_t>(last_quasi_static) + 1;
  if (next >= macro.size() || macro[next].phase != RunPhase::kBiaxial)
    throw std::runtime_error("no critical point: the run ends in the quasi-static range (" + range +
                             "); give tau_c with --tau-c");
  return macro[next].tau;
}

void requireCriticalTauInTest(double tau_c, const std::vector<MacroRow>& macro, const std::string& dir) {
  const auto first = std::find_if(macro.begin(), macro.end(), [](const MacroRow& m) {
    return m.phase == RunPhase::kBiaxial;
  });
  if (first == macro.end()) throw std::invalid_argument(dir + ": --tau-c given, but the log has no biaxial samples");
  double last_tau = first->tau;
  bool sample_before = false;  // a sample of the test after its start and before tau_c
  for (auto m = first; m != macro.end(); ++m) {
    if (m->phase != RunPhase::kBiaxial) continue;
    last_tau = std::max(last_tau, m->tau);
    sample_before = sample_before || (m->tau > first->tau && m->tau < tau_c);
  }
  if (!(sample_before && std::isfinite(tau_c)))
    throw std::invalid_argument(dir + ": --tau-c " + showNumber(tau_c) +
                                ": no sample of the biaxial test lies between its start and it (the test's tau runs "
                                "from " + showNumber(first->tau) + " to " + showNumber(last_tau) +
                                "), so no state of Delta in (0, 1) precedes it");
}

}  // namespace grainlog::reanalysis
