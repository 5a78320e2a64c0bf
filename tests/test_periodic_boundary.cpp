// Periodic images: a contact across the boundary is the same contact as in
// the interior, also while the cell deforms; wrapping keeps the unwrapped
// trajectory continuous.
#include <gtest/gtest.h>

#include <cmath>

#include "builders.h"
#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/engine/physics/neighbor_list.h"

using namespace grainlog;

namespace {

struct PairResult {
  double fn, ft, fx, fy;
};

PairResult pairForces(double x0, double y0, const std::array<double, 2>& rate) {
  PeriodicCell cell = scene::strainControlledCell(10.0, 8.0, rate[0], rate[1]);
  // Branch vector (0.8, 0.5): |l| = 0.943, overlap 0.007 for radii 0.5 + 0.45.
  Grains g = scene::grainsAt({0.5, 0.45}, {{{x0, y0}}, {{x0 + 0.8, y0 + 0.5}}}, cell);
  scene::setVelocity(g, 0, 0.02, -0.01, 0.3);
  scene::setVelocity(g, 1, -0.01, 0.03, -0.2);
  ContactStore contacts;
  NeighborList neighbors(0.1);
  neighbors.build(g, cell, contacts);
  EXPECT_EQ(contacts.size(), 1u);
  const ContactLaw law(1000.0, 1000.0, 10.0, 0.5);
  const double m0 = g.props.mass[0], m1 = g.props.mass[1];
  contacts.damping[0] = law.normalDamping(m0 * m1 / (m0 + m1));
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  for (int k = 0; k < 3; ++k) computePairForces({law, cell.h, rate, 1e-4}, g, contacts, serial);
  return {contacts.fn[0], contacts.ft[0], contacts.force_x[0], contacts.force_y[0]};
}

void expectSame(const PairResult& a, const PairResult& b) {
  const double scale = std::fabs(a.fn) + std::fabs(a.ft);
  EXPECT_NEAR(a.fn, b.fn, 1e-12 * scale);
  EXPECT_NEAR(a.ft, b.ft, 1e-12 * scale);
  EXPECT_NEAR(a.fx, b.fx, 1e-12 * scale);
  EXPECT_NEAR(a.fy, b.fy, 1e-12 * scale);
}

}  // namespace

TEST(PeriodicBoundary, ContactAcrossBoundaryEqualsInteriorContact) {
  const std::array<double, 2> still{0.0, 0.0};
  const PairResult interior = pairForces(4.0, 3.0, still);
  EXPECT_GT(interior.fn, 0.0);
  expectSame(interior, pairForces(9.6, 3.0, still));  // across x
  expectSame(interior, pairForces(4.0, 7.8, still));  // across y
  expectSame(interior, pairForces(9.7, 7.9, still));  // across the corner
}

TEST(PeriodicBoundary, ContactAcrossBoundaryEqualsInteriorContactInDeformingCell) {
  // The affine velocity difference of the images enters through hdot h^-1 l,
  // the same for both copies of the pair.
  const std::array<double, 2> rate{0.05, -0.08};
  const PairResult interior = pairForces(4.0, 3.0, rate);
  expectSame(interior, pairForces(9.6, 7.8, rate));
  const PairResult still = pairForces(4.0, 3.0, {0.0, 0.0});
  EXPECT_GT(std::fabs(interior.fn - still.fn), 1e-6) << "the cell's rate must matter";
}

TEST(PeriodicBoundary, PairTrajectoryIsTheSameAcrossTheBoundaryWhileCellDeforms) {
  auto run = [](double x0, double y0) {
    PeriodicCell cell = scene::strainControlledCell(10.0, 8.0, 0.02, -0.03);
    Grains g = scene::grainsAt({0.5, 0.45}, {{{x0, y0}}, {{x0 + 0.8, y0 + 0.5}}}, cell);
    scene::setVelocity(g, 0, 0.05, 0.01, 0.3);
    scene::setVelocity(g, 1, -0.04, 0.02, -0.2);
    Simulation sim(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.5), scene::settingsWith(2e-4));
    EXPECT_TRUE(sim.initialize().ok());
    for (int k = 0; k < 5000; ++k) EXPECT_TRUE(sim.step().ok());
    const auto a = scene::unwrappedPosition(sim.grains(), sim.cell(), 0);
    const auto b = scene::unwrappedPosition(sim.grains(), sim.cell(), 1);
    const auto& s = sim.grains().state;
    return std::array<double, 5>{b[0] - a[0], b[1] - a[1], s.ux[1] - s.ux[0], s.uy[1] - s.uy[0], s.spin[1]};
  };
  const auto interior = run(4.0, 3.0);
  const auto across = run(9.6, 7.8);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(interior[k], across[k], 1e-9) << k;
}

TEST(PeriodicBoundary, WrappingKeepsUnwrappedPositionContinuous) {
  PeriodicCell cell = scene::strainControlledCell(3.0, 2.5);
  Grains g = scene::grainsAt({0.3}, {{{1.0, 1.0}}}, cell);
  scene::setVelocity(g, 0, 0.7, -0.45);
  const double dt = 1e-3;
  Simulation sim(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.0, 0.0), scene::settingsWith(dt));
  ASSERT_TRUE(sim.initialize().ok());
  auto previous = scene::unwrappedPosition(sim.grains(), sim.cell(), 0);
  int wraps = 0;
  for (int k = 0; k < 20000; ++k) {
    const int image = sim.grains().state.image_x[0] + sim.grains().state.image_y[0];
    ASSERT_TRUE(sim.step().ok());
    if (sim.grains().state.image_x[0] + sim.grains().state.image_y[0] != image) ++wraps;
    const auto now = scene::unwrappedPosition(sim.grains(), sim.cell(), 0);
    const double step_length = std::hypot(now[0] - previous[0], now[1] - previous[1]);
    const auto& s = sim.grains().state;
    ASSERT_NEAR(step_length, std::hypot(s.ux[0], s.uy[0]) * dt, 1e-6 * dt + 1e-12) << k;
    EXPECT_GE(s.sx[0], 0.0);
    EXPECT_LT(s.sx[0], 1.0);
    previous = now;
  }
  EXPECT_GT(wraps, 5);
}
