// chi4 over an ensemble from the summaries' exact counts: <Q>, var Q
// (over samples, 1/n) and chi4 = <Nc> var Q, pooled and by Delta, computed
// here by hand from the same counts; a summary counted for other windows is
// refused.
#include "grainlog/reanalysis/ensembles/chi4_ensemble.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace grainlog;
using namespace grainlog::reanalysis;

namespace {

constexpr int64_t kRunSteps = 10000;

// One sample at `delta`: for every network the same Nc, and `slid`
// contacts slid per window (the last also by tau_c; `to_end` by the end).
log::OverlapSample sample(int64_t nc, const std::vector<int64_t>& slid, double delta = 0.5, int64_t to_end = -1) {
  log::OverlapSample o;
  o.step = static_cast<int64_t>(std::llround((1.0 - delta) * kRunSteps));
  for (int k = 0; k < log::kOverlapNetworks; ++k) {
    o.contacts[k] = nc;
    o.slid_by_tau_c[k] = slid.back();
    o.slid.insert(o.slid.end(), slid.begin(), slid.end());
  }
  if (to_end >= 0) o.slid_to_end = {{to_end, to_end, to_end}};
  return o;
}

// A run whose tau grows linearly from 0 to tau_c = 2 over kRunSteps, so
// that a sample at step s has Delta = 1 - s / kRunSteps.
log::RunSummary run(const std::string& name, std::vector<log::OverlapSample> overlaps) {
  log::RunSummary r;
  r.source = name;
  r.overlap_tau_c = 2.0;
  for (int64_t s = 0; s <= kRunSteps; s += 1000) {
    MacroRow m;
    m.step = s;
    m.tau = 2.0 * static_cast<double>(s) / kRunSteps;
    r.macro.push_back(m);
  }
  r.overlaps = std::move(overlaps);
  return r;
}

// The rows of a CSV table, by column name.
std::vector<std::map<std::string, std::string>> rows(const std::string& table) {
  std::istringstream in(table);
  std::string line;
  std::vector<std::string> names;
  std::vector<std::map<std::string, std::string>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
    if (names.empty()) {
      names = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < names.size() && k < cells.size(); ++k) row[names[k]] = cells[k];
    out.push_back(row);
  }
  return out;
}

// The row whose columns `keys` have the values `values`.
std::map<std::string, std::string> find(const std::string& table, const std::map<std::string, std::string>& match) {
  for (const auto& r : rows(table)) {
    bool all = true;
    for (const auto& [k, v] : match) all = all && r.count(k) && r.at(k) == v;
    if (all) return r;
  }
  return {};
}

}  // namespace

TEST(Chi4Ensemble, MomentsComeFromThePooledCounts) {
  const std::vector<double> windows = {1e-5, 2e-5};
  Chi4Ensemble ensemble(windows, {0.5});
  ensemble.add(run("a", {sample(100, {10, 30}), sample(200, {20, 20})}));
  ensemble.add(run("b", {sample(50, {0, 25})}));
  EXPECT_EQ(ensemble.samples(), 3u);
  EXPECT_EQ(ensemble.logs(), 2u);
  // Window 2e-5: Q = 0.7, 0.9, 0.5; <Q> = 0.7; var = (0 + 0.04 + 0.04) / 3; <Nc> = 350 / 3.
  const double q_mean = 0.7, q_var = 0.08 / 3.0, nc_mean = 350.0 / 3.0;
  const auto cells = find(ensemble.table(), {{"network", "all"}, {"d_eps1", "2e-05"}});
  ASSERT_FALSE(cells.empty()) << ensemble.table();
  EXPECT_NEAR(std::stod(cells.at("Q_mean")), q_mean, 1e-6);
  EXPECT_NEAR(std::stod(cells.at("Q_var")), q_var, 1e-6);
  EXPECT_NEAR(std::stod(cells.at("chi4")), nc_mean * q_var, 1e-4);
  EXPECT_EQ(cells.at("n_samples"), "3");
  EXPECT_NEAR(std::stod(cells.at("nc_mean")), nc_mean, 1e-3);
}

