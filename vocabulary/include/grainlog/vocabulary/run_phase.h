// The phases of a run; their words are what the log, macro.csv and
// result.ini write, and what the readers of a log compare.
#pragma once

#include <string_view>

#include "grainlog/vocabulary/words.h"

namespace grainlog {

enum class RunPhase { kPrepare, kBiaxial };
inline constexpr Words<RunPhase, 2> kPhaseWords{{{RunPhase::kPrepare, "prepare"}, {RunPhase::kBiaxial, "biaxial"}}};

// Whether a record's phase word is `phase`'s.
inline bool isPhase(std::string_view word, RunPhase phase) { return word == nameOf(kPhaseWords, phase); }

}  // namespace grainlog
