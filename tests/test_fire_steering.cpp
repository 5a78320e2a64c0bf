// FIRE's steering (physics/fire_relaxation.h): what it does to one state;
// the same bits on any thread count and any shares; and a preparation
// steered by it (prepare.fire_alpha) ends in the packing that the contacts'
// damping alone reaches, in fewer steps, in equilibrium by every criterion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "builders.h"
#include "grainlog/engine/packings/packing_generation.h"
#include "grainlog/engine/protocols/observables.h"
#include "grainlog/engine/protocols/protocols.h"
#include "grainlog/engine/runtime/step_runtime.h"
#include "same_bits.h"

using namespace grainlog;
using grainlog::testing::sameBits;

namespace {

// Two grains in one touching pair that pushes with f_n = 1, their net
// forces `f` and -f, their velocities u0 and u1; a stress-controlled cell
// at rest.
struct TwoGrains {
  Grains grains;
  PeriodicCell cell;
  ContactStore contacts;

  TwoGrains(std::array<double, 2> f, std::array<double, 2> u0, std::array<double, 2> u1) {
    cell.h = {10.0, 10.0};
    cell.mass = 1.0;
    grains = scene::grainsAt({0.5, 0.5}, {{{4.0, 5.0}}, {{4.99, 5.0}}}, cell);
    grains.state.fx = {f[0], -f[0]};
    grains.state.fy = {f[1], -f[1]};
    scene::setVelocity(grains, 0, u0[0], u0[1]);
    scene::setVelocity(grains, 1, u1[0], u1[1]);
    contacts.key = {1};
    contacts.flags = {contact_flag::kTouching};
    contacts.fn = {1.0};
  }
};

Steered steer(TwoGrains& s, double alpha = 0.1, double max_force_ratio = 0.5) {
  StepRuntime runtime(1);
  return steerByFire(FireSteering{alpha, max_force_ratio}, s.grains, s.cell, s.contacts, runtime.kick());
}

}  // namespace

TEST(FireSteering, LeavesAGasAlone) {
  TwoGrains s({0.0, 0.0}, {1.0, 0.0}, {0.0, -1.0});
  s.contacts = ContactStore{};
  EXPECT_EQ(steer(s), Steered::kNo);
  EXPECT_EQ(s.grains.state.ux[0], 1.0);
  EXPECT_EQ(s.grains.state.uy[1], -1.0);
}

TEST(FireSteering, LeavesAPackingFarFromBalanceAlone) {
  // sum |F| / sum f_n = 2 * 0.4 / 1 = 0.8, over the 0.5 allowed.
  TwoGrains s({0.4, 0.0}, {-1.0, 0.0}, {1.0, 0.0});
  EXPECT_EQ(steer(s), Steered::kNo);
  EXPECT_EQ(s.grains.state.ux[0], -1.0);
}

TEST(FireSteering, DecidesAtTheRatioItselfWhicheverGrainsShowIt) {
  // sum |F| / sum f_n = 0.5 exactly: steered at 0.5, not just below it
  // (the full sums decide), nor far below it (the first grains decide).
  for (const auto& [max_force_ratio, expected] :
       {std::pair{0.5, Steered::kTurned}, std::pair{std::nextafter(0.5, 0.0), Steered::kNo},
        std::pair{0.2, Steered::kNo}, std::pair{0.1, Steered::kNo}}) {
    TwoGrains s({0.25, 0.0}, {1.0, 0.0}, {-1.0, 0.0});
    EXPECT_EQ(steer(s, 0.1, max_force_ratio), expected) << "max_force_ratio " << max_force_ratio;
    if (expected == Steered::kNo) {
      EXPECT_EQ(s.grains.state.ux[0], 1.0);
    }
  }
}

TEST(FireSteering, StopsEveryMotionThatClimbs) {
  TwoGrains s({0.1, 0.0}, {-1.0, 0.5}, {1.0, 0.0});  // power -0.2
  s.cell.hdot = {0.3, -0.2};
  s.cell.hddot = {1e-3, 1e-3};  // the cell's own power, -1e-4, is not what decides here
  EXPECT_EQ(steer(s), Steered::kFrozen);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(s.grains.state.ux[k], 0.0);
    EXPECT_EQ(s.grains.state.uy[k], 0.0);
  }
  EXPECT_EQ(s.cell.hdot[0], 0.0);
  EXPECT_EQ(s.cell.hdot[1], 0.0);
}

TEST(FireSteering, ACellClimbingAgainstTheStressStopsTheGrainsToo) {
  TwoGrains s({0.1, 0.0}, {0.1, 0.0}, {-0.1, 0.0});  // the grains' power +0.02
  s.cell.hdot = {1.0, 0.0};
  s.cell.hddot = {-0.5, 0.0};  // the stress pulls the side in while it moves out: power -0.5
  EXPECT_EQ(steer(s), Steered::kFrozen);
  EXPECT_EQ(s.grains.state.ux[0], 0.0);
  EXPECT_EQ(s.cell.hdot[0], 0.0);
}

TEST(FireSteering, TurnsTheVelocitiesTowardTheForces) {
  TwoGrains s({0.1, 0.2}, {0.3, 0.0}, {0.0, -0.4});
  s.cell.axis[1].control = AxisControl::kStrainRate;  // a side that does not follow the stress has no power
  s.cell.hdot = {0.0, 0.7};
  s.cell.hddot = {0.0, -3.0};
  ASSERT_EQ(steer(s, 0.25), Steered::kTurned);
  const double speed = std::sqrt(0.3 * 0.3 + 0.4 * 0.4), force = std::sqrt(2.0 * (0.1 * 0.1 + 0.2 * 0.2));
  EXPECT_DOUBLE_EQ(s.grains.state.ux[0], 0.75 * 0.3 + 0.25 * speed / force * 0.1);
  EXPECT_DOUBLE_EQ(s.grains.state.uy[0], 0.75 * 0.0 + 0.25 * speed / force * 0.2);
  EXPECT_DOUBLE_EQ(s.grains.state.ux[1], 0.75 * 0.0 - 0.25 * speed / force * 0.1);
  EXPECT_DOUBLE_EQ(s.grains.state.uy[1], -0.75 * 0.4 - 0.25 * speed / force * 0.2);
  EXPECT_EQ(s.cell.hdot[1], 0.7);
}

