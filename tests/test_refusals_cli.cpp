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
    f.seekg(static_cast<std::streamoff>(target + grainlog::log::blockHeaderBytes(grainlog::log::kStreamFormatMajor) + 3));
    char byte = 0;
    f.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x5A);
    f.seekp(static_cast<std::streamoff>(target + grainlog::log::blockHeaderBytes(grainlog::log::kStreamFormatMajor) + 3));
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

// A header's run id is recomputed from the config and grains it holds: a
// setting edited by hand with the id kept, or an id cut to its stream tag,
// is refused by the analyses and by a resume, naming the header.
TEST_F(Refusals, AHeaderWhoseIdIsNotItsConfigsIsRefused) {
  const std::string edited = copyOf("a"), cut = copyOf("b");
  grainlog::log::RunHeader header = grainlog::log::readRunHeader(edited + "/header.h5");
  const std::string id = header.run_id;
  ASSERT_NE(header.config_ini.find("dsigma1 = 2e-05"), std::string::npos) << header.config_ini;
  header.config_ini.replace(header.config_ini.find("dsigma1 = 2e-05"), 15, "dsigma1 = 4e-05");
  grainlog::log::writeRunHeader(edited + "/header.h5", header);
  header = grainlog::log::readRunHeader(cut + "/header.h5");
  header.run_id = "00000000" + header.run_id.substr(8);
  grainlog::log::writeRunHeader(cut + "/header.h5", header);
  for (const auto& [dir, claimed] : {std::pair<std::string, std::string>{edited, id}, {cut, header.run_id}}) {
    for (const std::string& command : {"summarize " + dir + " --out " + out("s.h5"), "inspect " + dir}) {
      const Result r = reanalyze(command);
      EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
      EXPECT_NE(r.output.find(dir + "/header.h5: its run id " + claimed +
                              " is not the id of the config and grains it holds"),
                std::string::npos)
          << command << "\n" << r.output;
    }
    const Result resume = runProgram(GRAINLOG_SIM, "--resume " + dir);
    EXPECT_NE(resume.exit_code, 0) << resume.output;
    EXPECT_NE(resume.output.find("is not the id of the config and grains it holds"), std::string::npos)
        << resume.output;
  }
  EXPECT_FALSE(fs::exists(out("s.h5")));
}

