// Conversion between the engine's values and the run log's stream records
// (log_format/records.h): macro samples and slip onsets.
#pragma once

#include <vector>

#include "grainlog/engine/physics/simulation.h"
#include "grainlog/engine/protocols/observables.h"
#include "grainlog/log_format/records.h"

namespace grainlog {

// Lossless both ways: a resumed run continues from the logged sample.
// A record of a phase the engine does not know is a log::FormatError.
log::MacroRecord macroRecord(const MacroSample& sample);
MacroSample macroSample(const log::MacroRecord& record);

// The phase a log names by its word (log::FormatError, naming `where`,
// for any other word).
RunPhase phaseNamed(const std::string& word, const std::string& where);

// The slip onsets of the last step, by grain ids, forces as stored (float).
// A contact at onset is on the Coulomb cone; its ft is written as the
// cone's value of the stored fn, so the log keeps it in one bit.
std::vector<log::SlipEvent> slipEventsOfLastStep(const Simulation& sim);

}  // namespace grainlog
