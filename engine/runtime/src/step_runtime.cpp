#include "grainlog/engine/runtime/step_runtime.h"

namespace grainlog {

StepRuntime::StepRuntime(int threads)
    : team_(std::make_unique<ThreadTeam>(threads)),
      kick_drift_(*team_),
      pairs_(*team_),
      kick_(*team_),
      outside_step_(*team_, true) {}

void StepRuntime::fixShares(const std::vector<double>& shares) {
  kick_drift_.fixShares(shares);
  pairs_.fixShares(shares);
  kick_.fixShares(shares);
}

}  // namespace grainlog