// One macro series bit for bit is one run, whatever ids the files claim (a
// summary copied with its id edited, to another id or to what is no id),
// and one run id is one run: two tests of one packing file under
// grains.seeds they do not read, or of one packing under two paths, have
// one id and write one log.
TEST_F(Refusals, OneMacroSeriesIsOneRunWhateverItsId) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  for (const std::string& forged : {std::string("0123456789abcdef"), std::string("zz")}) {
    grainlog::log::RunSummary copy = grainlog::log::readRunSummary(out("a.h5"));
    copy.run_id = forged;
    grainlog::log::writeRunSummary(out("forged.h5"), copy);
    const Result r = reanalyze("chi4 " + out("a.h5") + " " + out("forged.h5") + " --out " + out("chi4"));
    EXPECT_EQ(r.exit_code, 2) << forged << "\n" << r.output;
    EXPECT_NE(r.output.find(out("forged.h5") + " and " + out("a.h5") +
                            " are the same run (the same macro series, bit for bit)"),
              std::string::npos)
        << r.output;
  }
  for (const char* seed : {"1", "2"}) {
    const Result run = runProgram(GRAINLOG_SIM, "--run.protocol=biaxial --grains.from_file=" + log("a") +
                                                    "/prepared.h5 --grains.seed=" + seed +
                                                    " --biaxial.stop_tau=1.2 --output.macro_every=200 --output.dir=" +
                                                    out(std::string("seed_") + seed));
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  EXPECT_EQ(grainlog::log::RunLogReader(out("seed_1")).header().run_id,
            grainlog::log::RunLogReader(out("seed_2")).header().run_id)
      << "the run id holds the packing read, not a seed the test does not read";
  EXPECT_TRUE(readFile(out("seed_1") + "/stream.glog") == readFile(out("seed_2") + "/stream.glog"));
  const Result r = reanalyze("collapse " + out("seed_1") + " " + out("seed_2") + " --out " + out("collapse"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("are the same run (run id"), std::string::npos) << r.output;
  // The same packing under another path is the same run.
  fs::copy_file(log("a") + "/prepared.h5", out("moved_packing.h5"));
  ASSERT_EQ(runProgram(GRAINLOG_SIM, "--run.protocol=biaxial --grains.from_file=" + out("moved_packing.h5") +
                                         " --biaxial.stop_tau=1.2 --output.macro_every=200 --output.dir=" +
                                         out("moved"))
                .exit_code,
            0);
  EXPECT_EQ(grainlog::log::RunLogReader(out("moved")).header().run_id,
            grainlog::log::RunLogReader(out("seed_1")).header().run_id);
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
  const Result mixed =
      reanalyze("chi4 " + log("a") + " " + log("fast") + " --allow-mixed biaxial.dsigma1 --out " + out("chi4"));
  EXPECT_EQ(mixed.exit_code, 0) << mixed.output;
  EXPECT_NE(mixed.output.find("note: pooled members that differ in biaxial.dsigma1 (--allow-mixed)"),
            std::string::npos)
      << "pooling what differs is said\n" << mixed.output;
  // A key no member has (unqualified, misspelt) or an empty list is refused as such.
  for (const auto& [keys, says] : std::vector<std::pair<std::string, std::string>>{
           {"dsigma1", "--allow-mixed dsigma1: no member's config has this key"},
           {"nonsense.key", "--allow-mixed nonsense.key: no member's config has this key"},
           {"''", "empty item in the list"}}) {
    const Result r =
        reanalyze("chi4 " + log("a") + " " + log("fast") + " --allow-mixed " + keys + " --out " + out("chi4_bad"));
    EXPECT_EQ(r.exit_code, 2) << keys << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << keys << "\n" << r.output;
  }
  // compare is for different experiments.
  EXPECT_EQ(reanalyze("compare " + log("a") + " " + log("fast") + " --no-multiscale --out " + out("compare")).exit_code,
            0);
}

// Members differ as experiments only in keys a run reads: a key neither
// reads (damping_per_mass under damping_form = ratio, in an older config)
// is no difference, the macro interval (which moves the I stop rule) is.
TEST_F(Refusals, OnlyKeysTheRunsReadMakeDifferentExperiments) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  ASSERT_EQ(reanalyze("summarize " + log("b") + " --out " + out("b.h5")).exit_code, 0);
  const auto edited = [&](const std::string& from, const std::string& to, const std::string& name) {
    grainlog::log::RunSummary b = grainlog::log::readRunSummary(out("b.h5"));
    EXPECT_NE(b.config_ini.find(from), std::string::npos) << b.config_ini;
    b.config_ini.replace(b.config_ini.find(from), from.size(), to);
    grainlog::log::writeRunSummary(out(name), b);
    return out(name);
  };
  const std::string unread = edited("damping_per_mass = 0\n", "damping_per_mass = 5\n", "unread.h5");
  const Result pooled = reanalyze("chi4 " + out("a.h5") + " " + unread + " --out " + out("chi4"));
  EXPECT_EQ(pooled.exit_code, 0) << pooled.output;
  const std::string sampled = edited("macro_every = 200\n", "macro_every = 100\n", "sampled.h5");
  const Result refused = reanalyze("chi4 " + out("a.h5") + " " + sampled + " --out " + out("chi4_refused"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("different experiments (output.macro_every = 200 and 100)"), std::string::npos)
      << refused.output;
}

// A key that a member's config lacks (an engine older than the key, which
// ran as its default) is compared at its default, from the key table; a
// key the table does not know cannot be, and a note says so.
TEST_F(Refusals, AKeyThatAnOlderConfigLacksIsComparedAtItsDefault) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  ASSERT_EQ(reanalyze("summarize " + log("b") + " --out " + out("b.h5")).exit_code, 0);
  const auto edited = [&](const std::string& source, const std::string& from, const std::string& to,
                          const std::string& name) {
    grainlog::log::RunSummary s = grainlog::log::readRunSummary(out(source));
    EXPECT_NE(s.config_ini.find(from), std::string::npos) << s.config_ini;
    s.config_ini.replace(s.config_ini.find(from), from.size(), to);
    grainlog::log::writeRunSummary(out(name), s);
    return out(name);
  };
  const std::string older = edited("b.h5", "skin = 0.3\n", "", "older.h5");
  const Result pooled = reanalyze("chi4 " + out("a.h5") + " " + older + " --out " + out("chi4"));
  EXPECT_EQ(pooled.exit_code, 0) << pooled.output;
  EXPECT_EQ(pooled.output.find("not compared"), std::string::npos) << pooled.output;
  const std::string wider = edited("a.h5", "skin = 0.3\n", "skin = 0.4\n", "wider.h5");
  const Result refused = reanalyze("chi4 " + wider + " " + older + " --out " + out("chi4_refused"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("different experiments (neighbor.skin = 0.4 and 0.3)"), std::string::npos)
      << refused.output;
  const std::string newer = edited("b.h5", "[contact]\n", "[contact]\nrolling = 1\n", "newer.h5");
  const Result noted = reanalyze("chi4 " + out("a.h5") + " " + newer + " --out " + out("chi4_noted"));
  EXPECT_EQ(noted.exit_code, 0) << noted.output;
  EXPECT_NE(noted.output.find("differ in which keys their configs have (contact.rolling: engines of different ages), "
                              "not compared"),
            std::string::npos)
      << noted.output;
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

// A summary names its run: summarize replaces one of the same run, never
// another run's without --force, and says then whose it replaced.
TEST_F(Refusals, NoSummaryReplacesAnotherRunsWithoutForce) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("s.h5")).exit_code, 0);
  const std::string a_summary = readFile(out("s.h5"));
  const std::string a_id = grainlog::log::readRunSummary(out("s.h5")).run_id;
  const Result refused = reanalyze("summarize " + log("b") + " --out " + out("s.h5"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("is the summary of another run (run id " + a_id + ", 150 grains, summarized from " +
                                log("a") + "); give --force to replace it"),
            std::string::npos)
      << refused.output;
  EXPECT_TRUE(readFile(out("s.h5")) == a_summary) << "the other run's summary is untouched";
  const Result forced = reanalyze("summarize " + log("b") + " --out " + out("s.h5") + " --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_NE(forced.output.find("--force: replaced " + out("s.h5") + ", the summary of another run (run id " + a_id),
            std::string::npos)
      << forced.output;
  EXPECT_NE(grainlog::log::readRunSummary(out("s.h5")).run_id, a_id);
  EXPECT_EQ(grainlog::log::readRunSummary(out("s.h5")).source, log("b"));
}

// An ensemble's members must be rebuildable from git: a member whose run or
// summary a build of an uncommitted tree made is refused unless
// --allow-dirty, and members from different builds are named in a note.
TEST_F(Refusals, MembersFromUncommittedBuildsNeedAllowDirty) {
  ASSERT_EQ(reanalyze("summarize " + log("a") + " --out " + out("a.h5")).exit_code, 0);
  ASSERT_EQ(reanalyze("summarize " + log("b") + " --out " + out("b.h5")).exit_code, 0);
  const std::string dirty = "grainlog 0.0.0-0123456789ab-dirty";
  grainlog::log::RunSummary edited = grainlog::log::readRunSummary(out("a.h5"));
  edited.program_version = dirty;
  grainlog::log::writeRunSummary(out("a_dirty_summary.h5"), edited);
  edited = grainlog::log::readRunSummary(out("a.h5"));
  edited.log_program_version = dirty;
  grainlog::log::writeRunSummary(out("a_dirty_run.h5"), edited);
  for (const auto& [member, who] : {std::pair<std::string, std::string>{"a_dirty_summary.h5", "its summary"},
                                    {"a_dirty_run.h5", "its run"}}) {
    for (const std::string& command : {std::string("chi4 "), std::string("collapse ")}) {
      const Result r = reanalyze(command + out(member) + " " + out("b.h5") + " --out " + out("pooled"));
      EXPECT_EQ(r.exit_code, 2) << command << member << "\n" << r.output;
      EXPECT_NE(r.output.find(out(member) + ": " + who + " was made by a build of an uncommitted tree (" + dirty +
                              "), whose numbers git cannot rebuild; give --allow-dirty to pool it"),
                std::string::npos)
          << r.output;
    }
  }
  const Result allowed =
      reanalyze("chi4 " + out("a_dirty_summary.h5") + " " + out("b.h5") + " --allow-dirty --out " + out("pooled"));
  ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("note: the members were summarized by different builds: " + dirty + " (1 member)"),
            std::string::npos)
      << allowed.output;
  const Result same = reanalyze("chi4 " + out("a.h5") + " " + out("b.h5") + " --out " + out("same_builds"));
  ASSERT_EQ(same.exit_code, 0) << "this program's own build pools its own runs\n" << same.output;
  EXPECT_EQ(same.output.find("note: "), std::string::npos) << same.output;
}

