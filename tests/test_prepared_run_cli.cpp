// A run continuing another run's preparation (grains.from_run): its
// biaxial test is the one the other run's own test would be, step for step
// (the same slip onsets, macro rows, final state and outcome), it resumes
// bit for bit, and a config that would not have prepared that packing is
// refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "grainlog/log_format/state_file.h"
#include "program_runner.h"

namespace fs = std::filesystem;
using grainlog::testing::readFile;
using grainlog::testing::Result;

namespace {

class PreparedRun : public grainlog::testing::ScratchDirectory {
 protected:
  // 100 grains, prepared and loaded to tau = 1.5 (15000 steps at the
  // default 1e-4 of `continuing`).
  static constexpr const char* kScene =
      "--grains.count=100 --prepare.phi_initial=0.6 --prepare.inertial_number=0.1 --output.macro_every=200 "
      "--biaxial.stop_tau=1.5 --output.snapshot_every_steps=1000";

  Result sim(const std::string& args) const { return runProgram(GRAINLOG_SIM, args); }
  Result reanalyze(const std::string& args) const { return runProgram(GRAINLOG_REANALYZE, args); }

  // A run of kScene continuing the preparation of the run `source`.
  std::string continuing(const std::string& source, const std::string& name, const std::string& dsigma1 = "1e-4",
                         const std::string& more = "") const {
    return std::string(kScene) + " --biaxial.dsigma1=" + dsigma1 +
           " --run.protocol=biaxial --grains.from_run=" + out(source) + " " + more + " --output.dir=" + out(name);
  }

  // macro.csv's rows, each split at its commas.
  std::vector<std::vector<std::string>> macroRows(const std::string& run, const std::string& phase) const {
    std::istringstream in(readFile(dir_ / run / "macro.csv"));
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(in, line);  // the column names
    while (std::getline(in, line)) {
      std::vector<std::string> fields;
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
      if (!fields.empty() && fields.back() == phase) rows.push_back(fields);
    }
    return rows;
  }
};

constexpr size_t kFirstStressColumn = 2, kLastStressColumn = 4;  // sigma_xx, sigma_yy, sigma_xy

TEST_F(PreparedRun, ItsBiaxialTestIsTheSelfPreparedRunsStepForStep) {
  ASSERT_EQ(sim(std::string(kScene) + " --biaxial.dsigma1=1e-4 --output.dir=" + out("whole")).exit_code, 0);
  const Result continued = sim(continuing("whole", "continued"));
  ASSERT_EQ(continued.exit_code, 0) << continued.output;

  EXPECT_EQ(readFile(dir_ / "whole" / "result.ini"), readFile(dir_ / "continued" / "result.ini"));
  EXPECT_EQ(readFile(dir_ / "whole" / "final.h5"), readFile(dir_ / "continued" / "final.h5"));
  const grainlog::log::StateRecord prepared = grainlog::log::readStateFile((dir_ / "whole" / "prepared.h5").string());
  const grainlog::log::StateRecord kept = grainlog::log::readStateFile((dir_ / "continued" / "prepared.h5").string());
  EXPECT_EQ(kept.sx, prepared.sx);
  EXPECT_EQ(kept.step, prepared.step);

  // Every macro row of the test; the first row's stress is evaluated afresh
  // for the restored state, at velocities half a step on from the ones the
  // last step of the preparation saw (Simulation::restore).
  const auto whole = macroRows("whole", "biaxial"), test = macroRows("continued", "biaxial");
  ASSERT_EQ(whole.size(), test.size());
  ASSERT_GT(whole.size(), 20u);
  EXPECT_TRUE(macroRows("continued", "prepare").empty()) << "its log starts with the test";
  for (size_t row = 0; row < whole.size(); ++row)
    for (size_t column = 0; column < whole[row].size(); ++column) {
      if (row == 0 && column >= kFirstStressColumn && column <= kLastStressColumn)
        EXPECT_NEAR(std::stod(test[row][column]), std::stod(whole[row][column]), 1e-8) << "column " << column;
      else
        EXPECT_EQ(test[row][column], whole[row][column]) << "row " << row << ", column " << column;
    }

  const std::string from = " --from-step " + std::to_string(prepared.step);
  const Result events_whole = reanalyze("events " + out("whole") + from);
  ASSERT_EQ(events_whole.exit_code, 0) << events_whole.output;
  const std::string events_whole_text = readFile(dir_ / "program_output.txt");
  const Result events_test = reanalyze("events " + out("continued"));
  ASSERT_EQ(events_test.exit_code, 0) << events_test.output;
  EXPECT_GT(std::count(events_whole_text.begin(), events_whole_text.end(), '\n'), 10) << "slip onsets to compare";
  EXPECT_EQ(events_test.output, events_whole_text);
  const Result inspected = reanalyze("inspect " + out("continued"));
  ASSERT_EQ(inspected.exit_code, 0) << inspected.output;
  EXPECT_NE(inspected.output.find("prepare      in " + out("whole") + " (grains.from_run)"), std::string::npos)
      << inspected.output;

  // The same packing at another rate.
  const Result faster = sim(continuing("whole", "faster", "3e-4", "--contact.mu=0.5"));
  ASSERT_EQ(faster.exit_code, 0) << faster.output;
  EXPECT_EQ(macroRows("faster", "biaxial").front()[9], whole.front()[9]) << "phi at the start";
}

TEST_F(PreparedRun, ItResumesBitForBit) {
  ASSERT_EQ(sim(std::string(kScene) + " --run.protocol=prepare --output.dir=" + out("source")).exit_code, 0);
  ASSERT_EQ(sim(continuing("source", "whole")).exit_code, 0);
  const int64_t start = grainlog::log::readStateFile((dir_ / "source" / "prepared.h5").string()).step;
  ASSERT_EQ(sim(continuing("source", "split", "1e-4", "--run.max_steps=" + std::to_string(start + 2345))).exit_code, 0);
  fs::remove_all(dir_ / "source");  // the resume needs only its own folder
  const Result resumed = sim("--resume " + out("split") + " --run.max_steps=100000000");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const char* name : {"stream.glog", "macro.csv", "final.h5", "result.ini"})
    EXPECT_TRUE(readFile(dir_ / "whole" / name) == readFile(dir_ / "split" / name)) << name;
  EXPECT_NE(readFile(dir_ / "split" / "result.ini").find("prepared_phi"), std::string::npos);
}

