// Conversion between a running Simulation and log_format's StateRecord.
#pragma once

#include <string>

#include "grainlog/engine/observables.h"
#include "grainlog/engine/packing.h"
#include "grainlog/engine/simulation.h"
#include "grainlog/log_format/state_record.h"

namespace grainlog {

log::StateRecord captureState(const Simulation& sim, const PhaseReference& reference);
log::StateRecord stateFromPacking(const Packing& packing);
Packing packingFromState(const log::StateRecord& state);
Packing packingFromSimulation(const Simulation& sim);

}  // namespace grainlog
