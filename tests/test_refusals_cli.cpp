// No silent wrong answers: the analysis commands refuse a damaged or short
// stream with the file and byte offset (exit 1), and a run without an
// outcome unless given --allow-unfinished, the same run twice, an
// interrupted write's temporary and members of different experiments
// (exit 2, bad input), each with a message that names what is wrong. On
// the fixture set `refusals` (tests/fixtures/make_logs.sh): short biaxial
// tests of 150 grains that differ by their seed, a third at another
// dsigma1, and runs continuing or repeating them. The set is made once per
// ctest run, by the Release engine where the suite is the sanitizers': the
// tests check the analysis programs' refusals, and those run under them.
// The engine's paths that made the set run under the sanitizers elsewhere:
// a whole run and a test from a packing file in
// Fixtures.ThisBuildsEngineWritesThem, a continued preparation in
// PreparedRun.*.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "fixture_logs.h"
#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/run_summary.h"
#include "program_runner.h"

namespace fs = std::filesystem;
using grainlog::testing::readFile;
using grainlog::testing::Result;

namespace {

class Refusals : public grainlog::testing::ScratchDirectory {
 protected:
  void SetUp() override {
    ScratchDirectory::SetUp();
    ASSERT_TRUE(grainlog::testing::fixtureSetIsWhole("refusals"));
  }

  static std::string log(const std::string& name) { return (base_ / name).string(); }
  Result reanalyze(const std::string& args) const { return runProgram(GRAINLOG_REANALYZE, args); }
  // A copy of one of the suite's logs in this test's folder.
  std::string copyOf(const std::string& name) const {
    const fs::path to = dir_ / name;
    fs::copy(base_ / name, to, fs::copy_options::recursive);
    return to.string();
  }
  // The byte offsets of the stream's blocks.
  static std::vector<uint64_t> blockOffsets(const std::string& dir) {
    grainlog::log::BlockReader reader(dir + "/stream.glog");
    grainlog::log::BlockInfo info;
    std::vector<uint8_t> payload;
    std::vector<uint64_t> offsets;
    while (reader.next(info, payload)) offsets.push_back(info.offset);
    return offsets;
  }

  inline static const fs::path base_ = grainlog::testing::fixtureSet("refusals");
};

// Every analysis command, on one log (or summary) `input`.
std::vector<std::string> analyses(const std::string& input, const std::string& out) {
  return {"summarize " + input + " --out " + out + "/s.h5",
          "chi4 " + input + " --out " + out + "/chi4",
          "collapse " + input + " --out " + out + "/collapse",
          "compare " + input + " --no-multiscale --out " + out + "/compare",
          "multiscale " + input + " --field stress-rate --states delta:0.2 --windows 1T --out " + out + "/m.csv",
          "figures " + input + " --out " + out + "/figures"};
}

}  // namespace

TEST_F(Refusals, ADamagedStreamIsRefusedByEveryAnalysisWithItsOffset) {
  const std::string damaged = copyOf("a");
  const std::vector<uint64_t> offsets = blockOffsets(damaged);
  ASSERT_GE(offsets.size(), 3u);
  const uint64_t target = offsets[offsets.size() * 6 / 10];
  {
    std::fstream f(damaged + "/stream.glog", std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(target + grainlog::log::kBlockHeaderBytes + 3));
    char byte = 0;
    f.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x5A);
    f.seekp(static_cast<std::streamoff>(target + grainlog::log::kBlockHeaderBytes + 3));
    f.write(&byte, 1);
  }
  for (const std::string& command : analyses(damaged, dir_.string())) {
    const Result r = reanalyze(command);
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("stream.glog at byte " + std::to_string(target)), std::string::npos) << command << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "s.h5")) << "no summary of a damaged log";
}

TEST_F(Refusals, AFinishedRunsStreamThatStopsShortIsDamage) {
  const std::string cut = copyOf("a");
  const std::vector<uint64_t> offsets = blockOffsets(cut);
  fs::resize_file(cut + "/stream.glog", offsets.back());  // exactly at a block boundary
  for (const std::string& command :
       {"summarize " + cut + " --out " + out("s.h5"), "events " + cut, "macro " + cut, "inspect " + cut}) {
    const Result r = reanalyze(command);
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("short of the finished run's final step"), std::string::npos) << command << r.output;
  }
  EXPECT_NE(reanalyze("inspect " + cut).output.find("DAMAGED: short of the run's final step"), std::string::npos);
}