// Every output option is guarded, not only --out: a table asked for with
// --crossover never lands on a log's file, and two outputs of one command
// are two paths.
TEST_F(Refusals, EveryOutputOptionIsGuarded) {
  const std::string run = copyOf("a"), other = copyOf("b");
  const std::string header = readFile(run + "/header.h5"), stream = readFile(other + "/stream.glog");
  const std::string sweep = "multiscale " + run + " --field strain --states step:0 --windows 1e-5 ";
  for (const std::string& target : {run + "/header.h5", other + "/stream.glog"}) {
    const Result r = reanalyze(sweep + "--out " + out("curves.csv") + " --crossover " + target);
    EXPECT_EQ(r.exit_code, 2) << target << "\n" << r.output;
    EXPECT_NE(r.output.find("--crossover " + target + " lies in the run log"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(readFile(run + "/header.h5") == header);
  EXPECT_TRUE(readFile(other + "/stream.glog") == stream);
  EXPECT_FALSE(fs::exists(out("curves.csv"))) << "a refusal comes before any output";
  const Result same = reanalyze(sweep + "--out " + out("t.csv") + " --crossover " + out("./t.csv"));
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_NE(same.output.find("is also --out"), std::string::npos) << same.output;
  const Result both = reanalyze(sweep + "--out - --crossover -");
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("standard output takes one of them"), std::string::npos) << both.output;
  const Result map = reanalyze("map " + run + " --field strain --state step:0 --window 1e-5 --W 4 --out " + run +
                               "/snapshots/m.png");
  EXPECT_EQ(map.exit_code, 2) << map.output;
  EXPECT_NE(map.output.find("lies in the run log"), std::string::npos) << map.output;
  write("file", "not a folder");
  const Result onto_file = reanalyze("chi4 " + run + " --out " + out("file"));
  EXPECT_EQ(onto_file.exit_code, 2) << onto_file.output;
  EXPECT_NE(onto_file.output.find("exists and is not a folder; it is left alone"), std::string::npos)
      << onto_file.output;
  EXPECT_EQ(readFile(out("file")), "not a folder");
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
  size_t frames = 0;
  for (const auto& e : fs::directory_iterator(run + "-export-csv")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
    ++frames;
  }
  EXPECT_GT(frames, 2u) << "each frame published under its own name";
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
