#include "grainlog/engine/log_bridge/state_capture.h"

#include "grainlog/engine/packings/packing_state.h"

namespace grainlog {
namespace {

// In the order of ContactStore::history(): the touching pairs by key.
std::vector<double> touchingNormalForces(const ContactStore& c) {
  std::vector<double> fn;
  for (size_t p = 0; p < c.size(); ++p)
    if (c.flags[p] & contact_flag::kTouching) fn.push_back(c.fn[p]);
  return fn;
}

}  // namespace

log::StateRecord captureState(const Simulation& sim, const PhaseReference& reference, double next_snapshot_eps1) {
  log::StateRecord s;
  s.step = sim.stepCount();
  s.dt = sim.dt();
  s.phase = nameOf(kPhaseWords, reference.phase);
  s.phase_start_step = reference.start_step;
  s.reference_h_y0 = reference.h_y0;
  s.reference_area0 = reference.area0;
  s.next_snapshot_eps1 = next_snapshot_eps1;
  s.cell = cellRecord(sim.cell());
  copyGrains(sim.grains(), s);
  const ContactHistory h = sim.contacts().history();
  s.contact_key = h.key;
  s.contact_ft = h.ft;
  s.contact_flags = h.flags;
  s.contact_fn = touchingNormalForces(sim.contacts());
  s.neighbor_sx = sim.neighbors().referenceX();
  s.neighbor_sy = sim.neighbors().referenceY();
  s.neighbor_h = sim.neighbors().referenceH();
  return s;
}

RestoredSimulation restoreSimulation(const log::StateRecord& state, const ContactLaw& law,
                                     const SimulationSettings& settings) {
  Packing p = packingFromState(state);
  RestoredSimulation restored{Simulation(std::move(p.grains), p.cell, law, settings), StepStatus{}};
  Simulation& sim = restored.simulation;
  sim.setStepCount(state.step);
  restored.status = sim.restore(state.neighbor_sx, state.neighbor_sy, state.neighbor_h, p.history);
  sim.contacts().carryNormalForces(state.contact_key, state.contact_fn);
  return restored;
}

Packing packingFromSimulation(const Simulation& sim) {
  Packing p;
  p.grains = sim.grains();
  p.cell = sim.cell();
  p.history = sim.contacts().history();
  return p;
}

}  // namespace grainlog
