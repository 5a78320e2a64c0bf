// The cell-list neighbour search against the brute-force oracle, and the
// rebuild rule against contacts it could miss.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "builders.h"
#include "grainlog/engine/physics/neighbor_list.h"

using namespace grainlog;

TEST(NeighborList, CellListFindsExactlyTheBruteForcePairs) {
  for (uint64_t seed : {1, 2, 3}) {
    PeriodicCell cell;
    Grains g = scene::randomGas(400, 0.5, 0.0, seed, cell);
    cell.h[1] *= 1.3;  // rectangular
    for (double skin : {0.03, 0.1, 0.5}) {
      ContactStore contacts;
      NeighborList list(skin);
      list.build(g, cell, contacts);
      EXPECT_EQ(contacts.key, bruteForcePairKeys(g, cell, skin)) << "seed " << seed << " skin " << skin;
      EXPECT_TRUE(std::is_sorted(contacts.key.begin(), contacts.key.end()));
    }
  }
}

TEST(NeighborList, SmallCellFallsBackToAllPairs) {
  PeriodicCell cell;
  Grains g = scene::randomGas(12, 0.4, 0.0, 9, cell);  // too few bins for a 3x3 stencil
  ContactStore contacts;
  NeighborList list(0.1);
  ASSERT_TRUE(list.checkCellSize(g, cell).empty());
  list.build(g, cell, contacts);
  EXPECT_EQ(contacts.key, bruteForcePairKeys(g, cell, 0.1));
}

TEST(NeighborList, RefusesCellSmallerThanTwiceTheReach) {
  PeriodicCell cell = scene::strainControlledCell(2.0, 5.0);
  Grains g = scene::grainsAt({0.5, 0.5}, {{{0.5, 1.0}}, {{1.5, 3.0}}}, cell);
  NeighborList list(0.1);
  const std::string problem = list.checkCellSize(g, cell);
  EXPECT_NE(problem.find("h_x = 2"), std::string::npos) << problem;
}

TEST(NeighborList, NoContactIsMissedWhileGrainsMoveAndCellShrinks) {
  PeriodicCell cell;
  Grains g = scene::randomGas(150, 0.5, 0.2, 11, cell);
  cell = scene::strainControlledCell(cell.h[0], cell.h[1], -0.02, -0.035);  // fast compression
  Simulation sim(std::move(g), cell, ContactLaw(1000.0, 1000.0, 0.5, 0.3), scene::settingsWith(3e-4, 1, 0.05));
  ASSERT_TRUE(sim.initialize().ok());
  long checked = 0;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(sim.step().ok());
    if (k % 4) continue;
    // Every touching pair (skin 0) must be listed.
    const auto touching = bruteForcePairKeys(sim.grains(), sim.cell(), 0.0);
    const auto& listed = sim.contacts().key;
    for (uint64_t key : touching) ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), key)) << "step " << k;
    checked += static_cast<long>(touching.size());
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(sim.neighbors().buildCount(), 5);
}

TEST(NeighborList, HistoryIsCarriedByKeyAcrossRebuilds) {
  PeriodicCell cell = scene::strainControlledCell(10.0, 10.0);
  Grains g = scene::grainsAt({0.5, 0.5, 0.5}, {{{2.0, 2.0}}, {{2.999, 2.0}}, {{7.0, 7.0}}}, cell);
  ContactStore contacts;
  NeighborList list(0.1);
  list.build(g, cell, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  contacts.ft[0] = 0.123;
  contacts.flags[0] = contact_flag::kTouching | contact_flag::kSliding;
  g.state.sx[2] = 3.5 / 10.0;  // grain 2 comes near grain 1: a new pair appears before the old one
  g.state.sy[2] = 2.0 / 10.0;
  list.build(g, cell, contacts);
  ASSERT_EQ(contacts.size(), 2u);
  const size_t old_pair = contacts.key[0] == contactKey(0, 1) ? 0 : 1;
  EXPECT_EQ(contacts.ft[old_pair], 0.123);
  EXPECT_EQ(contacts.flags[old_pair], contact_flag::kTouching | contact_flag::kSliding);
  EXPECT_EQ(contacts.ft[1 - old_pair], 0.0);
}
