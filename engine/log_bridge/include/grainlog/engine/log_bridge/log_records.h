// What the run log's stream records of a simulation beside its macro rows
// (which the engine samples as the log's MacroRow, vocabulary/macro_row.h):
// its slip onsets.
#pragma once

#include <vector>

#include "grainlog/engine/physics/simulation.h"
#include "grainlog/log_format/records.h"

namespace grainlog {

// The slip onsets of the last step, by grain ids, forces as stored (float).
// A contact at onset is on the Coulomb cone; its ft is written as the
// cone's value of the stored fn, so the log keeps it in one bit.
std::vector<log::SlipEvent> slipEventsOfLastStep(const Simulation& sim);

}  // namespace grainlog
