// numerics.precision = mixed: each contact's arithmetic in float, the rest
// in double. Checked against the double kernel on the same state (forces
// to float's precision, the overlap to much better than float would give
// by a plain difference), for the same bits on any thread count and share,
// for the scatter matching the gather, and for an undamped gas keeping its
// energy as the double kernel does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "builders.h"
#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/engine/protocols/observables.h"
#include "same_bits.h"

using namespace grainlog;
using grainlog::testing::sameBits;

namespace {

// A stressed frictional packing: a gas squeezed for 900 steps.
Simulation squeezedGas(int threads, Precision precision) {
  PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
  Grains g = scene::randomGas(3000, 0.5, 0.0, 5, cell);
  SimulationSettings settings = scene::settingsWith(3e-4, threads);
  settings.precision = precision;
  return Simulation(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.5), settings);
}

}  // namespace

TEST(MixedPrecision, ContactForcesAgreeWithDoubleToFloatPrecision) {
  Simulation sim = squeezedGas(1, Precision::kDouble);
  for (int k = 0; k < 900; ++k) ASSERT_TRUE(sim.step().ok());
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  ContactStore in_double = sim.contacts(), in_mixed = sim.contacts();
  const std::array<double, 2> rate{0.01, -0.01};
  const PairPassContext in_doubles{sim.law(), sim.cell().h, rate, sim.dt(), Precision::kDouble};
  PairPassContext in_floats = in_doubles;
  in_floats.precision = Precision::kMixed;
  const PairSums d = computePairForces(in_doubles, sim.grains(), in_double, serial);
  const PairSums m = computePairForces(in_floats, sim.grains(), in_mixed, serial);
  ASSERT_GT(d.touching, 3000);
  EXPECT_EQ(d.touching, m.touching);
  double largest_force = 0.0;
  for (double f : in_double.fn) largest_force = std::max(largest_force, f);
  double worst_force = 0.0, worst_overlap = 0.0;
  long checked = 0;
  for (size_t p = 0; p < in_double.size(); ++p) {
    if (!(in_double.flags[p] & contact_flag::kTouching)) continue;
    // Sliding contacts sit on the Coulomb cone, where a float difference
    // can tip a contact either way; the others must agree closely.
    if ((in_double.flags[p] ^ in_mixed.flags[p]) & contact_flag::kSliding) continue;
    worst_force = std::max({worst_force, std::fabs(in_double.force_x[p] - in_mixed.force_x[p]) / largest_force,
                            std::fabs(in_double.force_y[p] - in_mixed.force_y[p]) / largest_force});
    worst_overlap =
        std::max(worst_overlap, std::fabs(in_double.overlap[p] - in_mixed.overlap[p]) / in_double.overlap[p]);
    ++checked;
  }
  EXPECT_GT(checked, 3000);
  EXPECT_LT(worst_force, 1e-5);
  // A float difference of two distances near 1 would leave an overlap of
  // 1e-3 with a relative error near 1e-4; the gap formula keeps it near 1e-7.
  EXPECT_LT(worst_overlap, 2e-6);
  EXPECT_GT(worst_force, 0.0) << "the mixed kernel computed in double";
  EXPECT_NEAR(m.force_branch.xx, d.force_branch.xx, 1e-5 * std::fabs(d.force_branch.xx));
  EXPECT_NEAR(m.force_branch.yy, d.force_branch.yy, 1e-5 * std::fabs(d.force_branch.yy));
}

TEST(MixedPrecision, TheSameBitsOnAnyThreadCountAndShare) {
  Simulation one = squeezedGas(1, Precision::kMixed);
  Simulation three = squeezedGas(3, Precision::kMixed);
  three.runtime().fixShares({0.2, 0.5, 0.3});
  for (int k = 0; k < 900; ++k) {
    ASSERT_TRUE(one.step().ok());
    ASSERT_TRUE(three.step().ok());
    ASSERT_EQ(std::memcmp(&one.internalStress(), &three.internalStress(), sizeof(StressTensor)), 0) << "step " << k;
  }
  ASSERT_GT(one.pairSums().touching, 3000);
  EXPECT_TRUE(sameBits(one.grains().state.sx, three.grains().state.sx));
  EXPECT_TRUE(sameBits(one.grains().state.spin, three.grains().state.spin));
  EXPECT_TRUE(sameBits(one.contacts().ft, three.contacts().ft));
  // The scatter's sums are those of the per-grain gather from the stored pair forces.
  Grains gathered = three.grains();
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  gatherGrainForces(three.law(), three.contacts(), gathered, serial);
  EXPECT_TRUE(sameBits(three.grains().state.fx, gathered.state.fx));
  EXPECT_TRUE(sameBits(three.grains().state.torque, gathered.state.torque));
}

TEST(MixedPrecision, AnUndampedGasKeepsItsEnergyAsInDouble) {
  auto worstEnergyError = [](Precision precision) {
    PeriodicCell cell;
    Grains g = scene::randomGas(120, 0.5, 0.05, 42, cell);
    cell = scene::strainControlledCell(cell.h[0], cell.h[1]);
    const double kn = 1000.0;
    SimulationSettings settings = scene::settingsWith(0.04 * std::sqrt(g.minMass() / kn));
    settings.precision = precision;
    Simulation sim(std::move(g), cell, ContactLaw(kn, kn, 0.0, 0.0), settings);
    EXPECT_TRUE(sim.initialize().ok());
    auto energy = [&] { return sim.kinetic().energy + elasticEnergy(sim); };
    const double e0 = energy();
    double worst = 0.0;
    long collisions = 0;
    for (int k = 0; k < 4000; ++k) {
      EXPECT_TRUE(sim.step().ok());
      collisions += sim.pairSums().touching;
      worst = std::max(worst, std::fabs(energy() - e0) / e0);
    }
    EXPECT_GT(collisions, 1000);
    return worst;
  };
  const double in_double = worstEnergyError(Precision::kDouble);
  const double in_mixed = worstEnergyError(Precision::kMixed);
  EXPECT_LT(in_mixed, 2e-3);  // the bound the double kernel is held to (test_energy.cpp)
  EXPECT_LT(in_mixed, 3.0 * in_double);
}
