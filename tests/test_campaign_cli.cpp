// grainlog-campaign driven as a user drives it: a campaign that is killed
// and restarted loses nothing and repeats nothing; the Slurm script; bad
// campaign files; failed and busy runs. In the sanitizer suite the campaign
// runs under the sanitizers and the runs beneath it are the Release engine's
// (GRAINLOG_SIM, tests/CMakeLists.txt); the engine's own resume after a kill
// runs under them in RunLog.*, a continued preparation in PreparedRun.*.
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "grainlog/campaign/campaign_numbers.h"
#include "program_runner.h"
#include "published_files.h"

namespace fs = std::filesystem;
using grainlog::testing::readFile;
using grainlog::testing::Result;

namespace {

// Runs of 150 grains, prepared and loaded to tau = 2 in about 1.5 s each,
// with a snapshot every 3000 steps (so a kill leaves something to resume).
constexpr const char* kBase =
    "[grains]\ncount = 150\n"
    "[prepare]\nphi_initial = 0.6\ninertial_number = 0.1\n"
    "[biaxial]\nstop_tau = 2\n"
    "[output]\nmacro_every = 200\nsnapshot_every_steps = 3000\nsnapshot_every_eps1 = 2e-4\n";

class Campaign : public grainlog::testing::ScratchDirectory {
 protected:
  void SetUp() override {
    ScratchDirectory::SetUp();
    write("base.ini", kBase);
  }

  void writeCampaign(const std::string& name, const std::string& extra_group_keys = "", int samples = 2) const {
    write(name, "[campaign]\nname = tiny\nbase = base.ini\noutput = " + out("out") +
                    "\nfirst_seed = 7\n\n[group.a]\ngrains = 150\ndsigma1 = 2e-5\nsamples = " +
                    std::to_string(samples) + "\n" + extra_group_keys);
  }
  Result campaign(const std::string& args) const { return runProgram(GRAINLOG_CAMPAIGN, args); }

  // c.ini's one run made, then its group's dsigma1 changed in the file
  // (2e-5 -> 4e-5): the log no longer matches the plan.
  void runThenChangeTheRate() const {
    writeCampaign("c.ini", "", 1);
    ASSERT_EQ(campaign(out("c.ini")).exit_code, 0);
    std::string text = readFile(dir_ / "c.ini");
    text.replace(text.find("dsigma1 = 2e-5"), 14, "dsigma1 = 4e-5");
    write("c.ini", text);
  }

  // c.ini: campaign `name` (seeds from 7) of these groups (group()).
  void writeGroups(const std::string& name, const std::string& groups) const {
    write("c.ini",
          "[campaign]\nname = " + name + "\nbase = base.ini\noutput = " + out("out") + "\nfirst_seed = 7\n" + groups);
  }
  // A [group.NAME] of 150 grains.
  static std::string group(const std::string& name, const std::string& dsigma1, int samples,
                           const std::string& prepared_by = "") {
    return "\n[group." + name + "]\ngrains = 150\ndsigma1 = " + dsigma1 + "\nsamples = " + std::to_string(samples) +
           "\n" + (prepared_by.empty() ? "" : "prepared_by = " + prepared_by + "\n");
  }

  // The files a finished run must hold, the same bit for bit in both runs.
  void expectSameRun(const fs::path& a, const fs::path& b) const {
    for (const char* name : {"stream.glog", "macro.csv", "final.h5", "result.ini"}) {
      const std::string bytes = readFile(a / name);
      EXPECT_FALSE(bytes.empty()) << a / name;
      EXPECT_TRUE(bytes == readFile(b / name)) << name << " differs between " << a << " and " << b;
    }
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(a / "snapshots")) names.push_back(e.path().filename());
    EXPECT_GT(names.size(), 3u);
    for (const std::string& n : names) EXPECT_TRUE(readFile(a / "snapshots" / n) == readFile(b / "snapshots" / n)) << n;
  }
};

