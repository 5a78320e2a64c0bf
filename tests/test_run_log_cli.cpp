// The run log as users meet it: grainlog-sim writes it, --resume continues
// it bit for bit (after a clean stop or a kill -9 at a chosen published snapshot), and
// grainlog-reanalyze reads it (inspect, macro, events, export), also when
// it is damaged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <vector>

#include "fixture_logs.h"
#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/state_file.h"
#include "program_runner.h"
#include "published_files.h"

namespace fs = std::filesystem;
using grainlog::testing::readFile;
using grainlog::testing::Result;

namespace {

// The tests start from a packing of 100 grains: the fixture set `runlog`
// (tests/fixtures/make_logs.sh), prepared once per ctest run. Every run
// they resume, kill or compare is their own, by the suite's own engine.
class RunLog : public grainlog::testing::ScratchDirectory {
 protected:
  void SetUp() override {
    ScratchDirectory::SetUp();
    ASSERT_TRUE(grainlog::testing::fixtureSetIsWhole("runlog"));
  }

  static constexpr const char* kPrepare =
      "--grains.count=100 --prepare.phi_initial=0.6 --prepare.inertial_number=0.1 --output.macro_every=200";

  Result sim(const std::string& args) const { return runProgram(GRAINLOG_SIM, args); }
  Result reanalyze(const std::string& args) const { return runProgram(GRAINLOG_REANALYZE, args); }

  // The biaxial test of the prepared packing to tau = 2 (20000 steps at
  // dsigma1 = 1e-4), snapshots every 3000 steps and every 2e-4 of strain.
  static constexpr const char* kSnapshots = "--output.snapshot_every_steps=3000 --output.snapshot_every_eps1=2e-4";
  std::string biaxial(const std::string& run_dir, int macro_every = 200, const std::string& snapshots = kSnapshots,
                      const std::string& dsigma1 = "1e-4") const {
    return std::string("--run.protocol=biaxial --grains.from_file=") + (packing_dir_ / "prepared.h5").string() +
           " --biaxial.dsigma1=" + dsigma1 +
           " --biaxial.stop_tau=2 --output.macro_every=" + std::to_string(macro_every) + " " + snapshots +
           " --output.dir=" + out(run_dir);
  }

  // The same test loaded a thousand times slower (tau = 2 after 2e7 steps):
  // a writer that is still running whatever the machine's load when the
  // test acts on it, and that the test itself ends.
  std::string endless(const std::string& run_dir) const { return biaxial(run_dir, 200, kSnapshots, "1e-7"); }

  // Starts grainlog-sim `args` writing the log `name` (its output in
  // NAME.txt) and waits, bounded, until the log has `published` snapshots:
  // the writer's pid, or -1 when it ended (or never published) first.
  pid_t startWriter(const std::string& args, const std::string& name, size_t published) const {
    const pid_t pid = grainlog::testing::startInOwnGroup("exec " + std::string(GRAINLOG_SIM) + " " + args + " > " +
                                                         out(name + ".txt") + " 2>&1");
    if (pid <= 0) return -1;
    bool ended = false;
    const bool there = grainlog::testing::waitForPublishedSnapshots(
        dir_ / name, published, 600.0, [&] { return ended = ended || grainlog::testing::childEnded(pid); });
    if (there && !ended) return pid;
    if (!ended) stopWriter(pid, SIGKILL);
    return -1;
  }

  // Sends `signal` to the writer and waits for it to end: its wait status.
  static int stopWriter(pid_t pid, int signal) {
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  }

  // An endless() log `name` that was stopped: resumed to five snapshots past
  // its last one, it holds the bytes of the run made uninterrupted to that
  // step.
  void expectResumesToTheUninterruptedBytes(const std::string& name) const {
    const std::vector<int64_t> steps = grainlog::testing::publishedSnapshotSteps(dir_ / name);
    ASSERT_FALSE(steps.empty()) << name << " published no snapshot";
    const std::string stop =
        " --run.max_steps=" + std::to_string(*std::max_element(steps.begin(), steps.end()) + 15000);
    const Result resumed = sim("--resume " + out(name) + stop);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    ASSERT_EQ(sim(endless(name + "_whole") + stop).exit_code, 0);
    expectSameLog(name + "_whole", name);
  }

  // Every file a resumed run must reproduce (header.h5 holds the command
  // line's run.max_steps and output.dir, so it may differ).
  void expectSameLog(const std::string& a, const std::string& b) const {
    for (const char* name : {"stream.glog", "macro.csv", "final.h5", "result.ini"}) {
      const std::string bytes = readFile(dir_ / a / name);
      EXPECT_FALSE(bytes.empty()) << name;
      EXPECT_TRUE(bytes == readFile(dir_ / b / name)) << name << " differs between " << a << " and " << b;
    }
    std::vector<std::string> names_a, names_b;
    for (const auto& e : fs::directory_iterator(dir_ / a / "snapshots")) names_a.push_back(e.path().filename());
    for (const auto& e : fs::directory_iterator(dir_ / b / "snapshots")) names_b.push_back(e.path().filename());
    std::sort(names_a.begin(), names_a.end());
    std::sort(names_b.begin(), names_b.end());
    ASSERT_EQ(names_a, names_b) << "the same snapshots";
    EXPECT_GT(names_a.size(), 5u);
    for (const std::string& name : names_a)
      EXPECT_TRUE(readFile(dir_ / a / "snapshots" / name) == readFile(dir_ / b / "snapshots" / name)) << name;
  }

  static size_t countLines(const std::string& text) {
    return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  }

  inline static const fs::path packing_dir_ = grainlog::testing::fixtureSet("runlog") / "packing";
};

}  // namespace

