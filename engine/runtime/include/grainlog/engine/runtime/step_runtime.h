// The threads of a simulation's step: one team and one ParallelPass per
// pass of the step. The passes differ in what bounds them (memory for the
// grain passes, arithmetic for the pairs), so the cores' speeds differ
// between them too, and each follows its own.
#pragma once

#include <memory>
#include <vector>

#include "grainlog/engine/runtime/parallel_pass.h"
#include "grainlog/engine/runtime/thread_team.h"

namespace grainlog {

class StepRuntime {
 public:
  explicit StepRuntime(int threads);

  int threads() const { return team_->size(); }
  ParallelPass& kickDrift() { return kick_drift_; }
  ParallelPass& pairs() { return pairs_; }
  ParallelPass& kick() { return kick_; }
  // Even shares, for passes outside the step (initial forces, measurements).
  ParallelPass& outsideStep() { return outside_step_; }
  const ParallelPass& kickDrift() const { return kick_drift_; }
  const ParallelPass& pairs() const { return pairs_; }
  const ParallelPass& kick() const { return kick_; }

  // Every step pass's shares fixed at these fractions, one per thread
  // (ParallelPass::fixShares).
  void fixShares(const std::vector<double>& shares);

 private:
  // Held by pointer: its workers know where it is, so it cannot move with
  // the simulation.
  std::unique_ptr<ThreadTeam> team_;
  ParallelPass kick_drift_;
  ParallelPass pairs_;
  ParallelPass kick_;
  ParallelPass outside_step_;
};

}  // namespace grainlog
