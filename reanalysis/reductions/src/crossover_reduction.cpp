// The collapse's samples from one log: l* and its null's at each Delta for
// the stress rate (window T) and the strain (window d eps_p), at each
// strain window above d eps_p at the smallest Delta (eq. 3), and the decay
// exponents of <tau-dot^q>(L) on the stress-rate curves.
#include <algorithm>
#include <cstdio>
#include <optional>

#include "grainlog/reanalysis/reductions/log_reduction.h"

namespace grainlog::reanalysis {

namespace {

constexpr double kPlastic = 1e-5;  // d eps_p

// The sweep's curves (data, then null) as samples.
void addSamples(log::RunSummary& s, log::CrossoverStudy study, const SweepResult& result) {
  for (size_t k = 0; k + 1 < result.curves.size(); k += 2) {
    const Curve& data = result.curves[k];
    const Curve& null_curve = result.curves[k + 1];
    if (data.crossover.empty() || null_curve.crossover.empty() || data.points.empty()) continue;
    log::CrossoverSample c;
    c.study = study;
    c.state = data.state_requested;
    c.delta = data.delta;
    if (study == log::CrossoverStudy::kStrainWindow)
      c.xi = (parseStrainWindows(data.window_requested).front().size - kPlastic) / kPlastic;
    c.size = data.points.back().L;  // the whole cell, Dmax
    c.l_star = data.crossover[0].l_star;
    c.l_star_null = null_curve.crossover[0].l_star;
    c.decay_exponent = data.crossover[0].decay_exponent;
    c.bound = static_cast<int32_t>(data.crossover[0].bound);
    c.bound_null = static_cast<int32_t>(null_curve.crossover[0].bound);
    s.crossovers.push_back(c);
  }
}

void addDecays(log::RunSummary& s, const SweepResult& result) {
  for (size_t k = 0; k + 1 < result.curves.size(); k += 2) {
    const Curve& c = result.curves[k];
    for (size_t q = 0; q < c.crossover.size() && q < c.q.size(); ++q)
      if (c.crossover[q].valid) s.decays.push_back({c.state_requested, c.delta, c.q[q], c.crossover[q].decay_exponent});
  }
}

}  // namespace

void summarizeCrossovers(MultiscaleSession& session, const SummarySettings& settings, log::RunSummary& s,
                         Notes& notes) {
  if (!session.tauC()) {
    s.crossovers_skipped = session.missingTauC();
    return;
  }
  const std::vector<double> deltas = parseStates("delta:" + settings.deltas).values;
  const std::string smallest = "delta:" + showNumber(*std::min_element(deltas.begin(), deltas.end()));

  SweepRequest request = sweepRequest(settings.common, FieldKind::kStressRate, "delta:" + settings.deltas);
  // q = 1 first: l* is read off it; the other moments give rho(q).
  request.q.erase(std::remove(request.q.begin(), request.q.end(), 1.0), request.q.end());
  request.q.insert(request.q.begin(), 1.0);
  request.windows = session.parseWindows(FieldKind::kStressRate, "1T");
  const SweepResult stress = runSweep(session.timeline(), session.cache(), request, session.tauC());
  addSamples(s, log::CrossoverStudy::kStressRate, stress);
  addDecays(s, stress);

  request.field = FieldKind::kStrain;
  request.q = {1.0};
  request.windows = session.parseWindows(FieldKind::kStrain, "1p");
  addSamples(s, log::CrossoverStudy::kStrain,
             runSweep(session.timeline(), session.cache(), request, session.tauC()));

  SweepRequest windows = sweepRequest(settings.common, FieldKind::kStrain, smallest);
  windows.q = {1.0};
  windows.windows = session.parseWindows(FieldKind::kStrain, settings.strain_windows);
  addSamples(s, log::CrossoverStudy::kStrainWindow,
             runSweep(session.timeline(), session.cache(), windows, session.tauC()));
  s.crossovers_done = true;
  notes.add(session.reader().dir() + ": l* samples of N = " + std::to_string(s.grains) + ", tau_c = " +
            showNumber(session.tauC().value_or(0)));
}

}  // namespace grainlog::reanalysis