TEST_F(Refusals, AnUnfinishedRunNeedsAllowUnfinished) {
  const std::string killed = copyOf("a");
  fs::remove(killed + "/result.ini");
  const Result refused = reanalyze("summarize " + killed + " --out " + out("s.h5"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("no outcome"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--allow-unfinished"), std::string::npos) << refused.output;
  for (const std::string& command : analyses(killed, dir_.string())) {
    const Result r = reanalyze(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("no outcome"), std::string::npos) << command << r.output;
  }
  const Result allowed = reanalyze("summarize " + killed + " --allow-unfinished --out " + out("s.h5"));
  ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("unfinished"), std::string::npos) << allowed.output;
  // Its summary, pooled: refused again unless allowed again.
  const Result pooled = reanalyze("chi4 " + out("s.h5") + " " + log("b") + " --out " + out("chi4"));
  EXPECT_EQ(pooled.exit_code, 2) << pooled.output;
  EXPECT_NE(pooled.output.find("the summary of an unfinished run"), std::string::npos) << pooled.output;
  EXPECT_EQ(reanalyze("chi4 " + out("s.h5") + " " + log("b") + " --allow-unfinished --out " + out("chi4")).exit_code,
            0);
}

TEST_F(Refusals, TheSameRunTwiceIsRefused) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  fs::copy_file(out("a.h5"), out("copy.h5"));
  for (const std::string& twice :
       {log("a") + " " + log("a"), log("a") + " " + out("a.h5"), out("a.h5") + " " + log("b") + " " + out("copy.h5")}) {
    for (const std::string& command :
         {"chi4 " + twice + " --out " + out("chi4"), "collapse " + twice + " --out " + out("collapse")}) {
      const Result r = reanalyze(command);
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
      EXPECT_NE(r.output.find("are the same run"), std::string::npos) << command << r.output;
    }
  }
  // A log copied elsewhere (its output.dir differs) is still the same run.
  const std::string moved = copyOf("a");
  EXPECT_EQ(reanalyze("chi4 " + log("a") + " " + moved + " --out " + out("chi4")).exit_code, 2);
  EXPECT_EQ(reanalyze("chi4 " + log("a") + " " + log("b") + " --out " + out("chi4")).exit_code, 0);
}

// A run's identity is its run id (header.h5, copied into its summary): one
// config run on two packings that a file path held in turn is two runs,
// and a log with its own summary is one.
TEST_F(Refusals, TheRunIdTellsRunsOfOneConfigApart) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  const std::string run_id = grainlog::log::RunLogReader(log("a")).header().run_id;
  ASSERT_EQ(run_id.size(), 16u);
  EXPECT_EQ(grainlog::log::readRunSummary(out("a.h5")).run_id, run_id);
  const Result twice = reanalyze("chi4 " + log("a") + " " + out("a.h5") + " --out " + out("chi4"));
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("are the same run (run id " + run_id + ")"), std::string::npos) << twice.output;

  // on_a and on_b: one config, on a's and b's packing held in turn by one path.
  const Result two = reanalyze("chi4 " + log("on_a") + " " + log("on_b") + " --out " + out("chi4_two"));
  EXPECT_EQ(two.exit_code, 0) << two.output;
}

TEST_F(Refusals, AnInterruptedWritesTemporaryIsNoSummary) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  fs::copy_file(out("a.h5"), out("b.h5.tmp-4242"));  // a complete file, as a kill at the rename leaves it
  const Result r = reanalyze("chi4 " + out("a.h5") + " " + out("b.h5.tmp-4242") + " --out " + out("chi4"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("b.h5.tmp-4242: the temporary of an interrupted write"), std::string::npos) << r.output;
}

TEST_F(Refusals, DifferentExperimentsArePooledOnlyWhenAsked) {
  for (const std::string& command : {"chi4 " + log("a") + " " + log("fast") + " --out " + out("chi4"),
                                     "collapse " + log("a") + " " + log("fast") + " --out " + out("collapse")}) {
    const Result r = reanalyze(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("different experiments (biaxial.dsigma1 = 2e-05 and 4e-05)"), std::string::npos)
        << command << r.output;
    EXPECT_NE(r.output.find("--allow-mixed"), std::string::npos) << r.output;
  }
  EXPECT_EQ(reanalyze("chi4 " + log("a") + " " + log("fast") + " --allow-mixed biaxial.dsigma1 --out " + out("chi4"))
                .exit_code,
            0);
  // compare is for different experiments.
  EXPECT_EQ(reanalyze("compare " + log("a") + " " + log("fast") + " --no-multiscale --out " + out("compare")).exit_code,
            0);
}

