// A packing as log_format's StateRecord and back: what a state file holds
// of its grains, cell and contact history (the run log's snapshots add the
// step's own fields, log_bridge/state_capture.h).
#pragma once

#include "grainlog/engine/packings/packing.h"
#include "grainlog/log_format/state_record.h"

namespace grainlog {

log::CellRecord cellRecord(const PeriodicCell& cell);
PeriodicCell cellFromRecord(const log::CellRecord& record);
// The grains' ids, radii, masses and state into `state`.
void copyGrains(const Grains& grains, log::StateRecord& state);

log::StateRecord stateFromPacking(const Packing& packing);
Packing packingFromState(const log::StateRecord& state);

}  // namespace grainlog
