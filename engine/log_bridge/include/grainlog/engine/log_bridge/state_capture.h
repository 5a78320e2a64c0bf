// Conversion between a running Simulation and log_format's StateRecord.
#pragma once

#include <string>

#include "grainlog/engine/packings/packing_state.h"
#include "grainlog/engine/physics/simulation.h"
#include "grainlog/engine/protocols/observables.h"
#include "grainlog/log_format/state_record.h"

namespace grainlog {

// The full state, for a bit-identical restart. `next_snapshot_eps1` is the
// log writer's strain-cadence trigger, kept with the state.
log::StateRecord captureState(const Simulation& sim, const PhaseReference& reference, double next_snapshot_eps1 = 0);

// A Simulation continuing exactly from a captured state, and whether its
// contacts could be restored there (a failed status: the run fails with it).
struct [[nodiscard]] RestoredSimulation {
  Simulation simulation;
  StepStatus status;
};
RestoredSimulation restoreSimulation(const log::StateRecord& state, const ContactLaw& law,
                                     const SimulationSettings& settings);
Packing packingFromSimulation(const Simulation& sim);

}  // namespace grainlog
