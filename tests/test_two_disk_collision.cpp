// Two-disk normal collisions against the linear spring-dashpot solution.
//
// Overlap obeys m* d'' = -kn d - gamma d' while the force kn d + gamma d' is
// positive, with w0 = sqrt(kn/m*), zeta = gamma / (2 sqrt(kn m*)):
//   d(t) = v0/wd exp(-zeta w0 t) sin(wd t), wd = w0 sqrt(1 - zeta^2).
// Without the no-cohesion clamp, contact ends at wd t = pi and
// e = exp(-pi zeta / sqrt(1 - zeta^2)). With it (our law), the force vanishes
// earlier, where tan(wd t*) = -2 zeta sqrt(1-zeta^2) / (1 - 2 zeta^2), and
// the grains leave with the velocity they have then: e = -d'(t*)/v0. The two
// agree to 1% for zeta <= 0.05 and part ways above (e(0.98) = 0.139, not 0).
#include <gtest/gtest.h>

#include <cmath>

#include "builders.h"
#include "grainlog/engine/physics/simulation.h"

using namespace grainlog;

namespace {

struct Collision {
  double restitution;
  double force_duration;  // time with f_n > 0
};

// Two equal disks (R = 0.5, m = pi/4) approaching head-on at relative speed v0.
Collision collide(double zeta, double step_factor) {
  const double kn = 1000.0, r = 0.5, v0 = 0.1;
  PeriodicCell cell = scene::strainControlledCell(20.0, 20.0);
  Grains g = scene::grainsAt({r, r}, {{{9.0, 10.0}}, {{10.0 + 1e-6, 10.0}}}, cell);
  scene::setVelocity(g, 0, 0.5 * v0, 0.0);
  scene::setVelocity(g, 1, -0.5 * v0, 0.0);
  const double m = g.props.mass[0];
  const double dt = step_factor * std::sqrt(m / kn);
  Simulation sim(std::move(g), cell, ContactLaw(kn, kn, 0.0, zeta), scene::settingsWith(dt));
  EXPECT_TRUE(sim.initialize().ok());
  long force_steps = 0;
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    EXPECT_TRUE(sim.step().ok());
    const bool pushing = sim.pairSums().touching > 0 && sim.contacts().fn[0] > 0.0;
    if (pushing) {
      touched = true;
      ++force_steps;
    } else if (touched) {
      break;
    }
  }
  const auto& s = sim.grains().state;
  return {(s.ux[1] - s.ux[0]) / v0, static_cast<double>(force_steps) * dt};
}

struct Exact {
  double restitution, duration;
};

Exact clampedSolution(double zeta, double reduced_mass, double kn) {
  const double w0 = std::sqrt(kn / reduced_mass), root = std::sqrt(1.0 - zeta * zeta), wd = w0 * root;
  const double phase = M_PI - std::atan2(2.0 * zeta * root, 1.0 - 2.0 * zeta * zeta);  // wd t*
  const double t = phase / wd;
  const double rate = std::exp(-zeta * w0 * t) * (std::cos(phase) - zeta / root * std::sin(phase));
  return {-rate, t};
}

}  // namespace

TEST(TwoDiskCollision, RestitutionMatchesClassicFormulaWhereClampIsNegligible) {
  for (double zeta : {0.0, 0.01, 0.05}) {
    const Collision c = collide(zeta, 0.005);
    const double classic = std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(c.restitution, classic, 0.01 * classic) << "zeta = " << zeta;
  }
}

TEST(TwoDiskCollision, RestitutionAndDurationMatchClampedSolutionForAllZeta) {
  const double kn = 1000.0, m = M_PI * 0.25, reduced = 0.5 * m;
  for (double zeta : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98}) {
    const Collision c = collide(zeta, 0.005);
    const Exact e = clampedSolution(zeta, reduced, kn);
    EXPECT_NEAR(c.restitution, e.restitution, 0.01 * e.restitution) << "zeta = " << zeta;
    EXPECT_NEAR(c.force_duration, e.duration, 0.01 * e.duration) << "zeta = " << zeta;
  }
}

TEST(TwoDiskCollision, UndampedDurationIsHalfPeriod) {
  const double kn = 1000.0, m = M_PI * 0.25, reduced = 0.5 * m;
  for (double zeta : {0.0, 0.01}) {
    const Collision c = collide(zeta, 0.005);
    const double half_period = M_PI / (std::sqrt(kn / reduced) * std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(c.force_duration, half_period, 0.01 * half_period) << "zeta = " << zeta;
  }
}

TEST(TwoDiskCollision, PaperDampingIsStillResolvedAtPaperTimeStep) {
  // At dt = sqrt(m_min/kn)/25 the restitution at zeta = 0.98 stays within 5%.
  const double kn = 1000.0, m = M_PI * 0.25;
  const Collision c = collide(0.98, 0.04);
  const Exact e = clampedSolution(0.98, 0.5 * m, kn);
  EXPECT_NEAR(c.restitution, e.restitution, 0.05 * e.restitution);
}
