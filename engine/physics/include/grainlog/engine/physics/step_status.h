// What a step reports. Recoverable physics conditions come back as a status
// (not an exception); each message says what to change.
#pragma once

#include <string>

namespace grainlog {

enum class StepError {
  kNone = 0,
  kOverlapTooLarge,  // a contact overlaps more than numerics.max_overlap of a radius
  kNotFinite,        // NaN or infinity in the state
  kCellTooSmall,     // the periodic cell shrank below twice the interaction reach
  kNoEquilibrium,    // the preparation did not settle within its step limit
};

struct [[nodiscard]] StepStatus {
  StepError error = StepError::kNone;
  std::string message;

  bool ok() const { return error == StepError::kNone; }
  static StepStatus success() { return {}; }
};

}  // namespace grainlog
