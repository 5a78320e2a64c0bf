// The expensive tier of invariant checks (engine/physics/src/validation.h): a
// stepped simulation passes them, and each purpose-broken structure is
// named.
#include <gtest/gtest.h>

#include <utility>

#include "builders.h"
#include "grainlog/engine/physics/simulation.h"
#include "validation.h"
#include "grainlog/engine/runtime/thread_team.h"

using namespace grainlog;

namespace {

// A stressed packing of 3000 grains, enough pairs for two threads' shares.
Simulation steppedPacking() {
  PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
  Simulation sim(scene::randomGas(3000, 0.5, 0.0, 5, cell), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.5),
                 scene::settingsWith(3e-4, 1));
  EXPECT_TRUE(sim.initialize().ok());
  for (int k = 0; k < 300; ++k) EXPECT_TRUE(sim.step().ok());
  return sim;
}

}  // namespace

TEST(Validation, ASteppedSimulationPassesEveryCheck) {
  const Simulation sim = steppedPacking();
  EXPECT_EQ(grainProblem(sim.grains()), "");
  EXPECT_EQ(contactStoreProblem(sim.contacts(), sim.grains()), "");
  ThreadTeam team(2);
  ParallelPass even(team, true);
  EXPECT_EQ(
      scatterPlanProblem(planScatter(sim.contacts(), sim.grains().size(), even), sim.contacts(), sim.grains().size()),
      "");
}

TEST(Validation, EachBrokenStructureIsNamed) {
  const Simulation sim = steppedPacking();
  ASSERT_GT(sim.contacts().size(), 3000u);
  {
    ContactStore c = sim.contacts();
    std::swap(c.key[10], c.key[11]);
    EXPECT_NE(contactStoreProblem(c, sim.grains()), "");
  }
  {
    ContactStore c = sim.contacts();
    c.j[5] = c.i[5];
    EXPECT_NE(contactStoreProblem(c, sim.grains()), "");
  }
  {
    ContactStore c = sim.contacts();
    c.fn.pop_back();
    EXPECT_NE(contactStoreProblem(c, sim.grains()), "");
  }
  {
    ContactStore c = sim.contacts();
    std::swap(c.grain_entries[0], c.grain_entries[1]);
    EXPECT_NE(contactStoreProblem(c, sim.grains()), "");
  }
  {
    Grains g = sim.grains();
    g.props.id[7] = g.props.id[8];
    EXPECT_NE(grainProblem(g), "");
  }
  {
    ThreadTeam team(2);
    ParallelPass even(team, true);
    ScatterPlan plan = planScatter(sim.contacts(), sim.grains().size(), even);
    ASSERT_GT(plan.shared_grains.size(), 0u);
    ScatterPlan flipped = plan;
    flipped.shared[plan.shared_grains.front()] = 0;
    EXPECT_NE(scatterPlanProblem(flipped, sim.contacts(), sim.grains().size()), "");
    ScatterPlan short_shares = plan;
    short_shares.part_begin.back() -= 1;
    EXPECT_NE(scatterPlanProblem(short_shares, sim.contacts(), sim.grains().size()), "");
  }
}