TEST_F(Campaign, KilledAndRestartedItSkipsTheDoneAndResumesTheKilled) {
  // Run 0 (group a) is a short run; run 1 (group b) is loaded a hundred
  // times slower and stopped by run.max_steps, about 7 s later: the window
  // in which the kill below must fall, seven times run 0's whole length.
  writeGroups("tiny", group("a", "2e-5", 1) + group("b", "2e-7", 1) +
                          "run.max_steps = 1500000\noutput.snapshot_every_steps = 30000\n");
  // The reference: the same campaign uninterrupted, elsewhere.
  const Result reference = campaign(out("c.ini") + " --jobs 2 --output " + out("reference"));
  ASSERT_EQ(reference.exit_code, 0) << reference.output;

  // One run at a time; the whole process group is killed once run 0 is done
  // and run 1 has published its first snapshot (events, seen by inotify;
  // every wait bounded). Should a starved test process send the kill after
  // run 1's end all the same, nothing was left to resume, and the campaign
  // is started afresh (at most five times).
  const fs::path run0 = dir_ / "out/a/seed_0007", run1 = dir_ / "out/b/seed_0007";
  bool killed_mid_run = false;
  for (int attempt = 0; attempt < 5 && !killed_mid_run; ++attempt) {
    fs::remove_all(dir_ / "out");
    const pid_t pid = grainlog::testing::startInOwnGroup("cd " + dir_.string() + " && exec " + GRAINLOG_CAMPAIGN +
                                                         " c.ini --jobs 1 > killed.txt 2>&1");
    ASSERT_GT(pid, 0);
    bool ended = false;
    auto campaign_ended = [&] { return ended = ended || grainlog::testing::childEnded(pid); };
    const bool there = grainlog::testing::waitForPublishedSnapshots(run1, 1, 600.0, campaign_ended);
    ::kill(-pid, SIGKILL);
    if (!ended) ::waitpid(pid, nullptr, 0);
    ASSERT_TRUE(there) << "run 1 published no snapshot";
    ASSERT_TRUE(fs::exists(run0 / "result.ini"));
    killed_mid_run = !fs::exists(run1 / "result.ini");
  }
  ASSERT_TRUE(killed_mid_run) << "every kill came after run 1's end";
  ASSERT_TRUE(fs::exists(run1 / "header.h5"));
  const auto run0_time = fs::last_write_time(run0 / "result.ini");

  const Result status = campaign(out("c.ini") + " --status");
  EXPECT_NE(status.output.find(",a,7,done,"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find(",b,7,started,"), std::string::npos) << status.output;

  const Result restarted = campaign(out("c.ini") + " --jobs 2");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  EXPECT_NE(restarted.output.find("2 runs, 1 done before, 1 to do"), std::string::npos) << restarted.output;
  EXPECT_EQ(fs::last_write_time(run0 / "result.ini"), run0_time) << "a finished run was run again";
  EXPECT_NE(readFile(dir_ / "out/b/seed_0007.out").find(" --resume "), std::string::npos)
      << "the killed run was not resumed from its log";
  expectSameRun(dir_ / "reference/a/seed_0007", run0);
  expectSameRun(dir_ / "reference/b/seed_0007", run1);
  EXPECT_NE(readFile(dir_ / "out/status.csv").find(",b,7,done,"), std::string::npos);

  const Result again = campaign(out("c.ini"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.output.find("2 done before, 0 to do"), std::string::npos) << again.output;
}

TEST_F(Campaign, ManifestListsEveryRunInOrder) {
  write("c.ini", "[campaign]\nname = m\nbase = base.ini\noutput = " + out("out") +
                     "\n[group.small]\ngrains = 1000\ndsigma1 = 1e-6\nsamples = 2\n"
                     "[group.fast]\ngrains = 2500\ndsigma1 = 5e-6\nsamples = 1\nbiaxial.stop_tau = 3\n");
  const Result r = campaign(out("c.ini") + " --slurm");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readFile(dir_ / "out/manifest.csv"),
            "run,group,grains,dsigma1,seed,dir\n"
            "0,small,1000,1e-06,1," +
                out("out") +
                "/small/seed_0001\n"
                "1,small,1000,1e-06,2," +
                out("out") +
                "/small/seed_0002\n"
                "2,fast,2500,5e-06,1," +
                out("out") + "/fast/seed_0001\n");
}

TEST_F(Campaign, SlurmScriptRunsOneTaskPerRun) {
  writeCampaign("c.ini", "", 3);
  std::string text = readFile(dir_ / "c.ini");
  write("c.ini", text + "[slurm]\ntime = 02:00:00\npartition = short\n");
  const Result r = campaign(out("c.ini") + " --slurm --sim /opt/grainlog/bin/grainlog-sim");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string script = readFile(dir_ / "out/campaign.sbatch");
  const std::string program = fs::canonical(GRAINLOG_CAMPAIGN).string();
  const std::string output = out("out");
  EXPECT_EQ(script,
            "#!/bin/bash\n"
            "# Campaign 'tiny': 3 runs, one Slurm array task each.\n"
            "# Submit: sbatch '" +
                output +
                "/campaign.sbatch'\n"
                "# Resubmitting skips finished runs and resumes killed ones from their logs.\n"
                "#SBATCH --job-name=grainlog-tiny\n"
                "#SBATCH --array=0-2\n"
                "#SBATCH --ntasks=1\n"
                "#SBATCH --cpus-per-task=1\n"
                "#SBATCH --output=" +
                output +
                "/slurm/task_%a.out\n"
                "#SBATCH --time=02:00:00\n"
                "#SBATCH --partition=short\n"
                "exec '" +
                program + "' '" + fs::canonical(dir_ / "c.ini").string() + "' --output '" + output +
                "' --sim '/opt/grainlog/bin/grainlog-sim' --task \"$SLURM_ARRAY_TASK_ID\"\n");
  EXPECT_TRUE(fs::is_directory(dir_ / "out/slurm")) << "sbatch does not create the --output folder";
  // What one array task runs: one run, skipped the second time.
  const Result task = campaign(out("c.ini") + " --task 2");
  EXPECT_EQ(task.exit_code, 0) << task.output;
  EXPECT_NE(task.output.find("seed_0009): completed"), std::string::npos) << task.output;
  EXPECT_FALSE(fs::exists(dir_ / "out/a/seed_0007")) << "--task ran another run";
  EXPECT_NE(campaign(out("c.ini") + " --task 2").output.find("already done"), std::string::npos);
  // With summaries, each array task summarizes its run where it ran.
  write("s.ini", text + "[slurm]\ntime = 02:00:00\n");
  std::string with_summaries = readFile(dir_ / "s.ini");
  with_summaries.replace(with_summaries.find("first_seed"), 0, "summaries = " + out("results") + "\n");
  write("s.ini", with_summaries);
  const Result s = campaign(out("s.ini") + " --slurm --sim /opt/grainlog/bin/grainlog-sim --reanalyze /opt/r");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_NE(readFile(dir_ / "out/campaign.sbatch").find(" --reanalyze '/opt/r' --summaries '" + out("results") + "'"),
            std::string::npos)
      << readFile(dir_ / "out/campaign.sbatch");
  const Result beyond = campaign(out("c.ini") + " --task 3");
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.output.find("--task"), std::string::npos) << beyond.output;
}

