#include "grainlog/engine/runtime/parallel_pass.h"

namespace grainlog {

ParallelPass::ParallelPass(ThreadTeam& team, bool even) : team_(&team), split_(team.size()) {
  if (even && team.size() > 1) split_.fix(std::vector<double>(team.size(), 1.0 / team.size()));
}

void ParallelPass::close() {
  if (split_.endPass()) ++shares_version_;
}

void ParallelPass::fixShares(const std::vector<double>& shares) {
  split_.fix(shares);
  ++shares_version_;
}

}  // namespace grainlog
