// The same initial state gives the same trajectory, bit for bit, on any
// number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "builders.h"
#include "grainlog/engine/physics/contact_forces.h"
#include "same_bits.h"

using namespace grainlog;
using grainlog::testing::sameBits;

namespace {

Simulation denseGas(int threads) {
  PeriodicCell cell;
  // Enough grains and pairs for several reduction chunks per thread.
  Grains g = scene::randomGas(10000, 0.5, 0.05, 21, cell);
  cell.mass = 5.0;
  cell.axis[0].stress_start = 1.0;
  cell.axis[1].stress_start = 1.0;
  cell.axis[1].stress_increment = 1e-4;
  return Simulation(std::move(g), cell, ContactLaw(1000.0, 1000.0, 1.0, 0.98),
                    scene::settingsWith(3e-4, threads, 0.25));
}

void expectIdentical(const Simulation& a, const Simulation& b) {
  const GrainState& x = a.grains().state;
  const GrainState& y = b.grains().state;
  EXPECT_TRUE(sameBits(x.sx, y.sx));
  EXPECT_TRUE(sameBits(x.sy, y.sy));
  EXPECT_TRUE(sameBits(x.ux, y.ux));
  EXPECT_TRUE(sameBits(x.uy, y.uy));
  EXPECT_TRUE(sameBits(x.spin, y.spin));
  EXPECT_TRUE(sameBits(x.torque, y.torque));
  EXPECT_TRUE(sameBits(a.contacts().key, b.contacts().key));
  EXPECT_TRUE(sameBits(a.contacts().ft, b.contacts().ft));
  EXPECT_TRUE(sameBits(a.contacts().flags, b.contacts().flags));
  EXPECT_EQ(std::memcmp(a.cell().h.data(), b.cell().h.data(), sizeof(a.cell().h)), 0);
  EXPECT_EQ(std::memcmp(&a.internalStress(), &b.internalStress(), sizeof(StressTensor)), 0);
}

}  // namespace

TEST(Determinism, SameStateSameTrajectory) {
  Simulation a = denseGas(1), b = denseGas(1);
  ASSERT_TRUE(a.initialize().ok());
  ASSERT_TRUE(b.initialize().ok());
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
  }
  expectIdentical(a, b);
}

TEST(Determinism, OneAndFourThreadsAgreeBitForBit) {
  Simulation one = denseGas(1), four = denseGas(4);
  ASSERT_TRUE(one.initialize().ok());
  ASSERT_TRUE(four.initialize().ok());
  ASSERT_GT(one.contacts().size(), 4 * 2048u) << "too small to exercise the parallel reductions";
  long onsets = 0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(one.step().ok());
    ASSERT_TRUE(four.step().ok());
    ASSERT_EQ(std::memcmp(&one.internalStress(), &four.internalStress(), sizeof(StressTensor)), 0) << "step " << k;
    onsets += one.pairSums().slip_onsets;
    EXPECT_EQ(one.slipOnsets(), four.slipOnsets());
  }
  EXPECT_GT(onsets, 0);
  expectIdentical(one, four);
}

// The onsets the log records are every pair flagged as one, in pair order:
// the word-at-a-time scan against the plain one, on a list whose length is
// not a whole number of words.
TEST(Determinism, SlipOnsetsAreEveryFlaggedPairInOrder) {
  Simulation sim = denseGas(1);
  ASSERT_TRUE(sim.initialize().ok());
  ASSERT_NE(sim.contacts().size() % 8, 0u) << "a list whose tail is not a whole word";
  long onsets = 0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(sim.step().ok());
    std::vector<uint32_t> flagged;
    for (size_t p = 0; p < sim.contacts().size(); ++p)
      if (sim.contacts().flags[p] & contact_flag::kSlipOnset) flagged.push_back(static_cast<uint32_t>(p));
    ASSERT_EQ(sim.slipOnsets(), flagged) << "step " << k;
    onsets += static_cast<long>(flagged.size());
  }
  EXPECT_GT(onsets, 100);
}