// With campaign.summaries each finished run is summarized where it ran;
// drop_snapshots then deletes its snapshots; a done run whose summary is
// missing is summarized the next time, and not run again.
TEST_F(Campaign, FinishedRunsAreSummarizedAndTheirSnapshotsDropped) {
  writeCampaign("c.ini", "", 2);
  std::string text = readFile(dir_ / "c.ini");
  text.replace(text.find("first_seed"), 0, "summaries = " + out("results") + "\ndrop_snapshots = true\n");
  write("c.ini", text);
  const Result r = campaign(out("c.ini") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* seed : {"seed_0007", "seed_0008"}) {
    const fs::path summary = dir_ / "results/a" / (std::string(seed) + ".h5");
    ASSERT_TRUE(fs::exists(summary)) << summary;
    EXPECT_LT(fs::file_size(summary), 200000u);
    EXPECT_TRUE(fs::is_empty(dir_ / "out/a" / seed / "snapshots")) << "snapshots kept";
    EXPECT_TRUE(fs::exists(dir_ / "out/a" / seed / "stream.glog"));
  }
  EXPECT_NE(readFile(dir_ / "out/status.csv").find(",done," + out("out/a/seed_0007") + ",yes"), std::string::npos)
      << readFile(dir_ / "out/status.csv");
  // The summary stands in for the dropped snapshots.
  const Result macro = runProgram(GRAINLOG_REANALYZE, "compare " + out("results/a/seed_0007.h5") + " " +
                                                          out("results/a/seed_0008.h5") + " --out " + out("cmp"));
  EXPECT_EQ(macro.exit_code, 0) << macro.output;
  EXPECT_NE(readFile(dir_ / "cmp/compare_summary.csv").find("seed_0008"), std::string::npos);

  // Killed at the summary's rename: the complete summary under its
  // temporary's name (which every ensemble command refuses).
  const auto finished = fs::last_write_time(dir_ / "out/a/seed_0007/result.ini");
  fs::rename(dir_ / "results/a/seed_0007.h5", dir_ / "results/a/seed_0007.h5.tmp-4242");
  const Result status = campaign(out("c.ini") + " --status");
  EXPECT_NE(status.output.find("seed_0007,no"), std::string::npos) << status.output;
  const Result again = campaign(out("c.ini"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("1 done before, 1 to do"), std::string::npos) << again.output;
  EXPECT_TRUE(fs::exists(dir_ / "results/a/seed_0007.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "results/a/seed_0007.h5.tmp-4242")) << "the interrupted summary's temporary is left";
  EXPECT_EQ(fs::last_write_time(dir_ / "out/a/seed_0007/result.ini"), finished) << "the run was run again";

  // Killed after the summary was published, while its snapshots were being
  // dropped: --status says so, and the next pass finishes the drop.
  write("out/a/seed_0008/snapshots/step_000000003000.h5", "a snapshot left behind");
  const Result halfway = campaign(out("c.ini") + " --status");
  EXPECT_NE(halfway.output.find(",8,summarized but snapshots not dropped,"), std::string::npos) << halfway.output;
  const Result finish = campaign(out("c.ini"));
  ASSERT_EQ(finish.exit_code, 0) << finish.output;
  EXPECT_NE(finish.output.find("1 done before, 1 to do"), std::string::npos) << finish.output;
  EXPECT_TRUE(fs::is_empty(dir_ / "out/a/seed_0008/snapshots"));
  EXPECT_NE(campaign(out("c.ini") + " --status").output.find(",8,done,"), std::string::npos);

  std::string bad = text;
  bad.replace(bad.find("drop_snapshots = true"), 21, "drop_snapshots = yes");
  write("bad.ini", bad);
  const Result refused = campaign(out("bad.ini"));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("campaign.drop_snapshots = yes"), std::string::npos) << refused.output;
}

// Keys the engine refuses fail the campaign up front, named with their
// group, before any run starts.
TEST_F(Campaign, EngineKeysAreCheckedByTheEngineBeforeAnythingRuns) {
  for (const char* bad : {"contact.mu = -1\n", "contact.colour = red\n", "biaxial.control = sideways\n"}) {
    writeCampaign("c.ini", bad, 1);
    const Result r = campaign(out("c.ini"));
    EXPECT_EQ(r.exit_code, 2) << bad << r.output;
    EXPECT_NE(r.output.find("[group.a]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out/a/seed_0007")) << "nothing ran";
  }
  const std::pair<const char*, const char*> campaign_keys[] = {{"samples = 1000000000", "must be in [1, 1000000]: runs a group"},
                                                               {"samples = 1e9", "not an integer"}};
  for (const auto& [line, message] : campaign_keys) {
    write("s.ini", "[campaign]\nname = s\nbase = base.ini\noutput = " + out("out") +
                       "\n[group.a]\ngrains = 100\ndsigma1 = 1e-4\n" + line + "\n");
    const Result r = campaign(out("s.ini"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
  write("f.ini", "[campaign]\nname = f\nbase = base.ini\noutput = " + out("out") +
                     "\nfirst_seed = 9223372036854775807\n[group.a]\ngrains = 100\ndsigma1 = 1e-4\nsamples = 2\n");
  EXPECT_EQ(campaign(out("f.ini")).exit_code, 2);
  writeCampaign("c.ini", "", 1);
  const Result negative = campaign(out("c.ini") + " --task -1");
  EXPECT_EQ(negative.exit_code, 2) << negative.output;
  EXPECT_NE(negative.output.find("--task"), std::string::npos) << negative.output;
}

TEST_F(Campaign, AFailedRunIsReportedSkippedAndRetriedOnlyWhenAsked) {
  writeCampaign("c.ini", "prepare.max_steps = 10\n", 1);  // valid keys, but no equilibrium in 10 steps
  const Result first = campaign(out("c.ini"));
  EXPECT_EQ(first.exit_code, 1) << first.output;
  EXPECT_NE(first.output.find("failed"), std::string::npos) << first.output;
  EXPECT_NE(readFile(dir_ / "out/a/seed_0007.out").find("prepare.max_steps"), std::string::npos)
      << "the engine's own message is kept beside the run";
  const Result second = campaign(out("c.ini"));
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_NE(second.output.find("failed before"), std::string::npos) << second.output;
  writeCampaign("c.ini", "", 1);  // fixed: now it runs
  EXPECT_EQ(campaign(out("c.ini")).exit_code, 1) << "still skipped without --retry-failed";
  const Result retried = campaign(out("c.ini") + " --retry-failed");
  EXPECT_EQ(retried.exit_code, 0) << retried.output;
  EXPECT_TRUE(fs::exists(dir_ / "out/a/seed_0007/result.ini"));
  EXPECT_FALSE(fs::exists(dir_ / "out/a/seed_0007.failed"));
}

TEST_F(Campaign, ARunBeingWorkedOnElsewhereIsLeftAlone) {
  writeCampaign("c.ini", "", 1);
  fs::create_directories(dir_ / "out/a");
  // flock(1) holds the run's lock as another campaign's task would.
  const Result r =
      runProgram("flock", out("out/a/seed_0007.lock") + " " + GRAINLOG_CAMPAIGN + " " + out("c.ini") + " --task 0");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("being run by another process"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out/a/seed_0007/header.h5"));
}

// prepared_by: a run whose source has its prepared.h5 continues it; one
// that starts before prepares the same packing itself. Either way the same
// test: the same outcome and final state, bit for bit.
TEST_F(Campaign, AGroupPreparedByAnotherContinuesItsPreparations) {
  writeGroups("paired", group("fast", "1e-4", 2, "slow") + group("slow", "2e-5", 2));
  // One run at a time, in the file's order: the fast runs start before any
  // slow one is prepared.
  Result r = campaign(out("c.ini") + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path fast = dir_ / "out/fast/seed_0008";
  EXPECT_EQ(readFile(fast / "run.ini").find("from_run"), std::string::npos) << "it prepared itself";
  fs::rename(fast, dir_ / "self_prepared");
  fs::remove(dir_ / "out/fast/seed_0008.out");

  // Started again, it finds seed 8's slow run prepared.
  r = campaign(out("c.ini") + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 done before, 1 to do"), std::string::npos) << r.output;
  EXPECT_NE(readFile(fast / "run.ini").find("from_run = " + out("out/slow/seed_0008")), std::string::npos);
  EXPECT_FALSE(fs::exists(fast / "snapshots" / "step_000000000000.h5")) << "no preparation of its own";
  for (const char* name : {"result.ini", "final.h5"})
    EXPECT_TRUE(readFile(fast / name) == readFile(dir_ / "self_prepared" / name)) << name;

  r = campaign(out("c.ini") + " --jobs 1");
  EXPECT_EQ(r.exit_code, 0) << r.output << "\n(a continued run is the plan's run)";
  EXPECT_NE(r.output.find("4 done before"), std::string::npos) << r.output;
}

// On Slurm a prepared_by group is an array of its own, each task waiting
// (aftercorr) for the run it continues. Submitted through a stand-in
// sbatch that runs each array's tasks in turn, as a cluster honouring the
// dependency would, every continuing run continues its source.
TEST_F(Campaign, OnSlurmAContinuingRunWaitsForTheRunItContinues) {
  writeGroups("paired", group("fast", "1e-4", 2, "slow") + group("slow", "2e-5", 3) + group("other", "3e-5", 1));
  const Result r = campaign(out("c.ini") + " --slurm");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("submit them with: bash " + out("out") + "/submit.sh"), std::string::npos) << r.output;
  // Runs 0-1 are fast (seeds 7, 8), 2-4 slow, 5 other.
  const std::string first = readFile(dir_ / "out/campaign.sbatch"), fast = readFile(dir_ / "out/campaign_fast.sbatch");
  EXPECT_NE(first.find("#SBATCH --array=2-5\n"), std::string::npos) << first;
  EXPECT_NE(fast.find("#SBATCH --array=2-3\n"), std::string::npos) << fast;
  EXPECT_NE(fast.find("continuing=([2]=0 [3]=1)\n"), std::string::npos) << fast;
  EXPECT_NE(readFile(dir_ / "out/submit.sh")
                .find("sbatch --dependency=aftercorr:\"$first\" '" + out("out") + "/campaign_fast.sbatch'"),
            std::string::npos);

  fs::create_directories(dir_ / "bin");
  write("bin/sbatch",
        "#!/bin/bash\n"
        "echo \"$*\" >> " +
            out("sbatch_calls") +
            "\n"
            "script=${@: -1}\n"
            "list=$(sed -n 's/^#SBATCH --array=//p' \"$script\")\n"
            "output=$(sed -n 's/^#SBATCH --output=//p' \"$script\")\n"
            "for part in ${list//,/ }; do\n"
            "  for ((k = ${part%-*}; k <= ${part#*-}; k++)); do\n"
            "    SLURM_ARRAY_TASK_ID=$k bash \"$script\" > \"${output//%a/$k}\" 2>&1 || exit 1\n"
            "  done\n"
            "done\n"
            "echo '4242;cluster'\n");
  fs::permissions(dir_ / "bin/sbatch", fs::perms::owner_all);
  const Result submitted =
      runProgram("/usr/bin/env", "PATH=" + out("bin") + ":/usr/bin:/bin bash " + out("out/submit.sh"));
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  EXPECT_NE(readFile(dir_ / "sbatch_calls").find("--dependency=aftercorr:4242 " + out("out") + "/campaign_fast.sbatch"),
            std::string::npos)
      << readFile(dir_ / "sbatch_calls");
  for (const char* seed : {"seed_0007", "seed_0008"}) {
    const fs::path run = dir_ / "out/fast" / seed;
    EXPECT_NE(readFile(run / "run.ini").find("from_run = " + out("out/slow/") + seed), std::string::npos) << seed;
    EXPECT_TRUE(fs::exists(run / "result.ini")) << seed;
  }
  EXPECT_NE(readFile(dir_ / "out/slurm/fast_after_task_3.out").find("fast/seed_0008): completed"), std::string::npos)
      << "task 3 of the fast array ran the run continuing run 3 (slow, seed 8)";
  const Result status = campaign(out("c.ini") + " --status");
  size_t done = 0;
  for (size_t at = status.output.find(",done,"); at != std::string::npos; at = status.output.find(",done,", at + 1))
    ++done;
  EXPECT_EQ(done, 6u) << status.output;
}

// Whenever a worker is free, a run whose source has just been prepared
// goes before the runs planned ahead of it.
TEST_F(Campaign, ARunThatCanContinueAPreparationGoesFirst) {
  writeGroups("order", group("slow", "2e-5", 2) + group("other", "3e-5", 1) + group("fast", "1e-4", 2, "slow"));
  const Result r = campaign(out("c.ini") + " --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> order;
  for (size_t at = r.output.find("): completed"); at != std::string::npos; at = r.output.find("): completed", at + 1)) {
    const size_t start = r.output.rfind(out("out") + "/", at) + out("out").size() + 1;
    order.push_back(r.output.substr(start, at - start));
  }
  EXPECT_EQ(order, (std::vector<std::string>{"slow/seed_0007", "fast/seed_0007", "slow/seed_0008", "fast/seed_0008",
                                             "other/seed_0007"}))
      << r.output;
  for (const char* run : {"fast/seed_0007", "fast/seed_0008"})
    EXPECT_NE(readFile(dir_ / "out" / run / "run.ini").find("from_run"), std::string::npos) << run;
}

TEST_F(Campaign, BadCampaignFilesNameTheKeyAndTheValue) {
  const std::string head = "[campaign]\nname = t\nbase = base.ini\noutput = " + out("out") + "\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 0\n", "group.a.samples"},
      {head + "[group.a]\ngrains = many\ndsigma1 = 1e-6\nsamples = 2\n", "group.a.grains = many"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = -1e-6\nsamples = 2\n", "group.a.dsigma1"},
      {head + "[group.a]\ngrains = 100\nsamples = 2\n", "group.a.dsigma1"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\ncolour = red\n", "group.a.colour"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\noutput.dir = x\n", "group.a.output.dir"},
      {head + "[group.a b]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\n", "group.a b"},
      {head, "no [group.NAME]"},
      {"[campaign]\nname = t\nbase = missing.ini\noutput = o\n[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 1\n",
       "missing.ini"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\n[slurm]\nnodes = 4\n", "slurm.nodes"},
      {head + "[campaign]\nname = u\n", "campaign.name"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\nprepared_by = b\n", "group.a.prepared_by = b"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\nprepared_by = a\n", "group.a.prepared_by = a"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\n[group.b]\ngrains = 200\ndsigma1 = 5e-6\n"
              "samples = 2\nprepared_by = a\n",
       "this one's 200"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\n[group.b]\ngrains = 100\ndsigma1 = 5e-6\n"
              "samples = 3\nprepared_by = a\n",
       "group.b.prepared_by = a"},
      {head + "[group.a]\ngrains = 100\ndsigma1 = 1e-6\nsamples = 2\ngrains.from_run = x\n", "prepared_by"},
  };
  for (const auto& [text, expected] : cases) {
    write("bad.ini", text);
    const Result r = campaign(out("bad.ini"));
    EXPECT_EQ(r.exit_code, 2) << text << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << text << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "a refused campaign wrote something";
  }
  EXPECT_EQ(campaign(out("nothing.ini")).exit_code, 2);
  writeCampaign("c.ini");
  EXPECT_EQ(campaign(out("c.ini") + " --jobs 0").exit_code, 2);
}

}  // namespace

// Many array tasks start at once and each publishes the manifest: every
// one of them must succeed (each writes through a temporary of its own).
TEST_F(Campaign, ManyProcessesPublishTheManifestAtOnce) {
  writeCampaign("c.ini", "", 3);
  std::string command = "(";
  for (int k = 0; k < 24; ++k)
    command += " " + std::string(GRAINLOG_CAMPAIGN) + " " + out("c.ini") + " --slurm > " +
               out(std::to_string(k) + ".txt") + " 2>&1; echo $? > " + out(std::to_string(k) + ".rc") + " &";
  command += " wait )";
  std::system(command.c_str());
  for (int k = 0; k < 24; ++k)
    EXPECT_EQ(readFile(dir_ / (std::to_string(k) + ".rc")), "0\n") << readFile(dir_ / (std::to_string(k) + ".txt"));
  for (const auto& e : fs::directory_iterator(dir_ / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  EXPECT_NE(readFile(dir_ / "out/manifest.csv").find("2,a,150,2e-05,9,"), std::string::npos);
}

// A group's rate changed after its runs were made: the campaign stops,
// naming the run, the key and both values, and --status says which runs;
// --replan restart starts them over with the file's config.
TEST_F(Campaign, AChangedPlanIsRefusedUntilReplanned) {
  runThenChangeTheRate();
  const std::string manifest = readFile(dir_ / "out/manifest.csv");
  const Result refused = campaign(out("c.ini"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_EQ(readFile(dir_ / "out/manifest.csv"), manifest) << "a refused pass changes no file of the campaign";
  EXPECT_NE(refused.output.find("run 0 (" + out("out/a/seed_0007") +
                                "): biaxial.dsigma1 = 2e-05 in the log, 4e-05 in the campaign file"),
            std::string::npos)
      << refused.output;
  EXPECT_NE(refused.output.find("--replan restart"), std::string::npos) << refused.output;
  EXPECT_NE(readFile(dir_ / "out/a/seed_0007/result.ini").find("stop_reason"), std::string::npos)
      << "a refused campaign leaves the runs alone";
  EXPECT_NE(campaign(out("c.ini") + " --status").output.find("made with another config than the file's"),
            std::string::npos);
  EXPECT_EQ(campaign(out("c.ini") + " --task 0").exit_code, 2) << "an array task checks its run too";
  const Result replanned = campaign(out("c.ini") + " --replan restart");
  ASSERT_EQ(replanned.exit_code, 0) << replanned.output;
  EXPECT_NE(replanned.output.find("started over (--replan restart)"), std::string::npos) << replanned.output;
  EXPECT_NE(readFile(dir_ / "out/a/seed_0007/run.ini").find("dsigma1 = 4e-05"), std::string::npos);
  EXPECT_EQ(campaign(out("c.ini")).exit_code, 0) << "the plan and the logs agree again";
}

// --replan restart never deletes a run that another process is working on
// (flock(1) holds its lock, as a campaign running it does): refused, naming
// the run, and nothing removed, the manifest included.
TEST_F(Campaign, AReplanLeavesARunBeingWorkedOnAlone) {
  runThenChangeTheRate();
  const std::string manifest = readFile(dir_ / "out/manifest.csv");
  const std::string stream = readFile(dir_ / "out/a/seed_0007/stream.glog");
  const Result r = runProgram("flock", out("out/a/seed_0007.lock") + " " + GRAINLOG_CAMPAIGN + " " + out("c.ini") +
                                           " --replan restart");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run 0 (" + out("out/a/seed_0007") + "): being run by another process"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("nothing was removed"), std::string::npos) << r.output;
  EXPECT_TRUE(readFile(dir_ / "out/a/seed_0007/stream.glog") == stream) << "the run's log is intact";
  EXPECT_TRUE(fs::exists(dir_ / "out/a/seed_0007/result.ini"));
  EXPECT_EQ(readFile(dir_ / "out/manifest.csv"), manifest);
  const Result unheld = campaign(out("c.ini") + " --replan restart");
  ASSERT_EQ(unheld.exit_code, 0) << "once no one holds it, it is started over\n" << unheld.output;
  EXPECT_NE(readFile(dir_ / "out/a/seed_0007/run.ini").find("dsigma1 = 4e-05"), std::string::npos);
}

// Drift is a change that makes another run: the macro interval (it moves
// the inertial-number stop rule) is one, a cap on the steps is not.
TEST_F(Campaign, DriftIsAChangeThatMakesAnotherRun) {
  writeCampaign("c.ini", "", 1);
  ASSERT_EQ(campaign(out("c.ini")).exit_code, 0);
  write("base.ini", std::string(kBase) + "[run]\nmax_steps = 90000000\n");
  const Result capped = campaign(out("c.ini"));
  EXPECT_EQ(capped.exit_code, 0) << "run.max_steps makes the same run\n" << capped.output;
  std::string text = kBase;
  text.replace(text.find("macro_every = 200"), 17, "macro_every = 100");
  write("base.ini", text);
  const Result resampled = campaign(out("c.ini"));
  EXPECT_EQ(resampled.exit_code, 2) << resampled.output;
  EXPECT_NE(resampled.output.find("output.macro_every = 200 in the log, 100 in the campaign file"), std::string::npos)
      << resampled.output;
}

// Every number of a campaign file and of the command line has its range in
// one place (campaign/include/grainlog/campaign/campaign_numbers.h): fed nan,
// inf, 0, a negative and a huge value, the campaign refuses (exit 2, before
// it runs anything) exactly the values its row refuses, naming the key and
// the value; a value its row takes plans (--status).
TEST_F(Campaign, EveryNumberRefusesWhatItsRangeRefuses) {
  using grainlog::campaign::CampaignNumber;
  for (const CampaignNumber& row : grainlog::campaign::kCampaignNumbers) {
    const bool integer = row.kind == grainlog::KeyKind::kInteger;
    const std::vector<std::string> texts = integer ? std::vector<std::string>{"0", "-1", "1000000000000000000"}
                                                   : std::vector<std::string>{"nan", "inf", "-inf", "0", "-1", "1e300"};
    const std::string name = row.name;
    for (const std::string& text : texts) {
      std::string campaign_key = name, groups = "[group.a]\ngrains = 100\ndsigma1 = 1e-4\nsamples = 1\n",
                  head = "", args = out("n.ini") + " --status";
      if (name.rfind("campaign.", 0) == 0) {
        head = name.substr(9) + " = " + text + "\n";
      } else if (name.rfind("group.", 0) == 0) {
        const std::string key = name.substr(6);
        campaign_key = "group.a." + key;
        groups.replace(groups.find(key + " = "), groups.find('\n', groups.find(key + " = ")) - groups.find(key + " = "),
                       key + " = " + text);
      } else {
        args = out("n.ini") + " " + name + " " + text;
      }
      write("n.ini", "[campaign]\nname = n\nbase = base.ini\noutput = " + out("out") + "\n" + head + groups);
      const double value = std::strtod(text.c_str(), nullptr);
      const std::string named = campaign_key + " = " + text + ": ";
      if (grainlog::numberProblem(row.kind, row.check, value)) {
        const Result r = campaign(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << args << "\n" << r.output;
      } else if (name.rfind("--", 0) != 0) {
        const Result r = campaign(args);  // --status plans, runs nothing
        EXPECT_EQ(r.output.find(named), std::string::npos) << args << " refused a value its range takes\n" << r.output;
      }
    }
  }
}
