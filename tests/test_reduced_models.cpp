// Each simplification of the model is an equivalence, tested: where the
// reduced path claims to give the full model's answer, it gives the same
// bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "builders.h"
#include "same_bits.h"

using namespace grainlog;
using grainlog::testing::sameBits;

namespace {

Simulation squeezedGas(const ContactLaw& law) {
  PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -1.0);
  Grains g = scene::randomGas(1500, 0.5, 0.05, 9, cell);
  return Simulation(std::move(g), cell, law, scene::settingsWith(3e-4));
}

// Spins of every sign, a few of them -0: a frictionless scene must carry
// them unchanged, bit for bit.
void spinGrains(Simulation& sim) {
  std::vector<double>& spin = sim.grains().state.spin;
  for (size_t k = 0; k < spin.size(); ++k) spin[k] = k % 7 == 0 ? -0.0 : std::sin(1.3 * static_cast<double>(k));
}

}  // namespace

// mu = 0 takes the frictionless path: no tangential spring, no torques, no
// spin update, no slip onsets. The full path with a zero tangential
// stiffness (its force is then exactly zero, and never on the cone) must
// move the grains the same; it kicks the spins by zero torques, which
// changes their values nowhere but turns -0 into +0.
TEST(ReducedModels, FrictionlessPathIsTheFullModelWithoutTangentialForce) {
  const ContactLaw frictionless(1000.0, 1000.0, 0.0, 0.5);
  const ContactLaw no_tangential_spring(1000.0, 0.0, 1.0, 0.5);
  ASSERT_FALSE(frictionless.frictional());
  ASSERT_TRUE(no_tangential_spring.frictional());
  Simulation reduced = squeezedGas(frictionless), full = squeezedGas(no_tangential_spring);
  spinGrains(reduced);
  spinGrains(full);
  const std::vector<double> initial_spin = reduced.grains().state.spin;
  long touching = 0;
  for (int k = 0; k < 800; ++k) {
    ASSERT_TRUE(reduced.step().ok());
    ASSERT_TRUE(full.step().ok());
    EXPECT_EQ(reduced.pairSums().slip_onsets, 0);
    EXPECT_EQ(full.pairSums().slip_onsets, 0);
    touching += reduced.pairSums().touching;
  }
  EXPECT_GT(touching, 100000) << "the gas never got dense enough to test contacts";
  const GrainState& a = reduced.grains().state;
  const GrainState& b = full.grains().state;
  EXPECT_TRUE(sameBits(a.sx, b.sx));
  EXPECT_TRUE(sameBits(a.sy, b.sy));
  EXPECT_TRUE(sameBits(a.ux, b.ux));
  EXPECT_TRUE(sameBits(a.uy, b.uy));
  EXPECT_EQ(std::memcmp(&reduced.internalStress(), &full.internalStress(), sizeof(StressTensor)), 0);
  EXPECT_EQ(std::memcmp(&reduced.kinetic().energy, &full.kinetic().energy, sizeof(double)), 0);
  for (double ft : reduced.contacts().ft) EXPECT_EQ(ft, 0.0) << "a frictionless scene keeps no tangential history";
  for (double torque : a.torque) EXPECT_EQ(torque, 0.0);
  EXPECT_TRUE(sameBits(a.spin, initial_spin)) << "nothing changes a frictionless disk's spin";
  size_t negative_zeros = 0;
  for (size_t k = 0; k < initial_spin.size(); ++k) {
    EXPECT_EQ(b.spin[k], initial_spin[k]) << "grain " << k;
    negative_zeros += std::signbit(initial_spin[k]) && initial_spin[k] == 0.0;
  }
  EXPECT_GT(negative_zeros, 0u);
}