TEST(Chi4Ensemble, ASummaryOfOtherWindowsIsRefused) {
  Chi4Ensemble ensemble({1e-5, 2e-5}, {0.5});
  try {
    ensemble.add(run("three_windows", {sample(100, {1, 2, 3})}));
    FAIL() << "pooled counts of three windows as two";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("three_windows"), std::string::npos) << e.what();
  }
}

// At each Delta every log gives the snapshot nearest to it within a factor
// 1.25; var Q is over those logs; the mean is over the Deltas that two logs
// or more serve. The drift of <Q> between Deltas, which the pooled
// variance holds, is not in it.
TEST(Chi4Ensemble, ByDeltaTakesEachLogsSnapshotNearestToEachDelta) {
  const std::vector<double> windows = {1e-5};
  Chi4Ensemble ensemble(windows, {0.5, 0.1, 0.02});
  // Delta 0.5: Q = 0.9, 0.8, 0.7 (a's 0.45 is farther than its 0.5);
  // Delta 0.1: Q = 0.3, 0.1 (c's 0.2 is beyond the factor 1.25);
  // Delta 0.02: a alone (0.021), left out of the mean.
  ensemble.add(
      run("a", {sample(100, {10}, 0.5), sample(100, {50}, 0.45), sample(100, {70}, 0.1), sample(100, {0}, 0.021)}));
  ensemble.add(run("b", {sample(100, {20}, 0.52), sample(100, {90}, 0.098)}));
  ensemble.add(run("c", {sample(100, {30}, 0.5), sample(100, {60}, 0.2)}));
  const std::string table = ensemble.byDeltaTable();
  const auto at_half = find(table, {{"network", "minor"}, {"delta", "0.5"}});
  ASSERT_FALSE(at_half.empty()) << table;
  EXPECT_EQ(at_half.at("n_samples"), "3");
  const double var_half = (0.01 + 0.0 + 0.01) / 3.0, var_tenth = 0.01;  // about 0.8 and 0.2
  EXPECT_NEAR(std::stod(at_half.at("Q_mean")), 0.8, 1e-9);
  EXPECT_NEAR(std::stod(at_half.at("chi4")), 100.0 * var_half, 1e-6);
  const auto at_tenth = find(table, {{"network", "minor"}, {"delta", "0.1"}});
  EXPECT_EQ(at_tenth.at("n_samples"), "2");
  EXPECT_NEAR(std::stod(at_tenth.at("chi4")), 100.0 * var_tenth, 1e-6);
  EXPECT_EQ(find(table, {{"network", "minor"}, {"delta", "0.02"}}).at("n_samples"), "1");
  const auto mean = find(table, {{"network", "minor"}, {"delta", "mean"}});
  EXPECT_NEAR(std::stod(mean.at("chi4")), 100.0 * (var_half + var_tenth) / 2.0, 1e-6);
  EXPECT_NEAR(std::stod(mean.at("Q_mean")), (0.8 + 0.2) / 2.0, 1e-9);
  // The pooled variance over all eight samples is far larger: it holds the drift.
  const auto pooled = find(ensemble.table(), {{"network", "minor"}, {"d_eps1", "1e-05"}});
  EXPECT_GT(std::stod(pooled.at("chi4")), 3.0 * std::stod(mean.at("chi4")));
}

