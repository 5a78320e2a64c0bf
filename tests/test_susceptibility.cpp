// Q and chi4 on hand-made contact sets and slip-onset streams whose answers
// are known: independent sites give chi4 = Q(1 - Q); sites that all slide
// together give the largest chi4, Nc Q(1 - Q).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grainlog/reanalysis/reductions/susceptibility.h"

using namespace grainlog;
using namespace grainlog::reanalysis;

namespace {

// A snapshot at `step` with contacts 0..n-1 (keys k + 1), all touching;
// `sliding` ones flagged sliding; normal force 1 for even k, 3 for odd k.
log::StateRecord snapshotWith(int64_t step, size_t n, const std::vector<size_t>& sliding = {}) {
  log::StateRecord s;
  s.step = step;
  for (size_t k = 0; k < n; ++k) {
    s.contact_key.push_back(k + 1);
    s.contact_flags.push_back(1);
    s.contact_fn.push_back(k % 2 ? 3.0 : 1.0);
    s.contact_ft.push_back(0.0);
  }
  for (size_t k : sliding) s.contact_flags[k] |= 2;
  return s;
}

}  // namespace

TEST(Susceptibility, StuckContactsLeaveOutTheSlidingAndSplitByTheMeanForce) {
  log::StateRecord s = snapshotWith(100, 6, {1, 4});
  s.contact_flags[5] = 0;  // listed, not touching
  const StuckContacts c = stuckContacts(s);
  EXPECT_EQ(c.key, (std::vector<uint64_t>{1, 3, 4}));
  // mean fn over the 5 touching contacts: (1 + 3 + 1 + 3 + 1) / 5 = 1.8
  EXPECT_EQ(c.major, (std::vector<uint8_t>{0, 0, 1}));
  EXPECT_EQ(c.count(Network::kAll), 3u);
  EXPECT_EQ(c.count(Network::kMajor), 1u);
  EXPECT_EQ(c.count(Network::kMinor), 2u);
  s.contact_fn.clear();
  EXPECT_THROW(stuckContacts(s), std::invalid_argument);
}

// By |f| instead of fn: a contact with a small fn and a large ft can be
// major by |f| and minor by fn.
TEST(Susceptibility, TheNetworksSplitByTheForceSizeWhenAsked) {
  log::StateRecord s = snapshotWith(100, 4);  // fn = 1, 3, 1, 3
  s.contact_ft = {2.9, 0.0, 0.0, 0.0};        // |f| = 3.06, 3, 1, 3: mean 2.52
  const StuckContacts by_fn = stuckContacts(s);
  const StuckContacts by_size = stuckContacts(s, NetworkSplit::kForceSize);
  EXPECT_EQ(by_fn.major, (std::vector<uint8_t>{0, 1, 0, 1}));    // mean fn 2
  EXPECT_EQ(by_size.major, (std::vector<uint8_t>{1, 1, 0, 1}));  // mean |f| 2.52
  s.contact_ft.clear();
  EXPECT_NO_THROW(stuckContacts(s));
  EXPECT_THROW(stuckContacts(s, NetworkSplit::kForceSize), std::invalid_argument);
}

TEST(Susceptibility, QCountsContactsWithoutAnOnsetInTheWindow) {
  const StuckContacts c = stuckContacts(snapshotWith(100, 4));
  // Onsets: before the window (ignored), twice on key 2, on a contact that
  // was not stuck (key 9), on key 4 late.
  const std::vector<Onset> onsets = {{90, 1}, {100, 3}, {120, 2}, {150, 2}, {130, 9}, {400, 4}};
  const std::vector<int64_t> first = firstOnsets(c, onsets);
  EXPECT_EQ(first, (std::vector<int64_t>{kNeverSlid, 120, kNeverSlid, 400}));
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 110, Network::kAll), 1.0);
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 120, Network::kAll), 0.75);  // the window's end is inclusive
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 500, Network::kAll), 0.5);
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 500, Network::kMajor), 0.0);  // keys 2 and 4 (fn 3) both slid
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 500, Network::kMinor), 1.0);
}