// A biaxial test continuing another run's preparation is the experiment of
// a run that prepares its packing itself, and a key a config lacks because
// the engine writes it only away from its default is at that default.
TEST_F(Refusals, EnsemblesCompareWhatEachConfigMeans) {
  // c and excluded continue fast's preparation at a's rate, the second with
  // contact.cell_motion = excluded.
  const Result pooled = reanalyze("chi4 " + log("a") + " " + log("b") + " " + log("c") + " --out " + out("chi4"));
  EXPECT_EQ(pooled.exit_code, 0) << pooled.output;
  const Result mixed = reanalyze("chi4 " + log("a") + " " + log("excluded") + " --out " + out("chi4_mixed"));
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("different experiments (contact.cell_motion = included and excluded)"), std::string::npos)
      << mixed.output;
}

// A run continuing another's preparation at that run's own rate is that
// run's test again, and so is the continuation of a copy of it: pooled,
// either would count one sample twice, though no two of their ids agree.
TEST_F(Refusals, AContinuedRunIsTheSameRunAsTheTestItRepeats) {
  // again and from_copy repeat fast's test, from fast and from a copy of it.
  for (const auto& [first, second] : std::vector<std::pair<std::string, std::string>>{
           {log("fast"), log("again")}, {log("again"), log("fast")}, {log("again"), log("from_copy")}}) {
    const Result r = reanalyze("chi4 " + log("a") + " " + first + " " + second + " --out " + out("chi4"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(second + " and " + first +
                            " are the same run (one packing and one test, one of them continuing a preparation)"),
              std::string::npos)
        << r.output;
  }
}

TEST_F(Refusals, AFileThatIsNeitherSummaryNorLogIsNamedAsSuch) {
  write("notes.h5", "these are notes, not HDF5\n");
  const Result r = reanalyze("chi4 " + out("notes.h5") + " --out " + out("chi4"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("notes.h5: not an HDF5 file: neither a run summary nor a run log"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("header.h5"), std::string::npos) << "no talk of a header the file never had\n" << r.output;
}

TEST_F(Refusals, NoCommandReplacesALogsOwnFiles) {
  const std::string run = copyOf("a");
  const std::string header = readFile(run + "/header.h5");
  const Result r = reanalyze("summarize " + run + " --out " + run + "/header.h5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lies in the run log"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(run + "/header.h5"), header) << "the log's header is untouched";
  // A file that is not a summary is never replaced, outside a log too.
  write("notes.h5", "my notes");
  const Result notes = reanalyze("summarize " + run + " --out " + out("notes.h5"));
  EXPECT_EQ(notes.exit_code, 2) << notes.output;
  EXPECT_NE(notes.output.find("exists and is not a run summary"), std::string::npos) << notes.output;
  // A summary is replaced by a new one.
  ASSERT_EQ(reanalyze("summarize " + run + " --out " + out("s.h5")).exit_code, 0);
  EXPECT_EQ(reanalyze("summarize " + run + " --out " + out("s.h5")).exit_code, 0);
}

// A run directory is the engine's: no command writes into it, wherever in
// it --out points, and export's default lies beside the log.
TEST_F(Refusals, NoCommandWritesIntoARunLog) {
  const std::string run = copyOf("a");
  for (const std::string& command :
       {"summarize " + run + " --out " + run + "/snapshots/s.h5", "chi4 " + run + " --out " + run + "/chi4",
        "collapse " + run + " --out " + run + "/collapse", "compare " + run + " --out " + run + "/compare",
        "figures " + run + " --out " + run + "/figures",
        "multiscale " + run + " --field strain --states step:0 --windows 1e-5 --out " + run + "/curves.csv",
        "export " + run + " --snapshots all --format csv --out " + run + "/csv"}) {
    const Result r = reanalyze(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("lies in the run log"), std::string::npos) << command << "\n" << r.output;
  }
  // Spelt through .., a path beside the log is beside it.
  EXPECT_EQ(reanalyze("chi4 " + run + " --out " + run + "/../chi4_beside").output.find("lies in the run log"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(run + "/chi4"));
  EXPECT_FALSE(std::filesystem::exists(run + "/csv"));
  const Result exported = reanalyze("export " + run + " --snapshots all --format csv");
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_TRUE(std::filesystem::is_directory(run + "-export-csv")) << exported.output;
}

TEST_F(Refusals, AnExportNeverMixesWithAnEarlierOne) {
  ASSERT_EQ(reanalyze("export " + log("a") + " --snapshots all --format csv --out " + out("csv")).exit_code, 0);
  const Result again = reanalyze("export " + log("a") + " --snapshots :0 --format csv --out " + out("csv"));
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("is not empty"), std::string::npos) << again.output;
}

TEST_F(Refusals, FollowingAKilledRunEndsAtOnceAndSaysSo) {
  const std::string killed = copyOf("a");
  fs::remove(killed + "/result.ini");  // no outcome, and no process holds its lock
  const Result r = reanalyze("inspect " + killed + " --follow --interval 0.01 --idle-timeout 600");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("it was killed or failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("grainlog-sim --resume"), std::string::npos) << r.output;
}
