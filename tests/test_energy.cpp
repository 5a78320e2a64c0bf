// Without damping or friction the dynamics is Hamiltonian: velocity Verlet
// keeps the total energy bounded, with an error that shrinks like dt^2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "builders.h"
#include "grainlog/engine/protocols/observables.h"

using namespace grainlog;

namespace {

double totalEnergy(const Simulation& sim) {
  return sim.kinetic().energy + elasticEnergy(sim);
}

// Largest relative energy error over a fixed physical duration.
double maxEnergyError(double step_factor, uint64_t seed = 42) {
  PeriodicCell cell;
  Grains g = scene::randomGas(120, 0.5, 0.05, seed, cell);
  cell = scene::strainControlledCell(cell.h[0], cell.h[1]);
  const double kn = 1000.0;
  const double tr = std::sqrt(g.minMass() / kn);
  Simulation sim(std::move(g), cell, ContactLaw(kn, kn, 0.0, 0.0), scene::settingsWith(step_factor * tr));
  EXPECT_TRUE(sim.initialize().ok());
  const double e0 = totalEnergy(sim);
  const long steps = std::lround(4000 * 0.04 / step_factor);
  double worst = 0.0;
  long collisions = 0;
  for (long k = 0; k < steps; ++k) {
    EXPECT_TRUE(sim.step().ok());
    collisions += sim.pairSums().touching;
    worst = std::max(worst, std::fabs(totalEnergy(sim) - e0) / e0);
  }
  EXPECT_GT(collisions, 1000) << "the gas must collide for the test to mean something";
  return worst;
}

}  // namespace

TEST(Energy, ConservedWithoutDampingAndFriction) {
  EXPECT_LT(maxEnergyError(0.04), 2e-3);
}

// One gas's worst error depends on the collisions its trajectory meets, and
// the trajectories of the two time steps part (the gas is chaotic), so the
// ratio of one gas spreads from 2 to 10 over seeds. Summed over eight
// gases it came out at 3.6-4.8 for ten sets of seeds; a first-order
// integrator would give about 2.
TEST(Energy, ErrorShrinksLikeDtSquared) {
  double coarse = 0.0, fine = 0.0;
  for (uint64_t seed = 40; seed < 48; ++seed) {
    coarse += maxEnergyError(0.04, seed);
    fine += maxEnergyError(0.02, seed);
  }
  const double ratio = coarse / fine;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.5);
}
