// Rattler removal and the backbone coordination number on hand-made networks.
#include <gtest/gtest.h>

#include "grainlog/vocabulary/rattlers.h"

using grainlog::Backbone;
using grainlog::findBackbone;

TEST(Rattlers, RingWithTwoContactsEachHasNoRattlerWithFriction) {
  const Backbone b = findBackbone(4, {0, 1, 2, 3}, {1, 2, 3, 0}, 2);
  EXPECT_EQ(b.rattler_count, 0);
  EXPECT_DOUBLE_EQ(b.z_star, 2.0 * 4 / 4);
  EXPECT_DOUBLE_EQ(b.rattler_fraction, 0.0);
}

TEST(Rattlers, FrictionlessNeedsThreeContacts) {
  const Backbone b = findBackbone(4, {0, 1, 2, 3}, {1, 2, 3, 0}, 3);
  EXPECT_EQ(b.rattler_count, 4);
  EXPECT_DOUBLE_EQ(b.z_star, 0.0);
  EXPECT_DOUBLE_EQ(b.rattler_fraction, 1.0);
}

TEST(Rattlers, DanglingGrainIsRemovedAndItsContactNotCounted) {
  // Ring 0-1-2-3 plus grain 4 touching only 0, plus a free grain 5.
  const Backbone b = findBackbone(6, {0, 1, 2, 3, 0}, {1, 2, 3, 0, 4}, 2);
  EXPECT_EQ(b.rattler_count, 2);
  EXPECT_TRUE(b.rattler[4]);
  EXPECT_TRUE(b.rattler[5]);
  EXPECT_EQ(b.backbone_contacts, 4);
  EXPECT_DOUBLE_EQ(b.z_star, 2.0 * 4 / (6 * (1.0 - 2.0 / 6)));
}

TEST(Rattlers, RemovalIsIterated) {
  // A chain 0-1-2-3: the ends go first, then their neighbours.
  const Backbone b = findBackbone(4, {0, 1, 2}, {1, 2, 3}, 2);
  EXPECT_EQ(b.rattler_count, 4);
  EXPECT_EQ(b.backbone_contacts, 0);
}

TEST(Rattlers, TriangleWithTailKeepsTriangle) {
  // Triangle 0-1-2 (two contacts each) with a chain 2-3-4 hanging off.
  const Backbone b = findBackbone(5, {0, 1, 2, 2, 3}, {1, 2, 0, 3, 4}, 2);
  EXPECT_EQ(b.rattler_count, 2);
  EXPECT_FALSE(b.rattler[2]);
  EXPECT_TRUE(b.rattler[3]);
  EXPECT_DOUBLE_EQ(b.z_star, 2.0);
}
