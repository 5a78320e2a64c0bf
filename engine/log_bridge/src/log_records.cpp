#include "grainlog/engine/log_bridge/log_records.h"

#include <cmath>
#include <optional>
#include <string>

#include "grainlog/log_format/format_error.h"

namespace grainlog {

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