TEST(Susceptibility, AnOpenedContactCountsAsSlidOnlyWhenAsked) {
  const StuckContacts c = stuckContacts(snapshotWith(100, 3));
  std::vector<int64_t> first = firstOnsets(c, {});
  log::StateRecord later = snapshotWith(200, 3);
  later.contact_flags[1] = 0;                          // key 2 opened
  later.contact_key.erase(later.contact_key.begin());  // key 1 left the list altogether
  later.contact_flags.erase(later.contact_flags.begin());
  later.contact_fn.erase(later.contact_fn.begin());
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 300, Network::kAll), 1.0) << "by default opening is not sliding";
  markOpenedAsSlid(c, later, first);
  EXPECT_EQ(first, (std::vector<int64_t>{200, 200, kNeverSlid}));
  EXPECT_DOUBLE_EQ(selfOverlap(c, first, 199, Network::kAll), 1.0);
  EXPECT_NEAR(selfOverlap(c, first, 200, Network::kAll), 1.0 / 3.0, 1e-15);
}

// Q and Nc of `samples` windows over `nc` stuck contacts; in each window
// the contacts slide with probability p, each on its own or all together.
static OverlapMoments sampledMoments(size_t nc, size_t samples, double p, bool together, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution slides(p);
  std::vector<double> q, n;
  for (size_t s = 0; s < samples; ++s) {
    const StuckContacts c = stuckContacts(snapshotWith(0, nc));
    std::vector<Onset> onsets;
    const bool all_slide = together && slides(rng);
    for (size_t k = 0; k < nc; ++k)
      if (together ? all_slide : slides(rng)) onsets.push_back({10, k + 1});
    q.push_back(selfOverlap(c, firstOnsets(c, onsets), 10, Network::kAll));
    n.push_back(static_cast<double>(c.count(Network::kAll)));
  }
  return overlapMoments(q, n);
}

TEST(Susceptibility, IndependentSitesGiveQTimesOneMinusQ) {
  const double p = 0.3;
  const OverlapMoments m = sampledMoments(40, 20000, p, false, 5);
  EXPECT_NEAR(m.q_mean, 1.0 - p, 0.01);
  EXPECT_DOUBLE_EQ(m.nc_mean, 40.0);
  // var(Q) = p(1-p)/Nc, so chi4 = p(1-p); its sampling error is ~1.4% here.
  EXPECT_NEAR(m.chi4, m.q_mean * (1.0 - m.q_mean), 0.05 * p * (1 - p));
}

TEST(Susceptibility, SitesThatSlideTogetherGiveTheLargestChi4) {
  const double p = 0.3;
  const size_t nc = 40;
  const OverlapMoments m = sampledMoments(nc, 20000, p, true, 6);
  // Q is 0 or 1: var = Q(1-Q), chi4 = Nc Q(1-Q), the bound for any set of Nc sites.
  EXPECT_NEAR(m.chi4, nc * m.q_mean * (1.0 - m.q_mean), 1e-9 * nc);
  EXPECT_NEAR(m.q_mean, 1.0 - p, 0.01);
}

TEST(Susceptibility, MomentsOfHandMadeSamples) {
  const OverlapMoments m = overlapMoments({1.0, 0.5, 0.75, 0.75}, {10, 20, 30, 40});
  EXPECT_DOUBLE_EQ(m.q_mean, 0.75);
  EXPECT_DOUBLE_EQ(m.q_var, (0.0625 + 0.0625) / 4);
  EXPECT_DOUBLE_EQ(m.nc_mean, 25.0);
  EXPECT_DOUBLE_EQ(m.chi4, 25.0 * 0.03125);
  EXPECT_EQ(m.samples, 4u);
  EXPECT_EQ(overlapMoments({}, {}).samples, 0u);
}
