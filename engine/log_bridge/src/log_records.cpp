#include "grainlog/engine/log_bridge/log_records.h"

#include <cmath>
#include <optional>
#include <string>

#include "grainlog/log_format/format_error.h"

namespace grainlog {

log::MacroRecord macroRecord(const MacroSample& s) {
  log::MacroRecord r;
  r.step = s.step;
  r.time = s.time;
  r.sigma_xx = s.stress.xx;
  r.sigma_yy = s.stress.yy;
  r.sigma_xy = s.stress.xy;
  r.tau = s.tau;
  r.eps1 = s.eps1;
  r.dS_S0 = s.dS_S0;
  r.inertial_number = s.inertial_number;
  r.phi = s.phi;
  r.z_star = s.z_star;
  r.rattler_fraction = s.rattler_fraction;
  r.sliding_fraction = s.sliding_fraction;
  r.contacts = s.contacts;
  r.kinetic_energy = s.kinetic_energy;
  r.phase = nameOf(kPhaseWords, s.phase);
  return r;
}

MacroSample macroSample(const log::MacroRecord& r) {
  MacroSample s;
  s.step = r.step;
  s.time = r.time;
  s.stress.xx = r.sigma_xx;
  s.stress.yy = r.sigma_yy;
  s.stress.xy = r.sigma_xy;
  s.tau = r.tau;
  s.eps1 = r.eps1;
  s.dS_S0 = r.dS_S0;
  s.inertial_number = r.inertial_number;
  s.phi = r.phi;
  s.z_star = r.z_star;
  s.rattler_fraction = r.rattler_fraction;
  s.sliding_fraction = r.sliding_fraction;
  s.contacts = static_cast<long>(r.contacts);
  s.kinetic_energy = r.kinetic_energy;
  s.phase = phaseNamed(r.phase, "macro row at step " + std::to_string(r.step));
  return s;
}

RunPhase phaseNamed(const std::string& word, const std::string& where) {
  if (const std::optional<RunPhase> phase = valueOf(kPhaseWords, word)) return *phase;
  throw log::FormatError(where + ": phase '" + word + "' is none of " + wordList(kPhaseWords));
}

std::vector<log::SlipEvent> slipEventsOfLastStep(const Simulation& sim) {
  const ContactStore& c = sim.contacts();
  const double mu = sim.law().mu();
  std::vector<log::SlipEvent> events;
  if (mu == 0.0) return events;  // frictionless: nothing slips, nothing to log
  for (uint32_t p : sim.slipOnsets()) {
    log::SlipEvent e;
    e.step = sim.stepCount();
    e.i = static_cast<uint32_t>(c.key[p] >> 32);
    e.j = static_cast<uint32_t>(c.key[p] & 0xffffffffu);
    e.fn = static_cast<float>(c.fn[p]);
    e.ft = std::copysign(static_cast<float>(mu * e.fn), static_cast<float>(c.ft[p]));
    events.push_back(e);
  }
  return events;
}

}  // namespace grainlog