TEST_F(RunLog, ResumeAfterAStopIsBitIdenticalInBothPhases) {
  ASSERT_EQ(sim(biaxial("whole")).exit_code, 0);
  ASSERT_EQ(sim(biaxial("split") + " --run.max_steps=9321").exit_code, 0);
  const Result resumed = sim("--resume " + out("split") + " --run.max_steps=100000000 --run.threads=2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameLog("whole", "split");

  // From a strain snapshot inside a block (blocks end only at step-cadence
  // snapshots, and after 64 samples): the block is rebuilt.
  const std::string sparse = "--output.snapshot_every_steps=1000000 --output.snapshot_every_eps1=1e-4";
  ASSERT_EQ(sim(biaxial("strain_whole", 200, sparse) + " --run.max_steps=16000").exit_code, 0);
  ASSERT_EQ(sim(biaxial("strain_split", 200, sparse) + " --run.max_steps=9321").exit_code, 0);
  ASSERT_EQ(sim("--resume " + out("strain_split") + " --run.max_steps=16000").exit_code, 0);
  expectSameLog("strain_whole", "strain_split");

  // In the preparation, from the gas: stop at 33333 and resume to 60000.
  const std::string prepare = std::string(kPrepare) + " --run.protocol=prepare --output.snapshot_every_steps=5000 ";
  ASSERT_EQ(sim(prepare + "--run.max_steps=60000 --output.dir=" + out("p_whole")).exit_code, 0);
  ASSERT_EQ(sim(prepare + "--run.max_steps=33333 --output.dir=" + out("p_split")).exit_code, 0);
  ASSERT_EQ(sim("--resume " + out("p_split") + " --run.max_steps=60000").exit_code, 0);
  expectSameLog("p_whole", "p_split");
}

namespace {

// Rewrites the log in `dir` as stream format 1 wrote it: 48-byte block
// headers with the run id's low 32 bits as tag, and the header saying so.
void toStreamFormatOne(const fs::path& dir) {
  namespace log = grainlog::log;
  log::RunHeader header = log::readRunHeader((dir / "header.h5").string());
  header.stream_format_version = {1, 1};
  log::writeRunHeader((dir / "header.h5").string(), header);
  const std::string stream = (dir / "stream.glog").string(), older = stream + ".format1";
  {
    log::BlockReader reader(stream);
    log::BlockWriter writer(older, log::streamTagOf(header.run_id, 1), 1);
    log::BlockInfo info;
    std::vector<uint8_t> payload;
    while (reader.next(info, payload)) writer.append(info.type, info.first_step, info.last_step, payload);
    ASSERT_EQ(reader.end().kind, log::StreamEnd::kClean) << reader.end().message;
  }
  fs::rename(older, stream);
}

}  // namespace

// A block carries the whole run id: a stream whose tags agree with the
// header's id in their low 32 bits only (a 1 in 2^32 chance for another
// run's stream in format 1) is another run's.
TEST_F(RunLog, ABlockWhoseIdAgreesInItsLow32BitsOnlyIsAnotherRuns) {
  namespace log = grainlog::log;
  ASSERT_EQ(sim(biaxial("run") + " --run.max_steps=3000").exit_code, 0);
  const std::string stream = (dir_ / "run" / "stream.glog").string();
  const uint64_t tag = log::streamTagOf(log::readRunHeader(out("run") + "/header.h5").run_id, 2);
  {
    log::BlockReader reader(stream);
    log::BlockWriter writer(stream + ".other", tag ^ (uint64_t{1} << 40), 2);
    log::BlockInfo info;
    std::vector<uint8_t> payload;
    while (reader.next(info, payload)) writer.append(info.type, info.first_step, info.last_step, payload);
  }
  fs::rename(stream + ".other", stream);
  const log::StreamEnd end = log::RunLogReader(out("run")).scan([](const log::BlockInfo&, const log::IntervalRecord&) {});
  EXPECT_EQ(end.kind, log::StreamEnd::kCorrupt);
  EXPECT_NE(end.message.find("of another run than"), std::string::npos) << end.message;
  EXPECT_EQ(end.offset, 0u);
}

// A log of stream format 1 reads as it did, and a run resumed from it goes
// on in format 1: the format-1 copy of a run stopped early, resumed, holds
// the bytes of the format-1 copy of the run made whole.
TEST_F(RunLog, AStreamOfFormatOneReadsAndResumesInItsFormat) {
  ASSERT_EQ(sim(biaxial("whole")).exit_code, 0);
  ASSERT_EQ(sim(biaxial("split") + " --run.max_steps=9321").exit_code, 0);
  const size_t format_two_bytes = fs::file_size(dir_ / "whole" / "stream.glog");
  toStreamFormatOne(dir_ / "whole");
  toStreamFormatOne(dir_ / "split");
  EXPECT_LT(fs::file_size(dir_ / "whole" / "stream.glog"), format_two_bytes);  // 4 bytes less a block
  const Result resumed = sim("--resume " + out("split") + " --run.max_steps=100000000");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameLog("whole", "split");
  grainlog::log::BlockReader reader((dir_ / "split" / "stream.glog").string());
  grainlog::log::BlockInfo info;
  std::vector<uint8_t> payload;
  size_t blocks = 0;
  for (; reader.next(info, payload); ++blocks) EXPECT_EQ(info.format_major, 1) << "block at " << info.offset;
  EXPECT_GT(blocks, 3u);
  const grainlog::log::RunLogReader log(out("split"));
  EXPECT_EQ(log.scan([](const grainlog::log::BlockInfo&, const grainlog::log::IntervalRecord&) {}).kind,
            grainlog::log::StreamEnd::kClean);
}

// The fast preparation's steering and the loading schedule keep no state
// of their own beyond what a snapshot holds: a steered preparation stopped
// mid-way, and a scheduled test stopped before and after its switch,
// resume to the uninterrupted runs' bytes. The schedule changes the rate
// where it says: 4e-4 per step to tau = 0.8 (2000 steps), 1e-4 after
// (12000 more), where a constant 1e-4 takes 20000.
TEST_F(RunLog, ASteeredPreparationAndAScheduledLoadingResumeBitIdentically) {
  const std::string prepare =
      std::string(kPrepare) + " --run.protocol=prepare --prepare.fire_alpha=0.001 --output.snapshot_every_steps=5000 ";
  ASSERT_EQ(sim(prepare + "--output.dir=" + out("p_whole")).exit_code, 0);
  const std::string whole = readFile(dir_ / "p_whole" / "result.ini");
  EXPECT_NE(whole.find("stop_reason = equilibrium"), std::string::npos) << whole;
  ASSERT_EQ(sim(prepare + "--run.max_steps=33333 --output.dir=" + out("p_split")).exit_code, 0);
  ASSERT_EQ(sim("--resume " + out("p_split") + " --run.max_steps=100000000").exit_code, 0);
  expectSameLog("p_whole", "p_split");

  const std::string schedule = " --biaxial.early_dsigma1=4e-4 --biaxial.early_until_tau=0.8";
  ASSERT_EQ(sim(biaxial("s_whole") + schedule).exit_code, 0);
  const std::string result = readFile(dir_ / "s_whole" / "result.ini");
  EXPECT_NE(result.find("final_step = 14000\n"), std::string::npos) << result;
  for (const char* stop : {"1500", "9321"}) {
    const std::string split = std::string("s_split_") + stop;
    ASSERT_EQ(sim(biaxial(split) + schedule + " --run.max_steps=" + stop).exit_code, 0);
    const Result resumed = sim("--resume " + out(split) + " --run.max_steps=100000000");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    expectSameLog("s_whole", split);
  }
}

// The minimal profile keeps every slip onset and macro row of the full log
// and drops the strain snapshots and most step snapshots: the same events,
// a fraction of the bytes, and it still resumes bit for bit.
TEST_F(RunLog, MinimalProfileKeepsTheStreamAndDropsTheSnapshots) {
  ASSERT_EQ(sim(biaxial("full")).exit_code, 0);
  const std::string minimal = " --output.profile=minimal";
  ASSERT_EQ(sim(biaxial("minimal", 200, "") + minimal).exit_code, 0);  // its own cadence: 100 T
  const Result events_full = reanalyze("events " + out("full"));
  const Result events_minimal = reanalyze("events " + out("minimal"));
  ASSERT_EQ(events_minimal.exit_code, 0) << events_minimal.output;
  EXPECT_GT(countLines(events_full.output), 100u);
  EXPECT_EQ(events_full.output, events_minimal.output) << "the same slip onsets";
  EXPECT_EQ(readFile(dir_ / "full" / "macro.csv"), readFile(dir_ / "minimal" / "macro.csv"));
  const auto snapshots = [&](const char* run) {
    size_t count = 0, bytes = 0;
    for (const auto& e : fs::directory_iterator(dir_ / run / "snapshots")) {
      ++count;
      bytes += fs::file_size(e.path());
    }
    return std::make_pair(count, bytes);
  };
  EXPECT_LT(snapshots("minimal").second * 20, snapshots("full").second);
  // An explicit step cadence wins over the profile's 100 T; strain snapshots stay off.
  ASSERT_EQ(sim(biaxial("min_whole", 200, "--output.snapshot_every_steps=3000") + minimal).exit_code, 0);
  ASSERT_EQ(sim(biaxial("min_split", 200, "--output.snapshot_every_steps=3000") + minimal + " --run.max_steps=9321")
                .exit_code,
            0);
  ASSERT_EQ(sim("--resume " + out("min_split") + " --run.max_steps=100000000").exit_code, 0);
  expectSameLog("min_whole", "min_split");
  EXPECT_LT(snapshots("min_whole").first, snapshots("full").first) << "no strain snapshots";
  EXPECT_NE(readFile(dir_ / "minimal" / "run.ini").find("profile = minimal"), std::string::npos);
}

// float32 strain snapshots: the same run (the encoding never feeds back),
// the step snapshots and the stream byte for byte, each strain snapshot's
// floats rounded to float32 and nothing else changed, fewer bytes; and a
// resume starts from the last exact snapshot and gives the same log.
TEST_F(RunLog, Float32StrainSnapshotsRoundOnlyTheStrainSnapshots) {
  const std::string float32 = " --output.strain_snapshot_precision=float32";
  ASSERT_EQ(sim(biaxial("f64")).exit_code, 0);
  ASSERT_EQ(sim(biaxial("f32") + float32).exit_code, 0);
  for (const char* name : {"stream.glog", "macro.csv", "final.h5"})
    EXPECT_TRUE(readFile(dir_ / "f64" / name) == readFile(dir_ / "f32" / name)) << name;
  const auto rounded = [](const std::vector<double>& v) {
    std::vector<double> out;
    for (double x : v) out.push_back(static_cast<double>(static_cast<float>(x)));
    return out;
  };
  size_t strain_snapshots = 0, exact_snapshots = 0, bytes64 = 0, bytes32 = 0;
  std::set<int64_t> exact_steps, float32_steps;
  for (const auto& e : fs::directory_iterator(dir_ / "f64" / "snapshots")) {
    const fs::path name = e.path().filename();
    const grainlog::log::StateRecord a = grainlog::log::readStateFile(e.path().string());
    const grainlog::log::StateRecord b = grainlog::log::readStateFile((dir_ / "f32" / "snapshots" / name).string());
    ASSERT_TRUE(a.exact) << name;
    (b.exact ? exact_steps : float32_steps).insert(b.step);
    if (b.exact) {
      ++exact_snapshots;
      EXPECT_TRUE(readFile(e.path()) == readFile(dir_ / "f32" / "snapshots" / name)) << name;
      continue;
    }
    ++strain_snapshots;
    bytes64 += fs::file_size(e.path());
    bytes32 += fs::file_size(dir_ / "f32" / "snapshots" / name);
    EXPECT_EQ(b.step, a.step);
    EXPECT_EQ(b.cell.h, a.cell.h) << "the cell stays exact";
    EXPECT_EQ(b.radius, a.radius);
    EXPECT_EQ(b.image_x, a.image_x);
    EXPECT_EQ(b.contact_key, a.contact_key);
    EXPECT_EQ(b.contact_flags, a.contact_flags);
    EXPECT_EQ(b.sx, rounded(a.sx)) << name;
    EXPECT_EQ(b.sy, rounded(a.sy)) << name;
    EXPECT_EQ(b.ux, rounded(a.ux)) << name;
    EXPECT_EQ(b.spin, rounded(a.spin)) << name;
    EXPECT_EQ(b.fx, rounded(a.fx)) << name;
    EXPECT_EQ(b.torque, rounded(a.torque)) << name;
    EXPECT_EQ(b.contact_ft, rounded(a.contact_ft)) << name;
    EXPECT_EQ(b.contact_fn, rounded(a.contact_fn)) << name;
    EXPECT_NE(b.sx, a.sx) << "rounding changed nothing: not float32?";
    EXPECT_TRUE(b.neighbor_sx.empty()) << "no resume reference in a float32 snapshot";
  }
  EXPECT_GT(strain_snapshots, 5u);
  EXPECT_GT(exact_snapshots, 3u) << "the step snapshots";
  // 100 grains: each file's fixed HDF5 overhead dilutes the saving (about
  // 40% of the bytes at N = 10000, docs/tradeoffs.md).
  EXPECT_LT(bytes32 * 10, bytes64 * 8) << bytes32 << " bytes against " << bytes64;

  // Stopped past a float32 snapshot that follows an exact one, before the
  // next exact one: the resume must start from the exact one.
  ASSERT_FALSE(exact_steps.empty()) << "no exact snapshot";
  const auto after_exact = std::find_if(float32_steps.begin(), float32_steps.end(),
                                        [&](int64_t step) { return step > *exact_steps.begin(); });
  ASSERT_NE(after_exact, float32_steps.end()) << "no float32 snapshot after an exact one";
  const int64_t float32_step = *after_exact;
  const auto next_exact = exact_steps.upper_bound(float32_step);
  const int64_t stop = next_exact == exact_steps.end() ? float32_step + 1 : (float32_step + *next_exact) / 2;
  ASSERT_GT(stop, float32_step);
  ASSERT_EQ(sim(biaxial("f32_split") + float32 + " --run.max_steps=" + std::to_string(stop)).exit_code, 0);
  const Result resumed = sim("--resume " + out("f32_split") + " --run.max_steps=100000000");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameLog("f32", "f32_split");
  const Result inspect = reanalyze("inspect " + out("f32"));
  EXPECT_EQ(inspect.exit_code, 0) << inspect.output;
  EXPECT_NE(inspect.output.find(", " + std::to_string(strain_snapshots) + " of them float32"), std::string::npos)
      << inspect.output;
  // A damaged snapshot is counted, not fatal, for inspect.
  char damaged_name[32];
  std::snprintf(damaged_name, sizeof damaged_name, "step_%012lld.h5", static_cast<long long>(float32_step));
  ASSERT_TRUE(fs::exists(dir_ / "f32_split" / "snapshots" / damaged_name)) << damaged_name;
  fs::resize_file(dir_ / "f32_split" / "snapshots" / damaged_name, 1000);
  const Result damaged = reanalyze("inspect " + out("f32_split"));
  EXPECT_EQ(damaged.exit_code, 0) << damaged.output;
  EXPECT_NE(damaged.output.find("1 UNREADABLE"), std::string::npos) << damaged.output;
}

// Killed at fixed moments, each an event of the run (the k-th snapshot it
// publishes, seen by inotify and followed at once by SIGKILL), and at the
// moment between header.h5 and stream.glog: the log stays readable and
// resumes to the uninterrupted run's bytes.
TEST_F(RunLog, KilledAtChosenMomentsStaysReadableAndResumesBitIdentically) {
  for (const size_t k : {size_t{1}, size_t{3}, size_t{5}}) {
    const std::string run = "killed_at_" + std::to_string(k);
    SCOPED_TRACE("killed at its snapshot " + std::to_string(k));
    const pid_t pid = startWriter(endless(run), run, k);
    ASSERT_GT(pid, 0) << "the run ended before publishing snapshot " << k << ": " << readFile(dir_ / (run + ".txt"));
    const int status = stopWriter(-pid, SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    ASSERT_FALSE(fs::exists(dir_ / run / "result.ini"));
    const Result inspect = reanalyze("inspect " + out(run));
    EXPECT_EQ(inspect.exit_code, 0) << inspect.output;
    EXPECT_NE(inspect.output.find("outcome        none: no process writes the run and it has no result.ini"),
              std::string::npos)
        << "a killed run's inspect says it has no outcome\n" << inspect.output;
    const Result macro = reanalyze("macro " + out(run));
    EXPECT_EQ(macro.exit_code, 0) << macro.output;
    expectResumesToTheUninterruptedBytes(run);
  }
  // Stopped after publishing header.h5 and before creating stream.glog.
  fs::create_directories(dir_ / "header_only");
  fs::copy_file(dir_ / "killed_at_1_whole" / "header.h5", dir_ / "header_only" / "header.h5");
  const Result resumed = sim("--resume " + out("header_only"));
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_NE(resumed.output.find("--overwrite"), std::string::npos) << resumed.output;
}

// A header copied in from another run (other grains) is refused, the log
// left as it was.
TEST_F(RunLog, ResumeRefusesAnotherRunsHeader) {
  ASSERT_EQ(sim(biaxial("run") + " --run.max_steps=12000").exit_code, 0);
  ASSERT_EQ(sim("--grains.count=60 --prepare.phi_initial=0.6 --prepare.inertial_number=0.1 --run.protocol=prepare "
                "--output.dir=" +
                out("other"))
                .exit_code,
            0);
  fs::copy_file(dir_ / "other" / "header.h5", dir_ / "run" / "header.h5", fs::copy_options::overwrite_existing);
  const std::string stream = readFile(dir_ / "run" / "stream.glog");
  const Result r = sim("--resume " + out("run") + " --run.max_steps=30000");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the header or the stream is another run's"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(dir_ / "run" / "stream.glog"), stream) << "a refused resume must not touch the log";
}

// Two runs of the same grains that differ in their loading: their run ids
// differ, and each part of one log (stream, snapshot) copied into the other
// is refused though the grains match.
TEST_F(RunLog, PartsOfAnotherRunOnTheSameGrainsAreRefused) {
  ASSERT_EQ(sim(biaxial("run") + " --run.max_steps=12000").exit_code, 0);
  ASSERT_EQ(sim(biaxial("other") + " --contact.mu=0.8 --run.max_steps=12000").exit_code, 0);
  const auto run_id = [&](const std::string& name) {
    return grainlog::log::RunLogReader((dir_ / name).string()).header().run_id;
  };
  ASSERT_EQ(run_id("run").size(), 16u);
  ASSERT_NE(run_id("run"), run_id("other"));
  EXPECT_EQ(grainlog::log::readStateFile((dir_ / "run" / "snapshots" / "step_000000009000.h5").string()).run_id,
            run_id("run"));

  // A copy of `run` as `name` with the other run's snapshot at `step`.
  const auto with_foreign_snapshot = [&](const std::string& name, const std::string& step) {
    fs::create_directories(dir_ / name);
    fs::copy(dir_ / "run", dir_ / name, fs::copy_options::recursive);
    fs::remove(dir_ / name / "writer.lock");
    const fs::path snapshot = dir_ / name / "snapshots" / ("step_" + step + ".h5");
    EXPECT_TRUE(fs::exists(snapshot));
    fs::copy_file(dir_ / "other" / "snapshots" / ("step_" + step + ".h5"), snapshot,
                  fs::copy_options::overwrite_existing);
    return snapshot;
  };

  // The other run's snapshot at the step the resume restarts from.
  with_foreign_snapshot("swapped_snapshot", "000000012000");
  const std::string stream = readFile(dir_ / "swapped_snapshot" / "stream.glog");
  Result r = sim("--resume " + out("swapped_snapshot") + " --run.max_steps=20000");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the snapshot or the header is another run's"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(dir_ / "swapped_snapshot" / "stream.glog"), stream) << "a refused resume must not touch the log";

  // The other run's snapshot earlier in the log, where a resume does not
  // restart from and an analysis reads: refused by both, naming the file.
  const fs::path earlier = with_foreign_snapshot("earlier_foreign", "000000003000");
  r = sim("--resume " + out("earlier_foreign") + " --run.max_steps=20000");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(earlier.string() + ": of run " + run_id("other") + ", not of"), std::string::npos)
      << r.output;
  std::error_code no_lock;
  fs::remove(dir_ / "earlier_foreign" / "writer.lock", no_lock);
  for (const std::string& command :
       {"multiscale " + out("earlier_foreign") + " --field stress-rate --states step:3000 --windows 3000 --out " +
            out("earlier.csv"),
        "export " + out("earlier_foreign") + " --snapshots all --format csv --out " + out("earlier_csv")}) {
    r = reanalyze(command);
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(earlier.string() + ": of run " + run_id("other") + ", not of "), std::string::npos)
        << command << "\n" << r.output;
    EXPECT_NE(r.output.find("the snapshot or the header is another run's"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out("earlier.csv")));

  // The other run's stream: every reader stops at its first block.
  fs::copy_file(dir_ / "other" / "stream.glog", dir_ / "run" / "stream.glog", fs::copy_options::overwrite_existing);
  for (const std::string command : {"inspect", "summarize"}) {
    r = reanalyze(command + " " + out("run") + (command == "summarize" ? " --out " + out("run.h5") : ""));
    EXPECT_EQ(r.exit_code, 1) << command << r.output;
    EXPECT_NE(r.output.find("stream.glog block at byte 0: of another run"), std::string::npos) << command << r.output;
  }
  r = sim("--resume " + out("run") + " --run.max_steps=20000");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the header or the stream is another run's"), std::string::npos) << r.output;
}

TEST_F(RunLog, ResumeRefusesChangesAndDamage) {
  ASSERT_EQ(sim(biaxial("run") + " --run.max_steps=12000").exit_code, 0);
  Result r = sim("--resume " + out("run") + " --contact.mu=0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("contact.mu"), std::string::npos) << r.output;
  r = sim("--resume " + out("nothing_here"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("nothing_here"), std::string::npos) << r.output;
  r = sim("--resume " + out("run"));  // its run.max_steps is reached
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("run.max_steps"), std::string::npos) << r.output;

  // A damaged stream is never cut back silently.
  const fs::path stream = dir_ / "run" / "stream.glog";
  std::string bytes = readFile(stream);
  bytes[bytes.size() / 3] ^= 0x20;
  std::ofstream(stream, std::ios::binary | std::ios::trunc) << bytes;
  r = sim("--resume " + out("run") + " --run.max_steps=30000");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("at byte"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(stream), bytes) << "a refused resume must not touch the log";
  r = reanalyze("inspect " + out("run"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("DAMAGED at byte"), std::string::npos) << r.output;
}

TEST_F(RunLog, AnExistingLogIsNeverOverwrittenUnlessAsked) {
  ASSERT_EQ(sim(biaxial("run") + " --run.max_steps=3000").exit_code, 0);
  const std::string stream = readFile(dir_ / "run" / "stream.glog");
  fs::remove(dir_ / "run" / "macro.csv");  // even without the engine's other files
  const Result again = sim(biaxial("run"));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(readFile(dir_ / "run" / "stream.glog"), stream);
  EXPECT_EQ(sim(biaxial("run") + " --overwrite --run.max_steps=6000").exit_code, 0);
  EXPECT_NE(readFile(dir_ / "run" / "stream.glog"), stream);
}

TEST_F(RunLog, ReanalyzeReadsEveryPart) {
  ASSERT_EQ(sim(biaxial("run")).exit_code, 0);
  const Result inspect = reanalyze("inspect " + out("run"));
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output;
  const size_t at = inspect.output.find("slip events");
  ASSERT_NE(at, std::string::npos) << inspect.output;
  const size_t events = std::stoul(inspect.output.substr(inspect.output.find_first_of("0123456789", at)));
  EXPECT_GT(events, 10u);
  EXPECT_NE(inspect.output.find("stream         complete"), std::string::npos);
  EXPECT_NE(inspect.output.find("B/event"), std::string::npos);
  EXPECT_NE(inspect.output.find("B/grain/snapshot"), std::string::npos);
  EXPECT_NE(inspect.output.find("dsigma1 = 0.0001"), std::string::npos) << "the config is shown";

  const Result macro = reanalyze("macro " + out("run"));
  EXPECT_EQ(macro.exit_code, 0);
  EXPECT_EQ(macro.output, readFile(dir_ / "run" / "macro.csv")) << "the same bytes as the engine's CSV";

  const Result all = reanalyze("events " + out("run"));
  ASSERT_EQ(all.exit_code, 0);
  EXPECT_EQ(all.output.substr(0, 15), "step,i,j,fn,ft\n");
  EXPECT_EQ(countLines(all.output), events + 1);
  const Result some = reanalyze("events " + out("run") + " --from-step 3000 --to-step 9000");
  ASSERT_EQ(some.exit_code, 0);
  EXPECT_LT(countLines(some.output), countLines(all.output));
  std::istringstream rows(some.output);
  std::string row;
  std::getline(rows, row);
  while (std::getline(rows, row)) {
    const long step = std::stol(row.substr(0, row.find(',')));
    EXPECT_GE(step, 3000);
    EXPECT_LE(step, 9000);
  }

  EXPECT_EQ(reanalyze("export " + out("run") + " --snapshots 0:6000 --format vtk --out " + out("vtk")).exit_code, 0);
  // Two series, so that a glyph of the grains never meets the contacts.
  EXPECT_NE(readFile(dir_ / "vtk" / "grains.pvd").find("grains_000000003000.vtu"), std::string::npos);
  EXPECT_EQ(readFile(dir_ / "vtk" / "grains.pvd").find("contacts_"), std::string::npos);
  EXPECT_NE(readFile(dir_ / "vtk" / "contacts.pvd").find("contacts_000000003000.vtu"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "vtk" / "grains_000000003000.vtu"));
  EXPECT_NE(readFile(dir_ / "vtk" / "contacts_000000003000.vtu").find("normal_force"), std::string::npos);
  EXPECT_EQ(reanalyze("export " + out("run") + " --snapshots all --format lammps-dump --out " + out("dump")).exit_code,
            0);
  const std::string dump = readFile(dir_ / "dump" / "dump.lammpsdump");
  size_t frames = 0;
  for (size_t at = dump.find("ITEM: TIMESTEP"); at != std::string::npos; at = dump.find("ITEM: TIMESTEP", at + 1))
    ++frames;
  EXPECT_EQ(frames, static_cast<size_t>(
                        std::distance(fs::directory_iterator(dir_ / "run" / "snapshots"), fs::directory_iterator{})));
  EXPECT_EQ(reanalyze("export " + out("run") + " --snapshots 3000:3000 --format csv --out " + out("csv")).exit_code, 0);
  EXPECT_EQ(countLines(readFile(dir_ / "csv" / "grains_000000003000.csv")), 101u);
  EXPECT_EQ(reanalyze("export " + out("run") + " --snapshots :9000 --format h5md --out " + out("h5md")).exit_code, 0);
  EXPECT_EQ(readFile(dir_ / "h5md" / "trajectory.h5md").substr(1, 3), "HDF");

  const Result bad_format = reanalyze("export " + out("run") + " --snapshots all --format xyz");
  EXPECT_EQ(bad_format.exit_code, 2);
  EXPECT_NE(bad_format.output.find("xyz"), std::string::npos);
  const Result bad_range = reanalyze("export " + out("run") + " --snapshots 9:x --format csv");
  EXPECT_EQ(bad_range.exit_code, 2);
  EXPECT_NE(bad_range.output.find("'x'"), std::string::npos) << bad_range.output;
  EXPECT_EQ(reanalyze("frobnicate " + out("run")).exit_code, 2);
  const Result not_a_log = reanalyze("inspect " + out("nowhere"));
  EXPECT_EQ(not_a_log.exit_code, 1);
  EXPECT_NE(not_a_log.output.find("nowhere"), std::string::npos);
}

TEST_F(RunLog, FollowingALiveLogReadsItWithoutDisturbingTheWriter) {
  ASSERT_EQ(sim(biaxial("quiet")).exit_code, 0);
  // Followed from its first published snapshot on (or, on a loaded machine,
  // from its end: the follower then reads the finished log).
  const pid_t pid = grainlog::testing::startInOwnGroup("exec " + std::string(GRAINLOG_SIM) + " " + biaxial("watched") +
                                                       " > /dev/null 2>&1");
  ASSERT_GT(pid, 0);
  int status = -1;
  bool ended = false;
  const bool there = grainlog::testing::waitForPublishedSnapshots(
      dir_ / "watched", 1, 600.0, [&] { return ended = ended || grainlog::testing::childEnded(pid, &status); });
  const Result follow_run = reanalyze("inspect " + out("watched") + " --follow --interval 0.02");
  if (!ended) ::waitpid(pid, &status, 0);
  ASSERT_TRUE(there) << "the run published no snapshot";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(follow_run.exit_code, 0) << follow_run.output;
  const std::string& follow = follow_run.output;
  EXPECT_NE(follow.find("step "), std::string::npos) << follow;
  EXPECT_NE(follow.find("stream         complete"), std::string::npos) << "the final report, once the run ended";
  expectSameLog("quiet", "watched");
}

TEST_F(RunLog, SlipOnsetsOfASampledStepGoInThatStepsBlock) {
  // A sample every step: every onset happens on a sampled step.
  const std::string args = biaxial("every", 1) + " --run.max_steps=16000";
  ASSERT_EQ(sim(args).exit_code, 0);
  const Result events = reanalyze("events " + out("every"));
  ASSERT_EQ(events.exit_code, 0) << events.output.substr(0, 2000);
  EXPECT_GT(countLines(events.output), 30u) << "the scene must have slip onsets";
  ASSERT_EQ(sim(biaxial("every_split", 1) + " --run.max_steps=9500").exit_code, 0);
  ASSERT_EQ(sim("--resume " + out("every_split") + " --run.max_steps=16000").exit_code, 0);
  for (const char* name : {"stream.glog", "macro.csv", "final.h5"})
    EXPECT_TRUE(readFile(dir_ / "every" / name) == readFile(dir_ / "every_split" / name)) << name;
}

// A run whose stop falls on a snapshot's step, resumed after it finished
// (or killed while writing final.h5 or result.ini): the resume asks the stop
// rule at the snapshot's step first, so it stops there too and every file
// stays what it was.
TEST_F(RunLog, ResumingAFinishedRunChangesNothing) {
  ASSERT_EQ(sim(biaxial("first")).exit_code, 0);
  const std::string result = readFile(dir_ / "first" / "result.ini");
  const size_t at = result.find("final_step = ");
  ASSERT_NE(at, std::string::npos) << result;
  const long final_step = std::stol(result.substr(at + 13));
  // The same run with a snapshot exactly at its last step.
  const std::string run = biaxial(
      "run", 200, "--output.snapshot_every_steps=" + std::to_string(final_step) + " --output.snapshot_every_eps1=2e-4");
  ASSERT_EQ(sim(run).exit_code, 0);
  char snapshot[32];
  std::snprintf(snapshot, sizeof snapshot, "step_%012ld.h5", final_step);
  ASSERT_TRUE(fs::exists(dir_ / "run" / "snapshots" / snapshot)) << "a snapshot at the last step";
  std::map<std::string, std::string> before;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "run"))
    if (e.is_regular_file() && e.path().filename() != "header.h5") before[e.path().string()] = readFile(e.path());
  const Result resumed = sim("--resume " + out("run"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const auto& [path, bytes] : before) EXPECT_TRUE(readFile(path) == bytes) << path << " changed";
  EXPECT_NE(readFile(dir_ / "run" / "result.ini").find("final_step = " + std::to_string(final_step) + "\n"),
            std::string::npos);

  // Killed after final.h5 was published but before result.ini: the resume
  // writes the same result.ini and changes nothing else.
  fs::remove(dir_ / "run" / "result.ini");
  ASSERT_EQ(sim("--resume " + out("run")).exit_code, 0);
  for (const auto& [path, bytes] : before) EXPECT_TRUE(readFile(path) == bytes) << path << " changed";
}

// A disk that fills while a snapshot is written: the run stops with exit 1
// and the cause named (HDF5 must not crash on the way out), and once there
// is room the log resumes to what the uninterrupted run writes. The full
// disk is a tiny tmpfs, mounted as root, or else in a user and mount
// namespace of the run's own (unshare -rm).
TEST_F(RunLog, AFullDiskStopsTheRunCleanlyAndItResumesIdentically) {
  const fs::path small = dir_ / "small";
  fs::create_directories(small);
  const std::string on_the_full_disk = "mount -t tmpfs -o size=300k tmpfs " + small.string() + " || exit 99; " +
                                       GRAINLOG_SIM + " " + biaxial("small/run") + " > " + out("full.txt") +
                                       " 2>&1; echo $? > " + out("full_rc.txt") + "; cp -r " +
                                       (small / "run").string() + " " + out("resumed") + "; umount " + small.string();
  const std::string shell = ::geteuid() == 0 ? "sh -c '" : "unshare -rm sh -c '";
  const int status = std::system((shell + on_the_full_disk + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 99)
      << "no tmpfs could be mounted, as root or in a user namespace (unshare -rm)";
  const std::string said = readFile(dir_ / "full.txt");
  EXPECT_EQ(readFile(dir_ / "full_rc.txt"), "1\n") << said;
  EXPECT_NE(said.find("No space left on device"), std::string::npos) << said;
  ASSERT_TRUE(fs::exists(dir_ / "resumed" / "header.h5"));
  const Result resumed = sim("--resume " + out("resumed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  ASSERT_EQ(sim(biaxial("reference")).exit_code, 0);
  expectSameLog("reference", "resumed");
}

// Ctrl-C or a scheduler's SIGTERM ends the run with the signal's status,
// after a line saying the log is resumable and how; the resume then writes
// what the uninterrupted run does.
TEST_F(RunLog, AnInterruptedRunSaysItIsResumableAndIs) {
  // Signalled once two snapshots are published: the first one's records
  // have then reached the stream, so there is a point to resume from.
  const pid_t pid = startWriter(endless("run"), "run", 2);
  ASSERT_GT(pid, 0) << readFile(dir_ / "run.txt");
  const int status = stopWriter(pid, SIGTERM);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "ended by the signal, as its shell reports 143";
  ASSERT_FALSE(fs::exists(dir_ / "run" / "result.ini"));
  const std::string said = readFile(dir_ / "run.txt");
  EXPECT_NE(said.find("is resumable"), std::string::npos) << said;
  EXPECT_NE(said.find("grainlog-sim --resume " + out("run")), std::string::npos) << said;
  expectResumesToTheUninterruptedBytes("run");
}

// One writer per run directory: a second start, a --resume or an
// --overwrite while a run is being written is refused with the writer's
// pid, and the live run's log comes out as if nothing had happened.
TEST_F(RunLog, ASecondWriterIsRefusedWhileARunIsWritten) {
  const std::string run = endless("live");
  const pid_t pid = startWriter(run, "live", 1);
  ASSERT_GT(pid, 0) << readFile(dir_ / "live.txt");
  const std::string meanwhile =
      std::string(GRAINLOG_SIM) + " --resume " + out("live") + " > " + out("resume.txt") + " 2>&1; echo $? > " +
      out("resume_rc.txt") + "; " + GRAINLOG_SIM + " " + run + " --overwrite > " + out("overwrite.txt") +
      " 2>&1; echo $? > " + out("overwrite_rc.txt") + "; " + GRAINLOG_REANALYZE + " inspect " + out("live") + " > " +
      out("inspect.txt") + " 2>&1; " + GRAINLOG_REANALYZE + " chi4 " + out("live") + " --out " + out("chi4") + " > " +
      out("chi4.txt") + " 2>&1; echo $? > " + out("chi4_rc.txt");
  std::system(meanwhile.c_str());
  ASSERT_FALSE(grainlog::testing::childEnded(pid)) << "the writer ran through the attempts";
  const int status = stopWriter(pid, SIGTERM);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  for (const char* attempt : {"resume", "overwrite"}) {
    const std::string said = readFile(dir_ / (std::string(attempt) + ".txt"));
    EXPECT_EQ(readFile(dir_ / (std::string(attempt) + "_rc.txt")), "2\n") << attempt << ": " << said;
    EXPECT_NE(said.find("being written by another process (pid " + std::to_string(pid) + ")"), std::string::npos)
        << attempt << ": " << said;
  }
  // Readers see the writer: inspect says so, the ensemble commands refuse.
  EXPECT_NE(readFile(dir_ / "inspect.txt").find("the run is being written (pid "), std::string::npos)
      << readFile(dir_ / "inspect.txt");
  EXPECT_EQ(readFile(dir_ / "chi4_rc.txt"), "2\n") << readFile(dir_ / "chi4.txt");
  EXPECT_NE(readFile(dir_ / "chi4.txt").find("still being written"), std::string::npos) << readFile(dir_ / "chi4.txt");
  expectResumesToTheUninterruptedBytes("live");
}

// Many simultaneous starts on fresh directories, two writers each: one
// runs, the other is refused, never both.
TEST_F(RunLog, SimultaneousStartsOnOneDirectoryLetOneWriterThrough) {
  std::string command = "(";
  for (int k = 0; k < 8; ++k)
    for (int w = 0; w < 2; ++w)
      command += " " + std::string(GRAINLOG_SIM) + " " + biaxial("race" + std::to_string(k)) + " > " +
                 out("race" + std::to_string(k) + "_" + std::to_string(w) + ".txt") + " 2>&1; echo $? > " +
                 out("race" + std::to_string(k) + "_" + std::to_string(w) + ".rc") + " &";
  command += " wait )";
  std::system(command.c_str());
  for (int k = 0; k < 8; ++k) {
    const std::string a = readFile(dir_ / ("race" + std::to_string(k) + "_0.rc"));
    const std::string b = readFile(dir_ / ("race" + std::to_string(k) + "_1.rc"));
    EXPECT_TRUE((a == "0\n" && b == "2\n") || (a == "2\n" && b == "0\n")) << "pair " << k << ": " << a << b;
  }
}

// Blocks whose steps go back behind the previous ones (what two writers on
// one log leave) are damage: readers stop there and name the offset, and a
// resume refuses to cut the log.
TEST_F(RunLog, BlocksWhoseStepsGoBackwardsAreDamageAtTheirOffset) {
  ASSERT_EQ(sim(biaxial("run")).exit_code, 0);
  const fs::path stream = dir_ / "run" / "stream.glog";
  const std::string bytes = readFile(stream);
  std::ofstream(stream, std::ios::binary | std::ios::app) << bytes;  // every block again, from step 0
  const Result inspected = reanalyze("inspect " + out("run"));
  EXPECT_NE(inspected.output.find("DAMAGED at byte " + std::to_string(bytes.size())), std::string::npos)
      << inspected.output;
  const Result events = reanalyze("events " + out("run") + " > " + out("events.csv"));
  EXPECT_EQ(events.exit_code, 1) << events.output;
  EXPECT_NE(events.output.find("go back behind the previous block"), std::string::npos) << events.output;
  const Result resumed = sim("--resume " + out("run"));
  EXPECT_NE(resumed.exit_code, 0);
  EXPECT_NE(resumed.output.find("not resuming"), std::string::npos) << resumed.output;
}

// Killed after header.h5 but before stream.glog: a resume says to start
// again, with the status that tells a campaign to do so (2, as for a log
// with no snapshot yet).
TEST_F(RunLog, ALogKilledWhileStartingAsksToBeStartedAgain) {
  ASSERT_EQ(sim(biaxial("run")).exit_code, 0);
  for (const char* name : {"stream.glog", "snapshots", "final.h5", "result.ini", "macro.csv"})
    fs::remove_all(dir_ / "run" / name);
  const Result r = sim("--resume " + out("run"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("start the run again with --overwrite"), std::string::npos) << r.output;
}
