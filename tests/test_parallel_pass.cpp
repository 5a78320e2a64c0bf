// A parallel pass's reductions are the bits of one thread summing the
// chunks in order, on any team and any shares; its shares' version tells
// what was planned for the shares when to plan again.
#include "grainlog/engine/runtime/parallel_pass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace grainlog;

namespace {

struct Sum {
  double value = 0.0;
  long items = 0;
  Sum& operator+=(const Sum& o) {
    value += o.value;
    items += o.items;
    return *this;
  }
};

// Terms of very different sizes, so that another order of the additions
// would give other bits.
std::vector<double> terms(size_t n) {
  std::vector<double> t(n);
  for (size_t k = 0; k < n; ++k) t[k] = std::ldexp(std::sin(0.37 * static_cast<double>(k)), static_cast<int>(k % 40));
  return t;
}

// The slow naive reference: chunks of kReductionChunk summed in order, the
// chunk sums added in order.
double chunkedByHand(const std::vector<double>& t) {
  double total = 0.0;
  for (size_t begin = 0; begin < t.size(); begin += kReductionChunk) {
    double chunk = 0.0;
    for (size_t k = begin; k < std::min(t.size(), begin + kReductionChunk); ++k) chunk += t[k];
    total += chunk;
  }
  return total;
}

Sum reduceOn(ParallelPass& pass, const std::vector<double>& t) {
  return pass.reduce<Sum>(t.size(), [&](size_t begin, size_t end) {
    Sum s;
    for (size_t k = begin; k < end; ++k) s.value += t[k];
    s.items = static_cast<long>(end - begin);
    return s;
  });
}

}  // namespace

TEST(ParallelPass, ReductionsAreTheSameBitsOnAnyTeamAndShares) {
  const std::vector<double> t = terms(20000);
  const double expected = chunkedByHand(t);
  double plain_sum = 0.0;
  for (double x : t) plain_sum += x;
  ASSERT_NE(std::memcmp(&plain_sum, &expected, sizeof(double)), 0) << "the terms do not tell two orders apart";
  for (int size : {1, 2, 3}) {
    ThreadTeam team(size);
    ParallelPass pass(team);
    const Sum even = reduceOn(pass, t);
    EXPECT_EQ(even.items, static_cast<long>(t.size()));
    EXPECT_EQ(std::memcmp(&even.value, &expected, sizeof(double)), 0) << size << " threads, even shares";
    if (size == 1) continue;
    std::vector<double> lopsided(static_cast<size_t>(size), 0.1 / (size - 1));
    lopsided[0] = 0.9;
    pass.fixShares(lopsided);
    const Sum moved = reduceOn(pass, t);
    EXPECT_EQ(std::memcmp(&moved.value, &expected, sizeof(double)), 0) << size << " threads, lopsided shares";
  }
}

TEST(ParallelPass, ForEachVisitsEveryItemOnce) {
  ThreadTeam team(3);
  ParallelPass pass(team);
  std::vector<int> visits(10000, 0);
  pass.forEach(visits.size(), [&](size_t i) { ++visits[i]; });
  for (size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i], 1) << "item " << i;
}

TEST(ParallelPass, TheSharesVersionChangesWhenTheSharesMove) {
  ThreadTeam team(2);
  ParallelPass pass(team);
  const uint64_t start = pass.sharesVersion();
  pass.fixShares({0.3, 0.7});
  EXPECT_NE(pass.sharesVersion(), start);
  EXPECT_NEAR(pass.split().share(0), 0.3, 1e-12);
  const uint64_t fixed = pass.sharesVersion();
  const std::vector<double> t = terms(20000);
  for (int k = 0; k < 2 * WorkSplit::kWindow; ++k) reduceOn(pass, t);  // fixed shares never move
  EXPECT_EQ(pass.sharesVersion(), fixed);
}

TEST(ParallelPass, AnEvenPassKeepsItsSharesEven) {
  ThreadTeam team(2);
  ParallelPass pass(team, true);
  const uint64_t start = pass.sharesVersion();
  const std::vector<double> t = terms(20000);
  for (int k = 0; k < 2 * WorkSplit::kWindow; ++k) reduceOn(pass, t);
  EXPECT_EQ(pass.sharesVersion(), start);
  EXPECT_NEAR(pass.split().share(0), 0.5, 1e-12);
}
