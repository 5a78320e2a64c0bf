// chi4's counts from one log: from snapshots at eps1_init in the
// quasi-static region, spaced by the init spacing, the contacts not
// sliding there and how many of them slid within each window (from the
// slip-onset stream), per network.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/fields/crossover.h"
#include "grainlog/reanalysis/reductions/log_reduction.h"
#include "grainlog/reanalysis/reductions/susceptibility.h"
#include "grainlog/vocabulary/contacts.h"

namespace grainlog::reanalysis {

namespace {

// The first step at which eps1 reaches `target` (linear between macro rows).
int64_t stepAtEps1(const std::vector<MacroRow>& macro, double target) {
  const auto after =
      std::find_if(macro.begin(), macro.end(), [&](const MacroRow& m) { return m.eps1 >= target; });
  if (after == macro.end()) return -1;
  if (after == macro.begin()) return after->step;
  const MacroRow& a = *(after - 1);
  const double fraction = (target - a.eps1) / (after->eps1 - a.eps1);
  return a.step + static_cast<int64_t>(std::floor(fraction * static_cast<double>(after->step - a.step)));
}

// tau_c as chi4 counts to it: detected, or the last tau of a run that
// stopped in the quasi-static region (all of it is usable). NaN: neither.
double chi4CriticalTau(const std::vector<MacroRow>& macro, std::string& why) {
  try {
    return detectCriticalTau(macro);
  } catch (const std::runtime_error& e) {
    if (!macro.empty() && macro.back().inertial_number < 1e-4) return macro.back().tau;
    why = e.what();
    return std::nan("");
  }
}

// The initial snapshots: every window inside the quasi-static region.
std::vector<size_t> initialSnapshots(const RunTimeline& timeline, double eps1_c, double largest, double spacing) {
  std::vector<size_t> inits;
  double last_init = -1.0;
  for (size_t k = 0; k < timeline.snapshots().size(); ++k) {
    const double eps1 = timeline.eps1At(timeline.snapshots()[k].step);
    if (eps1 + largest > eps1_c) break;
    if (last_init >= 0.0 && eps1 < last_init + spacing) continue;
    if (timeline.snapshots()[k].step <= timeline.biaxialStartStep()) continue;
    inits.push_back(k);
    last_init = eps1;
  }
  return inits;
}

std::vector<Onset> onsetsAfter(const std::vector<log::SlipEvent>& events, int64_t first_step) {
  std::vector<Onset> onsets;
  for (const log::SlipEvent& e : events)
    if (e.step > first_step) onsets.push_back({e.step, contactKey(e.i, e.j)});
  std::stable_sort(onsets.begin(), onsets.end(), [](const Onset& a, const Onset& b) { return a.step < b.step; });
  return onsets;
}

}  // namespace

void summarizeOverlaps(const MultiscaleSession& session, const std::vector<log::SlipEvent>& events,
                       const SummarySettings& settings, log::RunSummary& s, Notes& notes) {
  const std::vector<WindowRequest> windows = parseStrainWindows(settings.chi4_windows);
  const log::RunLogReader& reader = session.reader();
  const std::string& dir = reader.dir();
  const RunTimeline& timeline = session.timeline();
  const std::vector<MacroRow>& macro = timeline.macro();
  std::string why;
  const double tau_c = chi4CriticalTau(macro, why);
  if (std::isnan(tau_c)) {
    s.overlaps_skipped = why;
    notes.add(dir + ": chi4's counts skipped (" + why + ")");
    return;
  }
  s.overlap_tau_c = tau_c;
  const auto critical =
      std::find_if(macro.begin(), macro.end(), [&](const MacroRow& m) { return m.tau >= tau_c; });
  const double eps1_c = critical == macro.end() ? macro.back().eps1 : critical->eps1;
  const int64_t step_c = critical == macro.end() ? macro.back().step : critical->step;
  // Where the never-slid count ends: tau_c (the paper's), or the run's end.
  const int64_t count_end = settings.count_to == "end" ? macro.back().step : step_c;
  const NetworkSplit split = settings.networks == "force" ? NetworkSplit::kForceSize : NetworkSplit::kNormalForce;
  const double largest = windows.back().size;
  const std::vector<size_t> inits =
      initialSnapshots(timeline, eps1_c, largest, settings.init_spacing > 0.0 ? settings.init_spacing : largest);
  if (inits.empty()) {
    s.overlaps_skipped = "no snapshot leaves room for the largest window (" + windows.back().text + ") before tau_c";
    notes.add(dir + ": " + s.overlaps_skipped + "; chi4's counts skipped");
    return;
  }
  const std::vector<Onset> onsets = onsetsAfter(events, timeline.snapshots()[inits.front()].step);
  for (size_t k : inits) {
    const log::StateRecord snapshot = reader.readSnapshot(timeline.snapshots()[k]);
    const StuckContacts stuck = stuckContacts(snapshot, split);
    std::vector<int64_t> first = firstOnsets(stuck, onsets);
    const double eps1_init = timeline.eps1At(snapshot.step);
    std::vector<int64_t> ends;
    for (const WindowRequest& w : windows) ends.push_back(stepAtEps1(macro, eps1_init + w.size));
    if (settings.opened == "slid") {
      // Each window's end sees the contacts opened by the last snapshot
      // before it; a later snapshot marks at its own, later step.
      size_t last_used = k;
      for (int64_t end : ends) {
        size_t at = last_used;
        while (at + 1 < timeline.snapshots().size() && timeline.snapshots()[at + 1].step <= end) ++at;
        if (at != last_used) markOpenedAsSlid(stuck, reader.readSnapshot(timeline.snapshots()[at]), first);
        last_used = at;
      }
    }
    log::OverlapSample sample;
    sample.step = snapshot.step;
    sample.slid.resize(log::kOverlapNetworks * windows.size());
    for (int n = 0; n < log::kOverlapNetworks; ++n)
      for (size_t w = 0; w < windows.size(); ++w)
        sample.slid[n * windows.size() + w] = static_cast<int64_t>(slidCount(stuck, first, ends[w], kNetworks[n]));
    sample.slid_to_end.emplace();
    for (int n = 0; n < log::kOverlapNetworks; ++n) {
      sample.contacts[n] = static_cast<int64_t>(stuck.count(kNetworks[n]));
      sample.slid_by_tau_c[n] = static_cast<int64_t>(slidCount(stuck, first, count_end, kNetworks[n]));
      (*sample.slid_to_end)[n] = static_cast<int64_t>(slidCount(stuck, first, macro.back().step, kNetworks[n]));
    }
    s.overlaps.push_back(std::move(sample));
  }
  notes.add(dir + ": chi4 from " + std::to_string(inits.size()) + " initial snapshots (tau_c = " + showNumber(tau_c) +
            ")");
}

}  // namespace grainlog::reanalysis