// Steered at every step of a gas squeezed into a stressed packing and then
// left to relax in its cell, turned and frozen by turns: every step's
// stress and the final state are the one-thread run's on 2 and 3 threads
// with uneven shares.
TEST(FireSteering, SameBitsOnAnyThreadsAndShares) {
  constexpr int kSteps = 1300, kSqueezed = 850;  // phi = 0.5 to about 0.83, then held
  auto holdCellAfterSqueeze = [](Simulation& sim, int k) {
    if (k != kSqueezed) return;
    for (AxisLoading& axis : sim.cell().axis) axis.strain_rate = 0.0;
  };
  auto steeredSqueeze = [](int threads) {
    PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
    Grains g = scene::randomGas(3000, 0.5, 0.05, 5, cell);
    Simulation sim(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.0, 0.5), scene::settingsWith(3e-4, threads));
    sim.setFireSteering(FireSteering{1e-3, 10.0});
    return sim;
  };
  Simulation one = steeredSqueeze(1);
  std::vector<StressTensor> reference;
  int turned = 0, frozen = 0;
  for (int k = 0; k < kSteps; ++k) {
    holdCellAfterSqueeze(one, k);
    ASSERT_TRUE(one.step().ok());
    reference.push_back(one.internalStress());
    turned += one.lastSteering() == Steered::kTurned;
    frozen += one.lastSteering() == Steered::kFrozen;
  }
  EXPECT_GT(turned, 0);
  EXPECT_GT(frozen, 0);
  ASSERT_GT(one.pairSums().touching, 3000);
  for (const std::vector<double>& shares : {std::vector<double>{0.2, 0.8}, std::vector<double>{0.1, 0.6, 0.3}}) {
    const int threads = static_cast<int>(shares.size());
    Simulation many = steeredSqueeze(threads);
    many.runtime().fixShares(shares);
    for (int k = 0; k < kSteps; ++k) {
      holdCellAfterSqueeze(many, k);
      ASSERT_TRUE(many.step().ok());
      ASSERT_EQ(std::memcmp(&reference[k], &many.internalStress(), sizeof(StressTensor)), 0)
          << threads << " threads, step " << k;
    }
    EXPECT_TRUE(sameBits(one.grains().state.sx, many.grains().state.sx)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.grains().state.ux, many.grains().state.ux)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.grains().state.uy, many.grains().state.uy)) << threads << " threads";
    EXPECT_EQ(std::memcmp(one.cell().h.data(), many.cell().h.data(), sizeof(one.cell().h)), 0);
  }
}

namespace {

class LastSample : public RunObserver {
 public:
  void onMacroRow(const MacroRow& m) override { last = m; }
  MacroRow last;
};

struct Preparation {
  PhaseOutcome outcome;
  int64_t steps = 0;
  EquilibriumMeasures equilibrium;
};

Preparation prepare(double fire_alpha) {
  EngineConfig config;
  config.grains.count = 300;
  config.output.macro_every = 1000;
  config.prepare.fire_alpha = fire_alpha;
  Grains g(polydisperseRadii(config.grains.count, config.grains.size_ratio, 3), 1.0);
  PeriodicCell cell = placeRandomGas(g, config.prepare.phi_initial, 3);
  applyCellInertia(config, g, cell);
  const SimulationSettings settings = simulationSettings(config, g);
  Simulation sim(std::move(g), cell, contactLaw(config, 0.0), settings);
  configurePreparation(sim, config);
  EXPECT_TRUE(sim.initialize().ok());
  LastSample observer;
  StepBudget budget{3000000};
  Preparation p;
  p.outcome = runPreparation(sim, config, phaseReferenceNow(sim, RunPhase::kPrepare), budget, observer);
  p.steps = sim.stepCount();
  p.equilibrium = measureEquilibrium(sim, rattlerMinContacts(false), kSigma3);
  return p;
}

}  // namespace

TEST(FireSteering, APreparationSteeredEndsInTheSamePackingSooner) {
  const Preparation damped = prepare(0.0), steered = prepare(1e-3);
  ASSERT_TRUE(damped.outcome.status.ok()) << damped.outcome.status.message;
  ASSERT_TRUE(steered.outcome.status.ok()) << steered.outcome.status.message;
  ASSERT_EQ(steered.outcome.stop_reason, StopReason::kEquilibrium);
  const PrepareConfig tolerances;
  EXPECT_LT(steered.equilibrium.stress_error, tolerances.stress_tolerance);
  EXPECT_LT(steered.equilibrium.velocity_rms, tolerances.velocity_tolerance);
  EXPECT_LT(steered.equilibrium.unbalanced_force, tolerances.force_tolerance);
  EXPECT_LT(steered.equilibrium.cell_rate, tolerances.velocity_tolerance);
  EXPECT_LT(steered.steps, damped.steps * 3 / 4) << "damped " << damped.steps << ", steered " << steered.steps;
  // The steering starts once the rearrangements are over: the same packing,
  // only settled sooner.
  EXPECT_NEAR(steered.outcome.last.phi, damped.outcome.last.phi, 1e-4);
  EXPECT_NEAR(steered.outcome.last.z_star, damped.outcome.last.z_star, 0.05);
}
