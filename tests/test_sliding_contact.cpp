// A sheared contact loads its tangential spring to the Coulomb cone, slides,
// reports one slip onset per onset, and sticks again when unloaded.
#include <gtest/gtest.h>

#include "builders.h"
#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/engine/physics/neighbor_list.h"

using namespace grainlog;

namespace {

// Two disks of radius 0.5 touching along x at the given distance, listed.
struct TouchingPair {
  explicit TouchingPair(double distance)
      : cell(scene::strainControlledCell(10.0, 10.0)),
        grains(scene::grainsAt({0.5, 0.5}, {{{5.0, 5.0}}, {{5.0 + distance, 5.0}}}, cell)) {
    NeighborList(0.1).build(grains, cell, contacts);
  }
  PairSums evaluate(const ContactLaw& law, double dt) {
    ThreadTeam alone(1);
    ParallelPass serial(alone);
    return computePairForces({law, cell.h, {0.0, 0.0}, dt}, grains, contacts, serial);
  }
  PeriodicCell cell;
  Grains grains;
  ContactStore contacts;
};

}  // namespace

TEST(SlidingContact, LoadsSlidesOnceAndSticksWhenUnloaded) {
  TouchingPair pair(0.999);  // overlap 1e-3 along x
  Grains& g = pair.grains;
  const ContactStore& contacts = pair.contacts;
  const double kn = 1000.0, mu = 0.505, dt = 1e-3, v = 0.01;  // cone 0.505: never hit exactly
  const ContactLaw law(kn, kn, mu, 0.0);
  ASSERT_EQ(contacts.size(), 1u);
  auto evaluate = [&]() { return pair.evaluate(law, dt); };

  const double cone = mu * kn * 1e-3;
  const double increment = kn * v * dt;  // 0.01 per step
  // n = +x, t = +y. j's contact point moves along +t: f_t on j grows negative.
  scene::setVelocity(g, 1, 0.0, v);
  long onsets = 0, sliding_steps = 0;
  for (int k = 0; k < 60; ++k) {
    const PairSums sums = evaluate();
    onsets += sums.slip_onsets;
    sliding_steps += sums.sliding;
    EXPECT_NEAR(contacts.fn[0], kn * 1e-3, 1e-12);
    if (k < 50) {
      EXPECT_NEAR(contacts.ft[0], -increment * (k + 1), 1e-12) << k;
    }
  }
  EXPECT_EQ(onsets, 1);
  EXPECT_EQ(sliding_steps, 10);  // steps 51..60 would pass 0.505: on the cone
  EXPECT_NEAR(contacts.ft[0], -cone, 1e-12);
  EXPECT_TRUE(contacts.flags[0] & contact_flag::kSliding);

  // Unloading: the slip reverses, the spring relaxes from the cone and sticks.
  scene::setVelocity(g, 1, 0.0, -v);
  PairSums sums = evaluate();
  EXPECT_FALSE(contacts.flags[0] & contact_flag::kSliding);
  EXPECT_EQ(sums.slip_onsets, 0);
  EXPECT_NEAR(contacts.ft[0], -cone + increment, 1e-12);
  for (int k = 0; k < 98; ++k) {
    sums = evaluate();
    onsets += sums.slip_onsets;
    EXPECT_FALSE(contacts.flags[0] & contact_flag::kSliding) << k;
  }
  // Loaded the other way to the opposite side of the cone: a second onset.
  for (int k = 0; k < 5; ++k) onsets += evaluate().slip_onsets;
  EXPECT_EQ(onsets, 2);
  EXPECT_NEAR(contacts.ft[0], cone, 1e-12);
}

TEST(SlidingContact, SeparationEndsTheContactAndItsHistory) {
  TouchingPair pair(0.999);
  Grains& g = pair.grains;
  const ContactStore& contacts = pair.contacts;
  const ContactLaw law(1000.0, 1000.0, 0.5, 0.0);
  scene::setVelocity(g, 1, 0.0, 0.01);
  for (int k = 0; k < 10; ++k) pair.evaluate(law, 1e-3);
  EXPECT_NE(contacts.ft[0], 0.0);
  g.state.sx[1] = 6.01 / pair.cell.h[0];  // now apart
  pair.evaluate(law, 1e-3);
  EXPECT_EQ(contacts.ft[0], 0.0);
  EXPECT_EQ(contacts.flags[0], 0);
  g.state.sx[1] = 5.999 / pair.cell.h[0];  // touching again: a new contact, no memory
  const PairSums sums = pair.evaluate(law, 1e-3);
  EXPECT_NEAR(contacts.ft[0], -1000.0 * 0.01 * 1e-3, 1e-15);
  EXPECT_EQ(sums.slip_onsets, 0);
}

TEST(SlidingContact, NewContactThatSlidesAtOnceIsAnOnset) {
  TouchingPair pair(0.9999);
  scene::setVelocity(pair.grains, 1, 0.0, 10.0);  // huge tangential speed: trial force far outside the cone
  const PairSums sums = pair.evaluate(ContactLaw(1000.0, 1000.0, 0.5, 0.0), 1e-3);
  EXPECT_EQ(sums.slip_onsets, 1);
  EXPECT_TRUE(pair.contacts.flags[0] & contact_flag::kSlipOnset);
}