// The fractions never slid to the end of the run come from the summaries'
// own counts, and are NaN, not a number, where a summary lacks them.
TEST(Chi4Ensemble, NeverSlidToTheEndIsCountedOrSaidMissing) {
  const std::vector<double> windows = {1e-6, 2e-6, 5e-6, 1e-5, 2e-5};
  Chi4Ensemble counted(windows, {0.5});
  counted.add(run("a", {sample(100, {1, 2, 4, 6, 8}, 0.5, 60)}));
  counted.add(run("b", {sample(100, {1, 3, 5, 9, 12}, 0.5, 80)}));
  const auto row = find(counted.summaryTable(), {{"network", "all"}});
  EXPECT_NEAR(std::stod(row.at("never_slid_to_end")), (0.4 + 0.2) / 2.0, 1e-9);
  EXPECT_NEAR(std::stod(row.at("never_slid_to_end_by_delta")), (0.4 + 0.2) / 2.0, 1e-9);
  EXPECT_NEAR(std::stod(row.at("never_slid_by_tau_c")), (0.92 + 0.88) / 2.0, 1e-9);

  Chi4Ensemble uncounted(windows, {0.5});
  uncounted.add(run("a", {sample(100, {1, 2, 4, 6, 8}, 0.5)}));
  uncounted.add(run("b", {sample(100, {1, 3, 5, 9, 12}, 0.5)}));
  const auto missing = find(uncounted.summaryTable(), {{"network", "all"}});
  EXPECT_EQ(missing.at("never_slid_to_end"), "nan");
  EXPECT_EQ(missing.at("never_slid_to_end_by_delta"), "nan");
  EXPECT_EQ(missing.at("n_logs_to_end"), "0");

  // Summaries of both formats: the count to the end over the logs that hold it.
  Chi4Ensemble mixed(windows, {0.5});
  mixed.add(run("a", {sample(100, {1, 2, 4, 6, 8}, 0.5, 60)}));
  mixed.add(run("b", {sample(100, {1, 3, 5, 9, 12}, 0.5)}));
  const auto some = find(mixed.summaryTable(), {{"network", "all"}});
  EXPECT_NEAR(std::stod(some.at("never_slid_to_end")), 0.4, 1e-9);
  EXPECT_EQ(some.at("n_logs_to_end"), "1");
  EXPECT_EQ(some.at("n_logs"), "2");
}

// The errors are bootstrap standard deviations over the logs: zero for
// identical logs, positive for different ones, the same for the same seed.
TEST(Chi4Ensemble, ErrorsComeFromResamplingTheLogs) {
  const std::vector<double> windows = {1e-6, 2e-6, 5e-6, 1e-5, 2e-5};
  auto ensemble = [&](bool differ) {
    Chi4Ensemble e(windows, {0.5});
    for (int k = 0; k < 6; ++k) {
      const int64_t extra = differ ? k : 0;
      e.add(run("log" + std::to_string(k), {sample(400, {1, 2 + extra, 4, 6, 8 + extra}, 0.5, 100 + 10 * extra)}));
    }
    return e;
  };
  const auto same = find(ensemble(false).summaryTable(50, 7), {{"network", "all"}});
  EXPECT_EQ(std::stod(same.at("never_slid_to_end_err")), 0.0);
  const std::string differ_table = ensemble(true).summaryTable(50, 7);
  const auto differ = find(differ_table, {{"network", "all"}});
  EXPECT_GT(std::stod(differ.at("never_slid_to_end_err")), 0.0);
  EXPECT_GT(std::stod(differ.at("never_slid_by_tau_c_err")), 0.0);
  EXPECT_EQ(differ.at("n_logs"), "6");
  EXPECT_EQ(differ.at("resamples"), "50");
  EXPECT_EQ(ensemble(true).summaryTable(50, 7), differ_table);
  EXPECT_GT(std::stod(differ.at("beta_by_delta_err")), 0.0);

  // Of two logs, the by-Delta chi4 (a variance over the samples) has no
  // resampling error: every draw that has a variance is the pair itself.
  Chi4Ensemble pair(windows, {0.5});
  for (int k = 0; k < 2; ++k)
    pair.add(run("log" + std::to_string(k),
                 {sample(400, {1 + k, 2 + 3 * k, 4 + 6 * k, 6 + 9 * k, 8 + 12 * k}, 0.5, 100 + 10 * k)}));
  const auto two = find(pair.summaryTable(50, 7), {{"network", "all"}});
  EXPECT_NE(two.at("beta_by_delta"), "nan");
  EXPECT_EQ(two.at("beta_by_delta_err"), "nan");
  EXPECT_GT(std::stod(two.at("never_slid_to_end_err")), 0.0) << "a mean over the logs keeps its error";
}

TEST(Chi4Ensemble, ADeltaOutsideTheQuasiStaticRangeIsRefused) {
  EXPECT_THROW(Chi4Ensemble({1e-5}, {0.0}), std::invalid_argument);
  EXPECT_THROW(Chi4Ensemble({1e-5}, {1.5}), std::invalid_argument);
}
