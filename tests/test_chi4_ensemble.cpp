// chi4 over an ensemble from the summaries' exact counts: <Q>, var Q
// (over samples, 1/n) and chi4 = <Nc> var Q, computed here by hand from the
// same counts; a summary counted for other windows is refused.
#include "grainlog/reanalysis/chi4_ensemble.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using namespace grainlog;
using namespace grainlog::reanalysis;

namespace {

// One sample: for every network the same Nc, and `slid` contacts slid per window.
log::OverlapSample sample(int64_t nc, const std::vector<int64_t>& slid) {
  log::OverlapSample o;
  for (int k = 0; k < log::kOverlapNetworks; ++k) {
    o.contacts[k] = nc;
    o.slid_by_tau_c[k] = slid.back();
    o.slid.insert(o.slid.end(), slid.begin(), slid.end());
  }
  return o;
}

// The row of chi4.csv for network `network` and window `window`, split at commas.
std::vector<std::string> row(const std::string& table, const std::string& network, const std::string& window) {
  std::istringstream in(table);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
    if (cells.size() > 1 && cells[0] == network && cells[1] == window) return cells;
  }
  return {};
}

}  // namespace

TEST(Chi4Ensemble, MomentsComeFromThePooledCounts) {
  const std::vector<double> windows = {1e-5, 2e-5};
  log::RunSummary a, b;
  a.source = "a";
  b.source = "b";
  a.overlaps = {sample(100, {10, 30}), sample(200, {20, 20})};
  b.overlaps = {sample(50, {0, 25})};
  Chi4Ensemble ensemble(windows);
  ensemble.add(a);
  ensemble.add(b);
  EXPECT_EQ(ensemble.samples(), 3u);
  // Window 2e-5: Q = 0.7, 0.9, 0.5; <Q> = 0.7; var = (0 + 0.04 + 0.04) / 3; <Nc> = 350 / 3.
  const double q_mean = 0.7, q_var = 0.08 / 3.0, nc_mean = 350.0 / 3.0;
  const std::vector<std::string> cells = row(ensemble.table(), "all", "2e-05");
  ASSERT_EQ(cells.size(), 7u) << ensemble.table();
  EXPECT_NEAR(std::stod(cells[2]), q_mean, 1e-6);
  EXPECT_NEAR(std::stod(cells[3]), q_var, 1e-6);
  EXPECT_NEAR(std::stod(cells[4]), nc_mean * q_var, 1e-4);
  EXPECT_EQ(cells[5], "3");
  EXPECT_NEAR(std::stod(cells[6]), nc_mean, 1e-3);
}

TEST(Chi4Ensemble, ASummaryOfOtherWindowsIsRefused) {
  log::RunSummary run;
  run.source = "three_windows";
  run.overlaps = {sample(100, {1, 2, 3})};
  Chi4Ensemble ensemble({1e-5, 2e-5});
  try {
    ensemble.add(run);
    FAIL() << "pooled counts of three windows as two";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("three_windows"), std::string::npos) << e.what();
  }
}
