// grainlog-reanalyze multiscale as a user drives it, on a short biaxial test
// of 200 grains: the table's layout, the windows it picks, the identity of
// the whole-cell strain, determinism, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "fixture_logs.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/run_summary.h"
#include "program_runner.h"

namespace fs = std::filesystem;
using grainlog::testing::readFile;
using grainlog::testing::Result;

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

// Rows of a CSV as column name -> text.
std::vector<std::map<std::string, std::string>> readTable(const std::string& text) {
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = splitCsv(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitCsv(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// On the fixture set `fields` (tests/fixtures/make_logs.sh), made once per
// ctest run (by the Release engine where the suite is the sanitizers': these
// tests check the analysis programs, which run here under them): one
// biaxial test of 200 grains, T = 100 sqrt(200) = 1414 steps, step
// snapshots every T and strain snapshots every 2e-4 (`run`), the same test
// of a packing of another seed for the ensemble commands, which refuse one
// run twice (`run2`), the same packing loaded faster by other numerics
// (`faster`), and one of 100 grains (`small`).
class Multiscale : public grainlog::testing::ScratchDirectory {
 protected:
  void SetUp() override {
    ScratchDirectory::SetUp();
    ASSERT_TRUE(grainlog::testing::fixtureSetIsWhole("fields"));
  }

  Result multiscale(const std::string& args) const {
    return runProgram(GRAINLOG_REANALYZE, "multiscale " + (log_dir_ / "run").string() + " " + args);
  }
  static std::string logDir() { return (log_dir_ / "run").string(); }
  static std::string secondLogDir() { return (log_dir_ / "run2").string(); }

  inline static const fs::path log_dir_ = grainlog::testing::fixtureSet("fields");
};

}  // namespace

TEST_F(Multiscale, WritesTheLongTableWithEveryCurveBesideItsNull) {
  const Result r = multiscale("--field stress-rate --states delta:0.3,0.1 --windows 1T,2T --tau-c 2.4 --out " +
                              out("curves.csv") + " --crossover " + out("crossover.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = readFile(out("curves.csv"));
  EXPECT_EQ(firstLine(text),
            "field,state_step,delta,tau,eps1,window_requested,window_used,step_from,step_to,W,L,n_boxes,q,moment,"
            "moment_normalized");
  const auto rows = readTable(text);
  std::map<std::string, int> per_field;
  for (const auto& row : rows) {
    ++per_field[row.at("field")];
    const long used = std::stol(row.at("window_used"));
    EXPECT_EQ(used, std::stol(row.at("step_to")) - std::stol(row.at("step_from")));
    EXPECT_EQ(row.at("state_step"), row.at("step_from"));
    const long requested = row.at("window_requested") == "1T" ? 1414 : 2828;
    EXPECT_LE(std::labs(used - requested), 1414 / 2 + 1) << "the nearest bracketing snapshot";
    EXPECT_GT(std::stod(row.at("moment")), 0.0);
    EXPECT_NEAR(std::stod(row.at("delta")), (2.4 - std::stod(row.at("tau"))) / 2.4, 1e-6);
  }
  EXPECT_GT(per_field["stress-rate"], 2 * 2 * 2 * 3) << "states x windows x q x at least 3 scales";
  EXPECT_EQ(per_field["stress-rate"], per_field["stress-rate-null"]);
  // The first scale normalises each curve; the last is the whole cell.
  EXPECT_EQ(rows.front().at("moment_normalized"), "1");
  const auto& whole = rows[per_field["stress-rate"] / 4 - 1];
  EXPECT_EQ(whole.at("n_boxes"), "1");

  // Each curve's whole cell (the cell's size moves with the state).
  std::map<std::string, double> whole_cell_L;
  const auto curve = [](const std::map<std::string, std::string>& row) {
    return row.at("field") + "/" + row.at("state_step") + "/" + row.at("window_used");
  };
  for (const auto& row : rows)
    if (row.at("n_boxes") == "1") whole_cell_L[curve(row)] = std::stod(row.at("L"));

  const std::string crossover = readFile(out("crossover.csv"));
  EXPECT_EQ(firstLine(crossover), "field,state_step,delta,window_used,q,l_star,l_star_err,l_star_bound");
  const auto fits = readTable(crossover);
  EXPECT_EQ(fits.size(), 2u * 2 * 2 * 2) << "states x windows x q x (data, null)";
  for (const auto& f : fits) {
    const double l = std::stod(f.at("l_star"));
    EXPECT_GE(l, 0.9);
    ASSERT_EQ(whole_cell_L.count(curve(f)), 1u) << curve(f);
    EXPECT_LE(l, whole_cell_L.at(curve(f)) + 1e-6) << "within its own curve's scales";
    EXPECT_GE(std::stod(f.at("l_star_err")), 0.0);
    const std::string bound = f.at("l_star_bound");
    EXPECT_TRUE(bound == "value" || bound == "lower" || bound == "upper") << bound;
    if (bound == "lower") {
      EXPECT_GT(l, 0.4 * whole_cell_L.at(curve(f))) << "a lower bound is the last rung below the cell";
    }
  }
}

TEST_F(Multiscale, WholeCellStrainIsTheCellsStrainOverTheWindowUsed) {
  const Result r =
      multiscale("--field strain --states delta:0.2 --windows 1p,4e-4 --q 1 --tau-c 2.4 --out " + out("strain.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const grainlog::log::RunLogReader reader(logDir());
  std::map<int64_t, grainlog::log::SnapshotEntry> by_step;
  for (const auto& s : reader.snapshots()) by_step[s.step] = s;
  int whole_cell_rows = 0;
  for (const auto& row : readTable(readFile(out("strain.csv")))) {
    if (row.at("n_boxes") != "1" || row.at("field") != "strain") continue;
    ++whole_cell_rows;
    const auto from = reader.readSnapshot(by_step.at(std::stol(row.at("step_from"))));
    const auto to = reader.readSnapshot(by_step.at(std::stol(row.at("step_to"))));
    const double d_eps_xx = to.cell.h[0] / from.cell.h[0] - 1, d_eps_yy = to.cell.h[1] / from.cell.h[1] - 1;
    EXPECT_NEAR(std::stod(row.at("moment")), std::fabs(d_eps_yy - d_eps_xx), 1e-8 * std::fabs(d_eps_yy));
    const double used = (from.cell.h[1] - to.cell.h[1]) / from.reference_h_y0;
    EXPECT_NEAR(std::stod(row.at("window_used")), used, 1e-12);
  }
  EXPECT_EQ(whole_cell_rows, 2);
}

TEST_F(Multiscale, AWindowBetweenSnapshotsUsesTheNearestBracketingOne) {
  // Step snapshots every 1414 steps (plus strain ones): ask for windows that
  // fall between them.
  const grainlog::log::RunLogReader reader(logDir());
  const Result r =
      multiscale("--field stress-rate --states step:50000 --windows 300,1000,2000 --q 1 --out " + out("w.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<int64_t> steps;
  for (const auto& s : reader.snapshots()) steps.push_back(s.step);
  std::map<std::string, long> used;
  long from = 0;
  for (const auto& row : readTable(readFile(out("w.csv")))) {
    used[row.at("window_requested")] = std::stol(row.at("window_used"));
    from = std::stol(row.at("step_from"));
  }
  EXPECT_LE(from, 50000);
  for (const auto& [text, size] : used) {
    const long target = from + std::stol(text);
    // The two snapshots after `from` that bracket the target; the nearer one is used.
    auto after = std::lower_bound(steps.begin(), steps.end(), target);
    ASSERT_NE(after, steps.end());
    long best = *after - from;
    if (after != steps.begin() && *(after - 1) > from && target - *(after - 1) < *after - target)
      best = *(after - 1) - from;
    EXPECT_EQ(size, best) << "window " << text;
  }
}

TEST_F(Multiscale, SameInputGivesTheSameTableAndTheNullFollowsItsSeed) {
  const std::string args = "--field strain --states delta:0.2 --windows 2e-4 --tau-c 2.4 ";
  ASSERT_EQ(multiscale(args + "--out " + out("a.csv")).exit_code, 0);
  ASSERT_EQ(multiscale(args + "--out " + out("b.csv")).exit_code, 0);
  ASSERT_EQ(multiscale(args + "--null-seed 7 --out " + out("c.csv")).exit_code, 0);
  EXPECT_EQ(readFile(out("a.csv")), readFile(out("b.csv")));
  EXPECT_NE(readFile(out("a.csv")), readFile(out("c.csv")));
}

TEST_F(Multiscale, BadInputNamesTheFieldAndTheValue) {
  const std::pair<const char*, const char*> cases[] = {
      {"--field pressure --states delta:0.1 --windows 1T", "--field 'pressure'"},
      {"--field stress-rate --states tau:0.1 --windows 1T", "unknown kind 'tau'"},
      {"--field stress-rate --states delta:1.5 --windows 1T --tau-c 2", "delta '1.5'"},
      {"--field stress-rate --states delta:0.1 --windows 2x --tau-c 2", "'2x' is not a number"},
      {"--field strain --states delta:0.1 --windows -1e-5 --tau-c 2", "'-1e-5' must be positive"},
      {"--field strain --states delta:0.1 --windows 1e-5 --q 0 --tau-c 2", "--q '0'"},
      {"--field strain --states eps1:0.5 --windows 1e-5", "never reaches eps1"},
      {"--field strain --states delta:0.1 --windows 1e-5 --box-ratio 1", "--box-ratio"},
      {"--field strain --states delta:0.1 --windows 1e-5 --smallest-box 1e-9 --tau-c 2", "--smallest-box 1e-09"},
      {"--field strain --states delta:0.1 --windows 1e-5 --q 1e6 --tau-c 2", "--q '1e6'"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c 0", "--tau-c 0"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c -2", "--tau-c -2"},
      {"--field strain --states step:99999999999999999999 --windows 1e-5", "step '99999999999999999999'"},
      {"--field strain --states step:1.5 --windows 1e-5", "step '1.5'"},
      // Settings that would give numbers with no meaning, each refused.
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c nan", "--tau-c nan"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c inf", "--tau-c inf"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c 1e-300",
       "--tau-c 1e-300: no sample of the biaxial test lies between its start and it"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c 2 --smallest-box 1e9",
       "--smallest-box 1e+09 Dmax leaves fewer than two boxes across the cell"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c 2 --box-ratio inf", "--box-ratio inf"},
      {"--field strain --states delta:0.1 --windows 1e-5 --quasi-static-I -1", "--quasi-static-I -1"},
      {"--field strain --states delta:0.1 --windows 1e-5 --quasi-static-I 0", "--quasi-static-I 0"},
      {"--field strain --states delta:0.1 --windows 1e-5 --quasi-static-I nan", "--quasi-static-I nan"},
      {"--field strain --states delta:0.1,0.1 --windows 1e-5 --tau-c 2", "'0.1' is given twice"},
      {"--field strain --states delta:0.1 --windows 1e-5 --tau-c 2 --null-seed -1", "--null-seed -1"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = multiscale(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  // summarize checks the same settings before it writes anything.
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--tau-c 1e-300", "no sample of the biaxial test lies between its start and it"},
           {"--deltas 0.1,0.1", "'0.1' is given twice"},
           {"--quasi-static-I 0", "--quasi-static-I 0"}}) {
    const Result r = runProgram(GRAINLOG_REANALYZE, "summarize " + logDir() + " " + args + " --out " + out("s.h5"));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out("s.h5"))) << args;
  }
  const Result missing =
      runProgram(GRAINLOG_REANALYZE, "multiscale " + out("nothing") + " --field strain --states step:0 --windows 1e-5");
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  const Result fine_map = runProgram(GRAINLOG_REANALYZE, "map " + logDir() +
                                                             " --field strain --state delta:0.1 "
                                                             "--window 1p --W 1e-6 --tau-c 2.4 --out " +
                                                             out("m.png"));
  EXPECT_EQ(fine_map.exit_code, 2) << fine_map.output;
  EXPECT_NE(fine_map.output.find("--W 1e-06"), std::string::npos) << fine_map.output;
  const Result too_long = multiscale("--field stress-rate --states delta:0.1 --windows 1000T --tau-c 2.4");
  EXPECT_EQ(too_long.exit_code, 2) << too_long.output;
  EXPECT_NE(too_long.output.find("1000T"), std::string::npos) << too_long.output;
}

// A window that ends after the log is reported and skipped; the others are
// written and the command succeeds, as figures does.
TEST_F(Multiscale, AWindowPastTheLogsEndIsSkippedNotAFailure) {
  const Result r =
      multiscale("--field stress-rate --states delta:0.01 --windows 1T,30T --q 1 --tau-c 2.4 --out " + out("late.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("skipped stress-rate window 30T"), std::string::npos) << r.output;
  const auto rows = readTable(readFile(out("late.csv")));
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) EXPECT_EQ(row.at("window_requested"), "1T");
}

TEST_F(Multiscale, FluctuationFieldVanishesOverTheWholeCell) {
  const Result r = multiscale(
      "--field stress-rate --states delta:0.2 --windows 1T --q 1 --tau-c 2.4 --fluctuations "
      "--out " +
      out("f.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int rows = 0;
  for (const auto& row : readTable(readFile(out("f.csv")))) {
    EXPECT_EQ(row.at("field").rfind("stress-rate-fluctuation", 0), 0u) << row.at("field");
    if (row.at("n_boxes") == "1")
      EXPECT_EQ(row.at("moment"), "0");
    else
      EXPECT_GT(std::stod(row.at("moment")), 0.0);
    ++rows;
  }
  EXPECT_GT(rows, 6);
}

TEST_F(Multiscale, MapAndFiguresDrawFromTheLog) {
  const Result map = runProgram(GRAINLOG_REANALYZE, "map " + logDir() +
                                                        " --field strain --state delta:0.2 --window 2e-4 --W 2"
                                                        " --tau-c 2.4 --out " +
                                                        out("map.png"));
  ASSERT_EQ(map.exit_code, 0) << map.output;
  EXPECT_GT(fs::file_size(out("map.png")), 1000u);
  const std::string table = readFile(out("map.png.csv"));
  EXPECT_NE(table.find("ix,iy,x0,y0,width,height,value"), std::string::npos);

  const Result figures = runProgram(GRAINLOG_REANALYZE, "figures " + logDir() +
                                                            " --tau-c 2.4 --deltas 0.3,0.1"
                                                            " --stress-windows 1T,2T --strain-windows 1p,4p --out " +
                                                            out("figures"));
  ASSERT_EQ(figures.exit_code, 0) << figures.output;
  for (const char* name : {"fig3_tessellation.png", "fig4_stress_rate.png", "fig5_strain.png",
                           "fig4_stress_rate_states.csv", "fig5_strain_windows_crossover.csv", "fig3_voronoi.csv"})
    EXPECT_TRUE(fs::exists(fs::path(out("figures")) / name)) << name;
  const auto states = readTable(readFile(fs::path(out("figures")) / "fig4_stress_rate_states.csv"));
  std::set<std::string> steps;
  for (const auto& row : states) steps.insert(row.at("state_step"));
  EXPECT_EQ(steps.size(), 2u);

  const Result bad = runProgram(GRAINLOG_REANALYZE, "map " + logDir() +
                                                        " --field strain --state delta:0.2,0.1 --window 2e-4 --W 2"
                                                        " --tau-c 2.4 --out " +
                                                        out("x.png"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("give one state"), std::string::npos) << bad.output;
}

// chi4 reads the slip onsets and the initial snapshots: Q starts near 1 and
// never grows with the window, chi4 >= 0, all three networks, the figure.
TEST_F(Multiscale, Chi4TableAndFigureFromTheEventStream) {
  const Result r =
      runProgram(GRAINLOG_REANALYZE, "chi4 " + logDir() + " " + secondLogDir() +
                                         " --windows 1e-6,1e-5,1e-4,4e-4 --init-spacing 2e-4 --out " + out("chi4"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = readFile(dir_ / "chi4" / "chi4.csv");
  EXPECT_EQ(firstLine(table), "network,d_eps1,Q_mean,Q_var,chi4,n_samples,nc_mean");
  const auto rows = readTable(table);
  ASSERT_EQ(rows.size(), 12u);
  std::map<std::string, double> previous;
  for (const auto& row : rows) {
    const double q = std::stod(row.at("Q_mean"));
    EXPECT_GE(q, 0.0);
    EXPECT_LE(q, 1.0);
    if (previous.count(row.at("network"))) {
      EXPECT_LE(q, previous[row.at("network")]) << "Q grew with the window";
    }
    previous[row.at("network")] = q;
    EXPECT_GE(std::stod(row.at("chi4")), 0.0);
    EXPECT_GT(std::stod(row.at("nc_mean")), 100.0);
    EXPECT_GE(std::stoi(row.at("n_samples")), 2) << "each of the two logs gives its samples";
  }
  EXPECT_LT(previous["all"], 1.0) << "no contact slid in the largest window";
  EXPECT_NE(readFile(dir_ / "chi4" / "chi4_summary.csv").find("major,"), std::string::npos);
  for (const auto& row : readTable(readFile(dir_ / "chi4" / "chi4_summary.csv"))) {
    const std::string bound = row.at("d_eps_p_bound");
    EXPECT_TRUE(bound == "value" || bound == "lower" || bound == "upper" || bound == "nan") << bound;
  }
  EXPECT_GT(fs::file_size(dir_ / "chi4" / "fig6_chi4.png"), 1000u);

  // chi4 of the same logs with other readings of the count, into DIR/NAME.
  auto variant = [&](const std::string& args, const char* name) {
    const Result r = runProgram(GRAINLOG_REANALYZE, "chi4 " + logDir() + " " + secondLogDir() +
                                                        " --windows 1e-6,1e-5,1e-4,4e-4 --init-spacing 2e-4 " + args +
                                                        " --out " + out(name));
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    return r.exit_code == 0;
  };
  // The alternative rule for contacts that open: never more contacts kept.
  ASSERT_TRUE(variant("--opened slid", "chi4_slid"));
  const auto slid_rows = readTable(readFile(dir_ / "chi4_slid" / "chi4.csv"));
  ASSERT_EQ(slid_rows.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k)
    EXPECT_LE(std::stod(slid_rows[k].at("Q_mean")), std::stod(rows[k].at("Q_mean")) + 1e-12);

  // The count carried to the end of the run never finds fewer slid
  // contacts than the count to tau_c; a split by |f| keeps every contact.
  ASSERT_TRUE(variant("--count-to end", "chi4_to_end"));
  ASSERT_TRUE(variant("--networks force", "chi4_by_size"));
  const auto summary_rows = readTable(readFile(dir_ / "chi4" / "chi4_summary.csv"));
  const auto to_end_rows = readTable(readFile(dir_ / "chi4_to_end" / "chi4_summary.csv"));
  ASSERT_EQ(to_end_rows.size(), summary_rows.size());
  for (size_t k = 0; k < summary_rows.size(); ++k)
    EXPECT_LE(std::stod(to_end_rows[k].at("never_slid_by_tau_c")),
              std::stod(summary_rows[k].at("never_slid_by_tau_c")) + 1e-12)
        << summary_rows[k].at("network");
  const auto by_size_rows = readTable(readFile(dir_ / "chi4_by_size" / "chi4.csv"));
  ASSERT_EQ(by_size_rows.size(), rows.size());
  EXPECT_EQ(by_size_rows[0].at("network"), "all");
  EXPECT_EQ(by_size_rows[0].at("nc_mean"), rows[0].at("nc_mean"));  // the whole network is the same contacts

  for (const char* bad : {"--opened maybe", "--windows 1e-5,1e-6", "--windows 0", "--init-spacing -1",
                          "--count-to later", "--networks size"}) {
    const Result b =
        runProgram(GRAINLOG_REANALYZE, "chi4 " + logDir() + " --out " + out("bad") + " " + std::string(bad));
    EXPECT_EQ(b.exit_code, 2) << bad << "\n" << b.output;
  }
}

// Logs of two sizes are never pooled: each size gets its own folder, with
// what the size alone gives.
TEST_F(Multiscale, Chi4KeepsEachSizeApart) {
  const std::string small_log = (log_dir_ / "small").string();  // 100 grains, loaded as `run`
  const std::string windows = " --windows 1e-5,1e-4,4e-4 --init-spacing 2e-4 ";
  const Result both =
      runProgram(GRAINLOG_REANALYZE, "chi4 " + logDir() + " " + small_log + windows + "--out " + out("sizes"));
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_FALSE(fs::exists(dir_ / "sizes" / "chi4.csv")) << "two sizes pooled into one table";
  const Result alone = runProgram(GRAINLOG_REANALYZE, "chi4 " + logDir() + windows + "--out " + out("alone"));
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  EXPECT_EQ(readFile(dir_ / "sizes" / "grains_200" / "chi4.csv"), readFile(dir_ / "alone" / "chi4.csv"));
  const auto small = readTable(readFile(dir_ / "sizes" / "grains_100" / "chi4.csv"));
  const auto large = readTable(readFile(dir_ / "sizes" / "grains_200" / "chi4.csv"));
  ASSERT_EQ(small.size(), 9u);
  ASSERT_EQ(large.size(), small.size());
  for (size_t k = 0; k < small.size(); ++k)
    EXPECT_LT(std::stod(small[k].at("nc_mean")), 0.7 * std::stod(large[k].at("nc_mean"))) << "half the grains";
  EXPECT_GT(fs::file_size(dir_ / "sizes" / "grains_100" / "fig6_chi4.png"), 1000u);
}

// collapse on one size: d is held at 1, the rest fitted; tables and plot.
TEST_F(Multiscale, CollapseFitsTheEnsembleAndWritesItsTables) {
  const Result r = runProgram(GRAINLOG_REANALYZE, "collapse " + logDir() + " " + secondLogDir() +
                                                      " --deltas 0.3,0.1,0.05,0.02 --strain-windows 2p,4p "
                                                      "--tau-c 2.4 --bootstrap 10 --out " +
                                                      out("collapse"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto points = readTable(readFile(dir_ / "collapse" / "collapse_points.csv"));
  ASSERT_EQ(points.size(), 2u * (4 + 4 + 2)) << "two logs x (4 stress + 4 strain + 2 window) curves";
  for (const auto& p : points) {
    EXPECT_GT(std::stod(p.at("l_star")), 0.0);
    EXPECT_LE(std::stod(p.at("l_star")), std::stod(p.at("L")) * 1.0001) << "l* beyond the cell";
    EXPECT_EQ(p.at("grains"), "200");
    EXPECT_TRUE(p.at("l_star_bound") == "value" || p.at("l_star_bound") == "lower" || p.at("l_star_bound") == "upper");
  }
  const std::string fits = readFile(dir_ / "collapse" / "collapse_fit.csv");
  EXPECT_EQ(firstLine(fits), "fit,parameter,value,error,n_logs,n_sizes,resamples,n_bounds");
  for (const char* row :
       {"stress_rate,nu,", "stress_rate,d_fixed,", "strain,nu,", "strain_window,alpha,", "rho_tau,rho,"})
    EXPECT_NE(fits.find(row), std::string::npos) << row << "\n" << fits;
  // One size: d is held at 1 wherever a fit is valid; n_bounds counts the
  // ensemble means that are bounds (the two logs are one log twice).
  std::map<std::string, int> bound_means;
  std::set<std::string> seen;
  for (const auto& p : points)
    if (seen.insert(p.at("fit") + "/" + p.at("control")).second)
      bound_means[p.at("fit")] += p.at("l_star_bound") != "value";
  for (const auto& f : readTable(fits)) {
    if (f.at("parameter") == "d_fixed" && f.at("value") != "nan") {
      EXPECT_EQ(f.at("value"), "1");
    }
    if (f.at("fit") != "rho_tau") {
      EXPECT_EQ(std::stoi(f.at("n_bounds")), bound_means[f.at("fit")]) << f.at("fit");
    }
  }
  EXPECT_GT(fs::file_size(dir_ / "collapse" / "collapse.png"), 1000u);
  const Result bad = runProgram(GRAINLOG_REANALYZE, "collapse " + logDir() + " --measure best --out " + out("x"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--measure"), std::string::npos);
  const Result below =
      runProgram(GRAINLOG_REANALYZE, "collapse " + logDir() + " --strain-windows 1p --out " + out("x"));
  EXPECT_EQ(below.exit_code, 2) << below.output;
}

// compare labels logs by what differs in their configs (not by how fast
// they ran: the kernel, the threads; a key only one log has is at its
// default in the other) and says which one has a critical point.
TEST_F(Multiscale, CompareLabelsLogsByTheirDifferingKeys) {
  // `faster`: run's packing at 1e-4, by the scalar kernel on two threads, with
  // contact.cell_motion = excluded.
  const std::string faster = (log_dir_ / "faster").string();
  const Result r = runProgram(GRAINLOG_REANALYZE,
                              "compare " + logDir() + " " + faster + " --deltas 0.3,0.1 --out " + out("compare"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("biaxial.dsigma1=2e-05"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("biaxial.dsigma1=0.0001"), std::string::npos) << r.output;
  const auto summary = readTable(readFile(dir_ / "compare" / "compare_summary.csv"));
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].at("label"), "\"biaxial.dsigma1=2e-05 contact.cell_motion=included\"")
      << "only the differing keys label a log";
  EXPECT_EQ(summary[1].at("label"), "\"biaxial.dsigma1=0.0001 contact.cell_motion=excluded\"");

  // A log older than a key has no value of it: the key labels no log while
  // the logs that have it agree (contact.lever_arm, left out of one
  // summary's config here, is at the same default in both).
  const Result made = runProgram(GRAINLOG_REANALYZE, "summarize " + faster + " --out " + out("faster.h5"));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  grainlog::log::RunSummary older = grainlog::log::readRunSummary(out("faster.h5"));
  const size_t line = older.config_ini.find("lever_arm = contact_point\n");
  ASSERT_NE(line, std::string::npos) << older.config_ini;
  older.config_ini.erase(line, std::string("lever_arm = contact_point\n").size());
  grainlog::log::writeRunSummary(out("older.h5"), older);
  const Result mixed = runProgram(GRAINLOG_REANALYZE, "compare " + logDir() + " " + out("older.h5") +
                                                          " --no-multiscale --out " + out("compare_older"));
  ASSERT_EQ(mixed.exit_code, 0) << mixed.output;
  const auto older_summary = readTable(readFile(dir_ / "compare_older" / "compare_summary.csv"));
  ASSERT_EQ(older_summary.size(), 2u);
  EXPECT_EQ(older_summary[1].at("label"), "\"biaxial.dsigma1=0.0001 contact.cell_motion=excluded\"");
  const auto macro = readTable(readFile(dir_ / "compare" / "compare_macro.csv"));
  EXPECT_GT(macro.size(), 100u);
  EXPECT_GT(fs::file_size(dir_ / "compare" / "compare.png"), 1000u);
  EXPECT_NE(runProgram(GRAINLOG_REANALYZE, "compare " + logDir() + " --deltas 0.3,x --out " + out("bad")).exit_code, 0);
}

// A run summary stands in for its log: collapse, chi4 and compare give the
// same tables, byte for byte, from the summary as from the log (also for a
// subset of the summary's Deltas), and refuse a summary made with settings
// that cannot serve theirs, naming both.
TEST_F(Multiscale, SummariesGiveTheSameTablesAsTheirLogs) {
  const std::string settings =
      " --deltas 0.3,0.1,0.05,0.02 --strain-windows 2p,4p --chi4-windows 1e-6,1e-5,1e-4,4e-4"
      " --init-spacing 2e-4 --tau-c 2.4";
  const std::string summary = out("run.summary.h5");
  const Result made = runProgram(GRAINLOG_REANALYZE, "summarize " + logDir() + " --out " + summary + settings);
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_LT(fs::file_size(summary), 200000u) << "a summary is kilobytes";
  const struct {
    std::string name, args;
    std::vector<std::string> tables;
  } commands[] = {
      {"collapse",
       " --deltas 0.3,0.1,0.05,0.02 --strain-windows 2p,4p --tau-c 2.4 --bootstrap 10",
       {"collapse_points.csv", "collapse_fit.csv"}},
      {"collapse_subset",
       " --deltas 0.3,0.02 --strain-windows 4p --tau-c 2.4 --bootstrap 10",
       {"collapse_points.csv", "collapse_fit.csv"}},
      {"chi4", " --windows 1e-6,1e-5,1e-4,4e-4 --init-spacing 2e-4", {"chi4.csv", "chi4_summary.csv"}},
      {"compare",
       " --deltas 0.3,0.05 --tau-c 2.4",
       {"compare_macro.csv", "compare_summary.csv", "compare_multiscale.csv"}},
  };
  for (const auto& c : commands) {
    const std::string command = c.name.substr(0, c.name.find('_'));
    const Result from_logs = runProgram(GRAINLOG_REANALYZE, command + " " + logDir() + " " + secondLogDir() + c.args +
                                                                " --out " + out(c.name + "_logs"));
    ASSERT_EQ(from_logs.exit_code, 0) << c.name << ": " << from_logs.output;
    const Result from_summaries = runProgram(GRAINLOG_REANALYZE, command + " " + summary + " " + secondLogDir() +
                                                                     c.args + " --out " + out(c.name + "_summaries"));
    ASSERT_EQ(from_summaries.exit_code, 0) << c.name << ": " << from_summaries.output;
    for (const std::string& table : c.tables) {
      const std::string a = readFile(dir_ / (c.name + "_logs") / table);
      EXPECT_GT(a.size(), 60u) << c.name << "/" << table;
      EXPECT_EQ(a, readFile(dir_ / (c.name + "_summaries") / table)) << c.name << "/" << table;
    }
  }
  // Settings a summary cannot serve: refused, naming the key and both values.
  const struct {
    const char* args;
    const char* says;
  } refused[] = {
      {"chi4 SUMMARY --windows 1e-6,1e-5 --init-spacing 2e-4", "chi4-windows = 1e-6,1e-5,1e-4,4e-4"},
      {"chi4 SUMMARY --windows 1e-6,1e-5,1e-4,4e-4", "init-spacing = 0.0002"},
      {"chi4 SUMMARY --windows 1e-6,1e-5,1e-4,4e-4 --init-spacing 2e-4 --count-to end", "count-to = tau_c"},
      {"chi4 SUMMARY --windows 1e-6,1e-5,1e-4,4e-4 --init-spacing 2e-4 --networks force", "networks = fn"},
      {"collapse SUMMARY --deltas 0.3,0.02,0.2 --strain-windows 2p --tau-c 2.4", "lacks 0.2"},
      {"collapse SUMMARY --deltas 0.3,0.02 --strain-windows 2p,8p --tau-c 2.4", "lacks 8e-05"},
      {"collapse SUMMARY --deltas 0.3,0.1 --strain-windows 2p --tau-c 2.4", "smallest"},
      {"compare SUMMARY --deltas 0.3 --tau-c 2.4 --box-ratio 1.5", "box-ratio"},
      {"compare SUMMARY --deltas 0.3", "tau-c = 2.4"},
  };
  for (const auto& r : refused) {
    std::string args = r.args;
    args.replace(args.find("SUMMARY"), 7, summary);
    const Result bad = runProgram(GRAINLOG_REANALYZE, args + " --out " + out("refused"));
    EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(r.says), std::string::npos) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(summary), std::string::npos) << args << "\n" << bad.output;
  }
  const Result not_one =
      runProgram(GRAINLOG_REANALYZE, "chi4 " + (log_dir_ / "run" / "header.h5").string() + " --out " + out("refused"));
  EXPECT_EQ(not_one.exit_code, 1) << not_one.output;
  EXPECT_NE(not_one.output.find("not a grainlog run summary"), std::string::npos) << not_one.output;
  const Result onto_dir = runProgram(GRAINLOG_REANALYZE, "summarize " + logDir() + " --out " + dir_.string());
  EXPECT_EQ(onto_dir.exit_code, 2) << onto_dir.output;
}
