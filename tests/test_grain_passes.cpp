// The step's passes over the grains, which work a vector register's width
// of grains at a time, against one grain at a time as written here: the
// same bits for velocities, spins, positions and image counters (grains
// crossing the boundary among them), the largest displacement since the
// neighbour list's build, and the kinetic sums in grain order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "builders.h"
#include "grainlog/engine/physics/integrator.h"
#include "same_bits.h"

using namespace grainlog;
using grainlog::testing::sameBits;

namespace {

// 103 grains (not a multiple of any register's width), with forces and
// torques, several about to leave the cell on each side.
Grains movingGrains(PeriodicCell& cell) {
  Grains g = scene::randomGas(103, 0.3, 0.5, 7, cell);
  GrainState& s = g.state;
  for (size_t k = 0; k < g.size(); ++k) {
    s.fx[k] = 0.3 * std::sin(1.7 * k);
    s.fy[k] = -0.2 * std::cos(0.9 * k);
    s.torque[k] = 0.05 * std::sin(3.1 * k);
    s.spin[k] = 0.1 * std::cos(2.3 * k);
  }
  for (size_t k : {3u, 40u, 77u}) s.sx[k] = 1.0 - 1e-9, s.ux[k] = 1.0;
  for (size_t k : {8u, 41u, 102u}) s.sy[k] = 1e-9, s.uy[k] = -1.0;
  return g;
}

void expectSameGrains(const GrainState& a, const GrainState& b) {
  EXPECT_TRUE(sameBits(a.sx, b.sx));
  EXPECT_TRUE(sameBits(a.sy, b.sy));
  EXPECT_TRUE(sameBits(a.ux, b.ux));
  EXPECT_TRUE(sameBits(a.uy, b.uy));
  EXPECT_TRUE(sameBits(a.spin, b.spin));
  EXPECT_EQ(a.image_x, b.image_x);
  EXPECT_EQ(a.image_y, b.image_y);
}

}  // namespace

TEST(GrainPasses, KickDriftAndMeasureIsOneGrainAtATime) {
  PeriodicCell cell;
  const Grains start = movingGrains(cell);
  std::vector<double> sx_built = start.state.sx, sy_built = start.state.sy;
  for (size_t k = 0; k < start.size(); ++k) sx_built[k] += 0.01 * std::sin(0.3 * k), sy_built[k] -= 0.02;
  const CellStepKinematics kinematics{{cell.h[0] * 1.001, cell.h[1] * 0.999}, cell.h, {0.0, 0.0}};
  const double dt = 0.05;
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  for (bool spins : {true, false}) {
    for (size_t built_count : {start.size(), size_t{0}}) {
      SCOPED_TRACE(::testing::Message() << "spins " << spins << ", built " << built_count);
      const BuildPositions built{sx_built.data(), sy_built.data(), built_count, cell.h};
      Grains fast = start, slow = start;
      const double largest = kickDriftAndMeasure(fast, 0.5 * dt, kinematics, dt, serial, spins, built);
      double slow_largest = 0.0;
      for (size_t k = 0; k < slow.size(); ++k) {
        if (spins)
          grain_update::kick<true>(slow.state, slow.props, k, 0.5 * dt);
        else
          grain_update::kick<false>(slow.state, slow.props, k, 0.5 * dt);
        grain_update::drift(slow.state, k, dt / kinematics.h_mid[0], dt / kinematics.h_mid[1]);
        slow_largest = std::max(slow_largest, built.displacementSquared(slow.state, k));
      }
      expectSameGrains(fast.state, slow.state);
      EXPECT_EQ(std::memcmp(&largest, &slow_largest, sizeof(double)), 0) << largest << " " << slow_largest;
      EXPECT_EQ(largest > 0.0, built_count > 0);
      int wrapped = 0;
      for (size_t k = 0; k < slow.size(); ++k) wrapped += slow.state.image_x[k] != 0 || slow.state.image_y[k] != 0;
      EXPECT_GE(wrapped, 6) << "the grains meant to cross the boundary did not";
    }
  }
}

// The records the drift writes for the pair pass are its grains' values
// after the drift and the wraps, as packing them afterwards gives.
TEST(GrainPasses, TheDriftWritesTheRecordsOfTheDriftedGrains) {
  PeriodicCell cell;
  Grains fused = movingGrains(cell);
  const CellStepKinematics kinematics{{cell.h[0] * 1.001, cell.h[1] * 0.999}, cell.h, {0.0, 0.0}};
  const double dt = 0.05;
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  const BuildPositions built{fused.state.sx.data(), fused.state.sy.data(), 0, cell.h};
  Grains plain = fused;
  std::vector<GrainRecord> written(fused.size()), packed(fused.size());
  kickDriftAndMeasure(fused, 0.5 * dt, kinematics, dt, serial, true, built, &written);
  kickDriftAndMeasure(plain, 0.5 * dt, kinematics, dt, serial, true, built);
  expectSameGrains(fused.state, plain.state);
  packGrainRecords(plain, 0, plain.size(), packed);
  int wrapped = 0;
  for (size_t k = 0; k < fused.size(); ++k) {
    SCOPED_TRACE(k);
    const GrainRecord& w = written[k];
    const GrainRecord& p = packed[k];
    EXPECT_EQ(std::memcmp(&w, &p, offsetof(GrainRecord, unused)), 0);
    EXPECT_EQ(w.sx, plain.state.sx[k]);
    EXPECT_EQ(w.radius, plain.props.radius[k]);
    wrapped += plain.state.image_x[k] != 0 || plain.state.image_y[k] != 0;
  }
  EXPECT_GE(wrapped, 6) << "no record of a wrapped grain was checked";
}

TEST(GrainPasses, SecondKickAndKineticSumsAreOneGrainAtATime) {
  PeriodicCell cell;
  const Grains start = movingGrains(cell);
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  for (bool spins : {true, false}) {
    Grains fast = start, slow = start;
    const KineticSums sums = kickGrainsAndMeasure(fast, 0.02, serial, spins);
    KineticSums slow_sums;
    for (size_t k = 0; k < slow.size(); ++k) {
      if (spins)
        grain_update::kick<true>(slow.state, slow.props, k, 0.02);
      else
        grain_update::kick<false>(slow.state, slow.props, k, 0.02);
      const double m = slow.props.mass[k], ux = slow.state.ux[k], uy = slow.state.uy[k], w = slow.state.spin[k];
      slow_sums.momentum_flux.xx += m * ux * ux;
      slow_sums.momentum_flux.yy += m * uy * uy;
      slow_sums.momentum_flux.xy += m * ux * uy;
      slow_sums.energy += 0.5 * (m * (ux * ux + uy * uy) + w * w / slow.props.inv_inertia[k]);
    }
    expectSameGrains(fast.state, slow.state);
    EXPECT_EQ(std::memcmp(&sums.momentum_flux, &slow_sums.momentum_flux, sizeof(StressTensor)), 0);
    EXPECT_EQ(std::memcmp(&sums.energy, &slow_sums.energy, sizeof(double)), 0);
    EXPECT_GT(sums.energy, 0.0);
  }
}
