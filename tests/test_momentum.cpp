// Newton's third law, per contact and for the whole system.
#include <gtest/gtest.h>

#include <cmath>

#include "builders.h"
#include "grainlog/engine/physics/random.h"

using namespace grainlog;

TEST(Momentum, TotalFluctuatingMomentumStaysZero) {
  PeriodicCell cell;
  Grains g = scene::randomGas(200, 0.5, 0.1, 7, cell);
  cell = scene::strainControlledCell(cell.h[0], cell.h[1], 1e-3, -1e-3);  // deforming: still no drag on u
  const double kn = 1000.0;
  Simulation sim(std::move(g), cell, ContactLaw(kn, kn, 1.0, 0.5),
                 scene::settingsWith(0.04 * std::sqrt(M_PI / 36.0 / kn)));
  ASSERT_TRUE(sim.initialize().ok());
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(sim.step().ok());
  const auto& s = sim.grains().state;
  const auto& p = sim.grains().props;
  double px = 0, py = 0, scale = 0;
  for (size_t k = 0; k < sim.grains().size(); ++k) {
    px += p.mass[k] * s.ux[k];
    py += p.mass[k] * s.uy[k];
    scale += p.mass[k] * std::hypot(s.ux[k], s.uy[k]);
  }
  EXPECT_GT(sim.neighbors().buildCount(), 1);
  EXPECT_LT(std::fabs(px), 1e-12 * scale);
  EXPECT_LT(std::fabs(py), 1e-12 * scale);
}

namespace {

// Two disks in contact at a random angle, overlap and velocities, stepped
// five times to build some tangential history under `law`; `check(sim, ri,
// rj, lx, ly)` then looks at each pair still loaded (l: from disk 0 to 1).
// Returns how many were checked.
template <typename Check>
int checkLoadedPairs(uint64_t seed, const ContactLaw& law, Check check) {
  Random random(seed);
  int tested = 0;
  for (int trial = 0; trial < 50; ++trial) {
    PeriodicCell cell = scene::strainControlledCell(10.0, 10.0);
    const double ri = random.uniform(0.2, 0.5), rj = random.uniform(0.2, 0.5);
    const double angle = random.uniform(0.0, 2.0 * M_PI), overlap = random.uniform(1e-4, 5e-3);
    const double d = ri + rj - overlap;
    Grains g =
        scene::grainsAt({ri, rj}, {{{5.0, 5.0}}, {{5.0 + d * std::cos(angle), 5.0 + d * std::sin(angle)}}}, cell);
    scene::setVelocity(g, 0, random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1), random.uniform(-1, 1));
    scene::setVelocity(g, 1, random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1), random.uniform(-1, 1));
    Simulation sim(std::move(g), cell, law, scene::settingsWith(1e-4));
    EXPECT_TRUE(sim.initialize().ok());
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(sim.step().ok());                   // build some tangential history
    if (sim.pairSums().touching == 0 || sim.contacts().fn[0] == 0.0) continue;  // separated, or unloaded by the dashpot
    ++tested;
    const auto& s = sim.grains().state;
    check(sim, ri, rj, (s.sx[1] - s.sx[0]) * cell.h[0], (s.sy[1] - s.sy[0]) * cell.h[1]);
  }
  return tested;
}

}  // namespace

TEST(Momentum, EachContactBalancesForceAndTorque) {
  const int tested = checkLoadedPairs(3, ContactLaw(1000.0, 1000.0, 0.7, 0.5),
                                      [](const Simulation& sim, double ri, double rj, double lx, double ly) {
                                        const auto& s = sim.grains().state;
                                        EXPECT_EQ(s.fx[0], -s.fx[1]);
                                        EXPECT_EQ(s.fy[0], -s.fy[1]);
                                        // Angular momentum: r_i x F_i + tau_i + r_j x F_j + tau_j = l x F_j + tau_i +
                                        // tau_j = 0.
                                        const double moment = lx * s.fy[1] - ly * s.fx[1] + s.torque[0] + s.torque[1];
                                        const double scale = std::hypot(s.fx[1], s.fy[1]) * (ri + rj);
                                        EXPECT_NEAR(moment, 0.0, 1e-12 * scale);
                                        EXPECT_NE(sim.contacts().ft[0], 0.0);
                                      });
  EXPECT_GT(tested, 20);
}

// contact.lever_arm = radius (Cundall-Strack's, LAMMPS's): each grain's
// torque is -R f_t, so a contact's moment is l x F + tau_i + tau_j = -delta f_t
// instead of zero; the radius law trades exact angular momentum for the
// peers' convention.
TEST(Momentum, RadiusLeverArmsGiveTorquesRFtAndAMomentOfMinusDeltaFt) {
  const int tested = checkLoadedPairs(4, ContactLaw(1000.0, 1000.0, 0.7, 0.5, LeverArm::kRadius),
                                      [](const Simulation& sim, double ri, double rj, double lx, double ly) {
                                        const auto& s = sim.grains().state;
                                        const double ft = sim.contacts().ft[0], delta = sim.contacts().overlap[0];
                                        ASSERT_NE(ft, 0.0);
                                        EXPECT_DOUBLE_EQ(s.torque[0], -ri * ft);
                                        EXPECT_DOUBLE_EQ(s.torque[1], -rj * ft);
                                        const double moment = lx * s.fy[1] - ly * s.fx[1] + s.torque[0] + s.torque[1];
                                        const double scale = std::hypot(s.fx[1], s.fy[1]) * (ri + rj);
                                        EXPECT_NEAR(moment, -delta * ft, 1e-12 * scale);
                                      });
  EXPECT_GT(tested, 20);
}

TEST(Momentum, ObliqueFrictionalCollisionConservesAngularMomentum) {
  PeriodicCell cell = scene::strainControlledCell(20.0, 20.0);
  Grains g = scene::grainsAt({0.5, 0.3}, {{{8.0, 10.0}}, {{9.5, 10.3}}}, cell);
  scene::setVelocity(g, 0, 0.1, 0.0, 2.0);
  scene::setVelocity(g, 1, -0.1, -0.02, -1.0);
  auto angularMomentum = [&](const Simulation& sim) {
    const auto& s = sim.grains().state;
    const auto& p = sim.grains().props;
    double l = 0;
    for (size_t k = 0; k < 2; ++k) {
      const auto r = scene::unwrappedPosition(sim.grains(), sim.cell(), k);
      l += p.mass[k] * (r[0] * s.uy[k] - r[1] * s.ux[k]) + s.spin[k] / p.inv_inertia[k];
    }
    return l;
  };
  Simulation sim(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.3, 0.7), scene::settingsWith(2e-4));
  ASSERT_TRUE(sim.initialize().ok());
  const double before = angularMomentum(sim);
  long touching = 0;
  for (int k = 0; k < 40000; ++k) {
    ASSERT_TRUE(sim.step().ok());
    touching += sim.pairSums().touching;
  }
  ASSERT_GT(touching, 10);
  // Velocity Verlet with half-step velocities: conserved to rounding and O(dt^2) terms.
  EXPECT_NEAR(angularMomentum(sim), before, 1e-6 * std::fabs(before));
}
