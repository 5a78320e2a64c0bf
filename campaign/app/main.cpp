// grainlog-campaign: an ensemble of engine runs from one INI description,
// on a local process pool or as a Slurm job array.
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "grainlog/campaign/campaign_numbers.h"
#include "grainlog/campaign/campaign_spec.h"
#include "grainlog/campaign/config_drift.h"
#include "grainlog/campaign/process_pool.h"
#include "grainlog/campaign/run_plan.h"
#include "grainlog/campaign/run_task.h"
#include "grainlog/campaign/slurm_script.h"
#include "grainlog/log_format/text_file.h"
#include "grainlog/vocabulary/input_error.h"
#include "grainlog/vocabulary/installation.h"
#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace grainlog;
using namespace grainlog::campaign;

namespace {

constexpr int kExitOk = 0, kExitFailure = 1, kExitBadInput = 2;

const char* const kUsage =
    "Usage: grainlog-campaign CAMPAIGN.ini [--jobs N] [--retry-failed]   run every run not done yet\n"
    "       grainlog-campaign CAMPAIGN.ini --status                      the state of each run\n"
    "       grainlog-campaign CAMPAIGN.ini --slurm                       write OUTPUT/campaign.sbatch\n"
    "                                                     (and, with prepared_by, OUTPUT/submit.sh)\n"
    "       grainlog-campaign CAMPAIGN.ini --task K                      run K only (a Slurm array task)\n"
    "\n"
    "Runs an ensemble of grainlog-sim runs (groups of sizes and loading rates, one run per\n"
    "seed) into OUTPUT/GROUP/seed_SEED, with OUTPUT/manifest.csv listing them. Restarting\n"
    "a campaign skips finished runs and resumes killed ones from their logs. The file\n"
    "format is in examples/campaign_small.ini.\n\n";

struct Options {
  fs::path campaign_file;
  fs::path output;     // overrides campaign.output
  fs::path summaries;  // overrides campaign.summaries
  fs::path engine;
  fs::path reanalyzer;
  int jobs = 1;
  bool status = false, slurm = false, retry_failed = false;
  bool replan = false;  // --replan restart
  long long task = -1;
};

// The programs installed beside this one, unless the environment names others.
fs::path defaultEngine() {
  if (const char* env = std::getenv("GRAINLOG_SIM")) return env;
  return grainlog::companionProgram("grainlog-sim");
}

fs::path defaultReanalyzer() {
  if (const char* env = std::getenv("GRAINLOG_REANALYZE")) return env;
  return grainlog::companionProgram("grainlog-reanalyze");
}

Options parseOptions(int argc, char** argv) {
  po::options_description visible("Options");
  visible.add_options()("help,h", "print this help and exit")("version", "print the version and exit")("jobs", po::value<std::string>()->default_value("1"),
                                                              "runs at a time on this machine")(
      "retry-failed", "run again the runs that failed before")("status", "print the state of each run and exit")(
      "replan", po::value<std::string>(),
      "restart: start over the runs whose logs were made with another config than the file now plans (their logs "
      "and summaries are deleted); without it such runs stop the campaign, named with the keys")(
      "slurm", "write the Slurm job-array script OUTPUT/campaign.sbatch (with prepared_by groups, one more per such "
      "group and OUTPUT/submit.sh, which submits them in order) and exit")(
      "task", po::value<std::string>(), "run number K of the manifest only, then exit (what each array task runs)")(
      "output", po::value<std::string>(), "campaign folder (default: the file's campaign.output)")(
      "sim", po::value<std::string>(), "the grainlog-sim program (default: $GRAINLOG_SIM, else the one beside this program)")(
      "summaries", po::value<std::string>(), "folder of the run summaries (default: the file's campaign.summaries)")(
      "reanalyze", po::value<std::string>(),
      "the grainlog-reanalyze program that summarizes (default: $GRAINLOG_REANALYZE, else the one beside this "
      "program)");
  po::options_description all;
  all.add(visible).add_options()("campaign", po::value<std::string>());
  po::positional_options_description positional;
  positional.add("campaign", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(e.what());
  }
  if (vm.count("help")) {
    std::cout << kUsage << visible;
    std::exit(kExitOk);
  }
  if (vm.count("version")) {
    std::cout << versionLine("grainlog-campaign", GRAINLOG_VERSION_NUMBER, GRAINLOG_REVISION) << "\n";
    std::exit(kExitOk);
  }
  Options o;
  if (!vm.count("campaign")) throw InputError("give a campaign file (grainlog-campaign --help)");
  o.campaign_file = vm["campaign"].as<std::string>();
  o.jobs = static_cast<int>(numberOf("--jobs", "--jobs", vm["jobs"].as<std::string>()));
  o.status = vm.count("status") > 0;
  o.slurm = vm.count("slurm") > 0;
  o.retry_failed = vm.count("retry-failed") > 0;
  if (vm.count("task")) {
    o.task = static_cast<long long>(numberOf("--task", "--task", vm["task"].as<std::string>()));
  }
  if (vm.count("replan")) {
    if (vm["replan"].as<std::string>() != "restart")
      throw InputError(invalidValue("--replan", vm["replan"].as<std::string>(), "restart"));
    o.replan = true;
  }
  if (vm.count("output")) o.output = vm["output"].as<std::string>();
  if (vm.count("summaries")) o.summaries = vm["summaries"].as<std::string>();
  o.reanalyzer = vm.count("reanalyze") ? fs::path(vm["reanalyze"].as<std::string>()) : defaultReanalyzer();
  o.engine = vm.count("sim") ? fs::path(vm["sim"].as<std::string>()) : defaultEngine();
  if (o.status + o.slurm + (o.task >= 0) > 1) throw InputError("give at most one of --status, --slurm, --task");
  return o;
}

// Written to a temporary of this process's own and renamed (many array
// tasks publish the same files at once): a reader never sees half a file.
void publish(const fs::path& path, const std::string& text) {
  log::writeTextFile(path.string(), text);
}

// summary: yes, no, or empty when the campaign keeps none.
std::string statusCsv(const CampaignSpec& spec, const std::vector<PlannedRun>& runs) {
  std::string csv = "run,group,seed,state,dir,summary\n";
  for (const PlannedRun& r : runs) {
    const fs::path summary = summaryPath(spec, r);
    const bool drifted = !configDrift(spec, r).empty();
    csv += std::to_string(r.index) + "," + r.group->name + "," + std::to_string(r.seed) + "," + runProgress(spec, r) +
           (drifted ? " but made with another config than the file's" : "") + "," + r.dir.string() + "," +
           (summary.empty()       ? ""
            : fs::exists(summary) ? "yes"
                                  : "no") +
           "\n";
  }
  return csv;
}

int printStatus(const CampaignSpec& spec, const std::vector<PlannedRun>& runs) {
  const std::string csv = statusCsv(spec, runs);
  std::fputs(csv.c_str(), stdout);
  return kExitOk;
}

int writeSlurm(const CampaignSpec& spec, const Options& o, const std::vector<PlannedRun>& runs) {
  SlurmSettings s;
  s.campaign_program = fs::canonical("/proc/self/exe");
  s.campaign_file = fs::canonical(o.campaign_file);
  s.engine = fs::absolute(o.engine);
  s.reanalyzer = fs::absolute(o.reanalyzer);
  s.output = fs::absolute(spec.output);
  if (!spec.summaries.empty()) s.summaries = fs::absolute(spec.summaries);
  fs::create_directories(spec.output / "slurm");
  const std::vector<SlurmJob> jobs = slurmJobs(spec, s, runs);
  for (const SlurmJob& job : jobs) publish(spec.output / job.file, job.text);
  if (jobs.size() == 1) {
    const fs::path script = spec.output / jobs.front().file;
    std::printf("grainlog-campaign: wrote %s (%zu array tasks); submit it with: sbatch %s\n", script.c_str(),
                runs.size(), script.c_str());
    return kExitOk;
  }
  const fs::path submit = spec.output / "submit.sh";
  publish(submit, slurmSubmitScript(spec, s, jobs));
  std::printf("grainlog-campaign: wrote %zu job arrays (%zu array tasks) and %s; submit them with: bash %s\n",
              jobs.size(), runs.size(), submit.c_str(), submit.c_str());
  return kExitOk;
}

// Each group's engine keys, checked by the engine itself on the group's
// first run before anything runs: a bad key fails the campaign up front,
// named with its group, instead of every run of it at start.
void checkGroups(const CampaignSpec& spec, const Options& o, const std::vector<PlannedRun>& runs) {
  const fs::path scratch = spec.output / ("check.tmp-" + std::to_string(::getpid()));
  for (const RunGroup& group : spec.groups) {
    const auto first = std::find_if(runs.begin(), runs.end(), [&](const PlannedRun& r) { return r.group == &group; });
    if (first == runs.end()) continue;
    const std::string refusal = engineRefusal(o.engine, spec, *first, scratch);
    fs::remove(scratch);
    if (!refusal.empty()) throw InputError("[group." + group.name + "]: " + refusal);
  }
}

// The runs this pass works on whose logs were made with another config
// than the file plans now: refused, naming each run and key, or (--replan
// restart) started over, unless another process is working on one of them.
// A refusal comes before any file of the campaign changes.
void checkPlans(const CampaignSpec& spec, const Options& o, const std::vector<const PlannedRun*>& runs) {
  std::string described;
  std::vector<const PlannedRun*> drifted;
  for (const PlannedRun* r : runs) {
    const std::vector<ConfigDrift> drift = configDrift(spec, *r);
    if (drift.empty()) continue;
    drifted.push_back(r);
    described += "\n  run " + std::to_string(r->index) + " (" + r->dir.string() + "): " + describeDrift(drift);
  }
  if (drifted.empty()) return;
  if (!o.replan)
    throw InputError("runs whose logs were made with another config than the campaign file now plans:" + described +
                     "\nrestore the file, or give --replan restart to start those runs over");
  if (const std::string busy = startOver(spec, drifted); !busy.empty())
    throw InputError("--replan restart: runs that another process is working on are not started over (nothing was "
                     "removed):" + busy + "\nwait for it to finish, or stop it, and replan again");
  std::printf("grainlog-campaign: started over (--replan restart):%s\n", described.c_str());
}

// The runs this pass works on: the one of --task, or all of them.
std::vector<const PlannedRun*> runsOfThisPass(const Options& o, const std::vector<PlannedRun>& runs) {
  if (o.task >= static_cast<long long>(runs.size()))
    throw InputError(invalidValue("--task", std::to_string(o.task),
                                  "the campaign has runs 0 to " + std::to_string(runs.size() - 1)));
  std::vector<const PlannedRun*> touched;
  for (const PlannedRun& r : runs)
    if (o.task < 0 || r.index == static_cast<size_t>(o.task)) touched.push_back(&r);
  return touched;
}

int runOne(const CampaignSpec& spec, const Options& o, const std::vector<PlannedRun>& runs) {
  const PlannedRun& run = runs[static_cast<size_t>(o.task)];
  const TaskOutcome outcome = runTask(spec, run, {o.engine, o.reanalyzer, o.retry_failed});
  std::printf("grainlog-campaign: run %zu (%s): %s\n", run.index, run.dir.c_str(), taskOutcomeName(outcome));
  return outcome == TaskOutcome::kFailed || outcome == TaskOutcome::kInterrupted ||
                 outcome == TaskOutcome::kSummaryFailed
             ? kExitFailure
             : kExitOk;
}

int runAll(const CampaignSpec& spec, const Options& o, const std::vector<PlannedRun>& runs) {
  std::vector<size_t> todo;
  size_t done_before = 0;
  for (const PlannedRun& r : runs) {
    if (runComplete(spec, r))
      ++done_before;
    else
      todo.push_back(r.index);
  }
  std::printf("grainlog-campaign: %s: %zu runs, %zu done before, %zu to do, %d at a time\n", spec.name.c_str(),
              runs.size(), done_before, todo.size(), o.jobs);
  const bool terminal = ::isatty(STDOUT_FILENO);
  const auto start = std::chrono::steady_clock::now();
  size_t finished = 0, failed = 0, busy = 0;
  runInProcessPool(
      todo, o.jobs,
      [&](size_t k) {
        return static_cast<int>(runTask(spec, runs[k], {o.engine, o.reanalyzer, o.retry_failed}));
      },
      [&](size_t k, int code) {
        const auto outcome = static_cast<TaskOutcome>(code);
        const bool known = code >= 0 && code <= static_cast<int>(TaskOutcome::kSummaryFailed);
        ++finished;
        if (!known || outcome == TaskOutcome::kFailed || outcome == TaskOutcome::kSkippedFailed ||
            outcome == TaskOutcome::kInterrupted || outcome == TaskOutcome::kSummaryFailed)
          ++failed;
        if (known && outcome == TaskOutcome::kBusy) ++busy;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (terminal) std::printf("\r\033[K");
        std::printf("grainlog-campaign: run %zu (%s): %s\n", k, runs[k].dir.c_str(),
                    known ? taskOutcomeName(outcome) : "the task crashed");
        if (terminal && finished < todo.size())
          std::printf("grainlog-campaign: %zu/%zu finished, %zu not done, %.0f s, ETA %.0f s", finished, todo.size(),
                      failed + busy, seconds, seconds / finished * (todo.size() - finished));
        std::fflush(stdout);
      },
      // A run that can continue a preparation goes first whenever a worker
      // is free: a biaxial test alone, without the preparation it would
      // otherwise repeat.
      [&](size_t k) { return continuesPreparation(spec, runs[k]); });
  publish(spec.output / "status.csv", statusCsv(spec, runs));
  std::printf("grainlog-campaign: %zu of %zu runs done; %zu not done (see %s)\n",
              runs.size() - failed - busy - (todo.size() - finished), runs.size(), failed + busy,
              (spec.output / "status.csv").c_str());
  return failed + busy == 0 ? kExitOk : kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parseOptions(argc, argv);
    CampaignSpec spec = readCampaign(o.campaign_file);
    if (!o.output.empty()) spec.output = o.output;
    if (!o.summaries.empty()) spec.summaries = o.summaries;
    if (!o.status && !o.slurm && !fs::is_regular_file(o.engine))  // a cluster path need not exist here
      throw InputError(invalidValue("--sim", o.engine.string(), "no such program"));
    const std::vector<PlannedRun> runs = planRuns(spec);
    if (o.status) return printStatus(spec, runs);
    if (!o.slurm && !spec.summaries.empty() && !fs::is_regular_file(o.reanalyzer))
      throw InputError(
          invalidValue("--reanalyze", o.reanalyzer.string(), "no such program (campaign.summaries needs it)"));
    fs::create_directories(spec.output);
    if (fs::is_regular_file(o.engine)) checkGroups(spec, o, runs);
    if (!o.slurm) checkPlans(spec, o, runsOfThisPass(o, runs));
    publish(spec.output / "manifest.csv", manifestCsv(runs));
    if (o.slurm) return writeSlurm(spec, o, runs);
    if (o.task >= 0) return runOne(spec, o, runs);
    return runAll(spec, o, runs);
  } catch (const InputError& e) {
    std::fprintf(stderr, "grainlog-campaign: invalid input: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainlog-campaign: error: %s\n", e.what());
    return kExitFailure;
  }
}