TEST_F(PreparedRun, AConfigThatWouldNotHavePreparedItIsRefused) {
  ASSERT_EQ(sim(std::string(kScene) + " --run.protocol=prepare --output.dir=" + out("source")).exit_code, 0);
  Result r = sim(continuing("source", "stiffer", "1e-4", "--contact.kappa=2000"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("contact.kappa = 2000 (1000 there)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "stiffer")) << "nothing written";
  r = sim(continuing("source", "reseeded", "1e-4", "--grains.seed=2"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("grains.seed"), std::string::npos) << r.output;

  r = sim(std::string(kScene) + " --grains.from_run=" + out("source") + " --output.dir=" + out("both"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run.protocol = biaxial"), std::string::npos) << r.output;
  r = sim(continuing("source", "source") + " --overwrite");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is output.dir"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "source" / "prepared.h5")) << "the source is left as it was";
  r = sim(continuing("nothing_here", "orphan"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nothing_here"), std::string::npos) << r.output;

  // A run still preparing has a log but no prepared.h5 yet.
  ASSERT_EQ(sim(std::string(kScene) + " --run.max_steps=300 --output.dir=" + out("unprepared")).exit_code, 0);
  r = sim(continuing("unprepared", "early"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no prepared.h5"), std::string::npos) << r.output;
  r = sim(continuing("unprepared", "early") + " --check");
  EXPECT_EQ(r.exit_code, 2) << r.output;

  // The biaxial test's own keys may differ.
  r = sim(continuing("source", "checked", "5e-4", "--contact.mu=0.3 --run.threads=2") + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