// The threads' shares of each pass follow their measured speed
// (ParallelPass), so they differ from run to run; the results must not. Here
// they are put far from even and then moved mid-run (the pair pass plans
// its scatter again), while a gas is squeezed into a stressed packing (a
// dilute gas has too few touching pairs at a share's edge to tell): every
// step's stress and the final state are the one-thread run's, and the
// scattered forces are the gathered ones.
TEST(Determinism, AnySharesOfTheWorkGiveTheSameBits) {
  constexpr int kSteps = 900;  // phi = 0.5 to a stressed packing near 0.85
  auto squeezedGas = [](int threads) {
    PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
    Grains g = scene::randomGas(3000, 0.5, 0.0, 5, cell);
    return Simulation(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.5), scene::settingsWith(3e-4, threads));
  };
  Simulation one = squeezedGas(1);
  std::vector<StressTensor> reference;
  for (int k = 0; k < kSteps; ++k) {
    ASSERT_TRUE(one.step().ok());
    reference.push_back(one.internalStress());
  }
  ASSERT_GT(one.pairSums().touching, 3000);
  const std::vector<std::vector<std::vector<double>>> share_sequences = {
      {{0.2, 0.8}, {0.7, 0.3}},
      {{0.1, 0.6, 0.3}, {0.5, 0.0, 0.5}},
  };
  for (const auto& sequence : share_sequences) {
    const int threads = static_cast<int>(sequence.front().size());
    Simulation many = squeezedGas(threads);
    for (int k = 0; k < kSteps; ++k) {
      if (k % (kSteps / 2) == 0) many.runtime().fixShares(sequence[k / (kSteps / 2)]);
      ASSERT_TRUE(many.step().ok());
      ASSERT_EQ(std::memcmp(&reference[k], &many.internalStress(), sizeof(StressTensor)), 0)
          << threads << " threads, step " << k;
    }
    expectIdentical(one, many);
    Grains gathered = many.grains();
    ThreadTeam alone(1);
    ParallelPass serial(alone);
    gatherGrainForces(many.law(), many.contacts(), gathered, serial);
    EXPECT_TRUE(sameBits(many.grains().state.fx, gathered.state.fx)) << threads << " threads";
    EXPECT_TRUE(sameBits(many.grains().state.torque, gathered.state.torque)) << threads << " threads";
  }
}

// The pair pass adds each pair's force to its grains as it goes (scatter);
// on several threads the grains whose pairs straddle two threads' shares
// are gathered from the stored pair forces instead. Either way each grain's
// sum is in pair order: the bits of a plain per-grain gather.
TEST(Determinism, ScatteredForcesAreTheGatheredOnes) {
  for (int threads : {1, 2, 3, 4}) {
    PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
    Grains g = scene::randomGas(3000, 0.5, 0.0, 5, cell);
    Simulation sim(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.5), scene::settingsWith(3e-4, threads));
    for (int k = 0; k < 900; ++k) {  // squeezed from phi = 0.5 to a stressed packing near 0.85
      const StepStatus status = sim.step();
      ASSERT_TRUE(status.ok()) << status.message;
    }
    ASSERT_GT(sim.pairSums().touching, 3000);
    Grains gathered = sim.grains();
    ThreadTeam alone(1);
    ParallelPass serial(alone);
    gatherGrainForces(sim.law(), sim.contacts(), gathered, serial);
    EXPECT_TRUE(sameBits(sim.grains().state.fx, gathered.state.fx)) << threads << " threads";
    EXPECT_TRUE(sameBits(sim.grains().state.fy, gathered.state.fy)) << threads << " threads";
    EXPECT_TRUE(sameBits(sim.grains().state.torque, gathered.state.torque)) << threads << " threads";
  }
}

// A shared grain's pairs leave their forces in slots for the gather. A pair
// that stops touching between two neighbour rebuilds writes no slot: the
// gather must not take the force it left while it touched. Here every grain
// shrinks a little between two passes on one plan, so that many contacts
// open at once, and the second pass's forces must still be the gathered ones.
TEST(Determinism, SharedGrainsForgetPairsThatStopTouching) {
  PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
  Simulation sim(scene::randomGas(3000, 0.5, 0.0, 5, cell), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.5),
                 scene::settingsWith(3e-4, 1));
  for (int k = 0; k < 900; ++k) ASSERT_TRUE(sim.step().ok());  // a stressed packing
  Grains grains = sim.grains();
  ContactStore contacts = sim.contacts();
  ThreadTeam team(2), alone(1);
  ParallelPass even(team, true), serial(alone);
  ScatterPlan plan = planScatter(contacts, grains.size(), even);
  ASSERT_GT(plan.shared_grains.size(), 10u);
  GrainRecordSet records;
  const PairPassContext context{sim.law(), sim.cell().h, {0.0, 0.0}, 0.0};
  auto pass = [&] { computePairForcesAndScatter(context, grains, contacts, plan, records, even); };
  auto expectGathered = [&](const char* when) {
    Grains gathered = grains;
    gatherGrainForces(sim.law(), contacts, gathered, serial);
    EXPECT_TRUE(sameBits(grains.state.fx, gathered.state.fx)) << when;
    EXPECT_TRUE(sameBits(grains.state.fy, gathered.state.fy)) << when;
    EXPECT_TRUE(sameBits(grains.state.torque, gathered.state.torque)) << when;
  };
  pass();
  expectGathered("all in contact");
  const std::vector<uint8_t> touching_before = contacts.flags;
  for (double& r : grains.props.radius) r *= 0.99;
  pass();
  expectGathered("after some contacts opened");
  long opened_at_shared_grains = 0;
  for (size_t p = 0; p < contacts.size(); ++p) {
    const bool opened =
        (touching_before[p] & contact_flag::kTouching) && !(contacts.flags[p] & contact_flag::kTouching);
    if (opened && (plan.shared[contacts.i[p]] || plan.shared[contacts.j[p]])) ++opened_at_shared_grains;
  }
  EXPECT_GT(opened_at_shared_grains, 10) << "too few opened contacts at shared grains to tell ("
                                         << plan.shared_grains.size() << " shared grains)";
}
