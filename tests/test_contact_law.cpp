// The contact law alone, with no engine around it.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlog/engine/physics/contact_law.h"

using grainlog::ContactLaw;

TEST(ContactLaw, NormalForceIsSpringPlusDashpot) {
  const ContactLaw law(1000.0, 1000.0, 0.5, 0.3);
  const double gamma = law.normalDamping(0.25);
  EXPECT_DOUBLE_EQ(gamma, 2.0 * 0.3 * std::sqrt(1000.0 * 0.25));
  // Approaching (V.n < 0): the dashpot adds to the spring.
  const auto f = law.evaluate(1e-3, -0.01, 0.0, 0.0, gamma, 1e-4);
  EXPECT_DOUBLE_EQ(f.fn, 1000.0 * 1e-3 + gamma * 0.01);
  EXPECT_FALSE(f.sliding);
}

TEST(ContactLaw, NormalForceNeverPulls) {
  const ContactLaw law(1000.0, 1000.0, 0.5, 0.9);
  const double gamma = law.normalDamping(1.0);
  // Separating fast with a small overlap: spring minus dashpot < 0, clamped.
  EXPECT_EQ(law.evaluate(1e-5, 1.0, 0.0, 0.0, gamma, 1e-4).fn, 0.0);
  EXPECT_EQ(law.evaluateNormal(1e-5, 1.0, gamma), 0.0);
}

TEST(ContactLaw, TangentialSpringIsIncrementalAndOpposesSlip) {
  const ContactLaw law(1000.0, 800.0, 1.0, 0.0);
  const double dt = 1e-3;
  // j's contact point moves along +t: the force on j points along -t.
  const auto f = law.evaluate(1e-3, 0.0, 0.02, 0.1, 0.0, dt);
  EXPECT_DOUBLE_EQ(f.ft, 0.1 - 800.0 * 0.02 * dt);
  EXPECT_FALSE(f.sliding);
}

TEST(ContactLaw, CoulombCapSetsForceOnConeAndFlagsSliding) {
  const ContactLaw law(1000.0, 1000.0, 0.4, 0.0);
  const double fn = 1000.0 * 2e-3;                                // 2
  const auto f = law.evaluate(2e-3, 0.0, -10.0, 0.7, 0.0, 1e-3);  // trial 0.7 + 10 = 10.7 > 0.8
  EXPECT_TRUE(f.sliding);
  EXPECT_DOUBLE_EQ(f.ft, 0.4 * fn);
  const auto g = law.evaluate(2e-3, 0.0, 10.0, -0.7, 0.0, 1e-3);
  EXPECT_TRUE(g.sliding);
  EXPECT_DOUBLE_EQ(g.ft, -0.4 * fn);
  // Exactly on the cone is still stuck.
  const auto h = law.evaluate(2e-3, 0.0, 0.0, 0.8, 0.0, 1e-3);
  EXPECT_FALSE(h.sliding);
}
