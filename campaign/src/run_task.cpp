#include "grainlog/campaign/run_task.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "grainlog/log_format/writer_lock.h"

extern char** environ;

namespace grainlog::campaign {

namespace fs = std::filesystem;

namespace {

// The engine's exit status for invalid input; a resume gives it when the
// log has no snapshot yet.
constexpr int kEngineBadInput = 2;

fs::path beside(const PlannedRun& run, const char* suffix) {
  return run.dir.parent_path() / (run.dir.filename().string() + suffix);
}

// The run's lock: an exclusive flock on SEED.lock, not closed on exec, so
// that the engine holds it too and it lasts as long as either process.
class RunLock {
 public:
  explicit RunLock(const fs::path& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT, 0644)) {
    if (fd_ < 0) throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~RunLock() { ::close(fd_); }
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_;
  bool held_ = false;
};

// Runs `engine` (grainlog-sim or grainlog-reanalyze) with `args`, its
// output appended to `console`; returns its exit status (128 + signal if it
// was killed).
int runEngine(const fs::path& engine, const std::vector<std::string>& args, const fs::path& console) {
  std::vector<std::string> argv_text = {engine.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  {
    std::ofstream out(console, std::ios::app);
    out << "# grainlog-campaign runs:";
    for (const std::string& a : argv_text) out << ' ' << a;
    out << '\n';
  }
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, console.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) throw std::runtime_error("cannot start " + engine.string() + ": " + std::strerror(spawned));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

// Deletes a summarized run's snapshots (drop_snapshots); a kill half-way
// leaves the rest, which the next pass deletes (snapshotsToDrop).
void dropSnapshots(const PlannedRun& run) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(run.dir / "snapshots", ec)) fs::remove(e.path());
}

// The summary of a done run, then (if asked) its snapshots dropped.
// What an earlier summarize of this run, killed before its rename, left
// beside the summary (SEED.h5.tmp-PID): stale, as the caller holds the
// run's lock, and in the way of every ensemble command over the folder.
void removeSummaryTemporaries(const fs::path& summary) {
  const std::string prefix = summary.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(summary.parent_path()))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry.path());
}

TaskOutcome summarize(const CampaignSpec& spec, const PlannedRun& run, const TaskOptions& options) {
  const fs::path summary = summaryPath(spec, run);
  fs::create_directories(summary.parent_path());
  removeSummaryTemporaries(summary);
  const int status =
      runEngine(options.reanalyzer, {"summarize", run.dir.string(), "--out", summary.string()}, beside(run, ".out"));
  if (status != 0 || !fs::exists(summary)) return TaskOutcome::kSummaryFailed;
  if (spec.drop_snapshots) dropSnapshots(run);
  return TaskOutcome::kCompleted;
}

}  // namespace

fs::path summaryPath(const CampaignSpec& spec, const PlannedRun& run) {
  if (spec.summaries.empty()) return {};
  return spec.summaries / run.group->name / (run.dir.filename().string() + ".h5");
}

bool snapshotsToDrop(const CampaignSpec& spec, const PlannedRun& run) {
  std::error_code ec;
  return spec.drop_snapshots && fs::is_directory(run.dir / "snapshots", ec) && !fs::is_empty(run.dir / "snapshots", ec);
}

bool runComplete(const CampaignSpec& spec, const PlannedRun& run) {
  return inspectRun(run) == RunState::kDone && (spec.summaries.empty() || fs::exists(summaryPath(spec, run))) &&
         !snapshotsToDrop(spec, run);
}

std::string runProgress(const CampaignSpec& spec, const PlannedRun& run) {
  const RunState state = inspectRun(run);
  if (state != RunState::kDone) return runStateName(state);
  if (!spec.summaries.empty() && !fs::exists(summaryPath(spec, run))) return "done but not summarized";
  if (snapshotsToDrop(spec, run)) return "summarized but snapshots not dropped";
  return "done";
}

std::string engineRefusal(const fs::path& engine, const CampaignSpec& spec, const PlannedRun& run,
                          const fs::path& scratch) {
  std::vector<std::string> args = freshRunArguments(spec, run);
  args.push_back("--check");
  fs::remove(scratch);
  if (runEngine(engine, args, scratch) == 0) return "";
  std::ifstream in(scratch);
  std::string line, message;
  while (std::getline(in, line))
    if (line.rfind("# grainlog-campaign", 0) != 0) message += (message.empty() ? "" : " ") + line;
  return message.empty() ? "the engine refused them" : message;
}

const char* runStateName(RunState s) {
  switch (s) {
    case RunState::kNew: return "new";
    case RunState::kStarted: return "started";
    case RunState::kDone: return "done";
    case RunState::kFailed: return "failed";
  }
  return "?";
}

const char* taskOutcomeName(TaskOutcome o) {
  switch (o) {
    case TaskOutcome::kSkippedDone: return "already done";
    case TaskOutcome::kSkippedFailed: return "failed before (--retry-failed runs it again)";
    case TaskOutcome::kBusy: return "being run by another process";
    case TaskOutcome::kCompleted: return "completed";
    case TaskOutcome::kInterrupted: return "interrupted (resumed next time)";
    case TaskOutcome::kFailed: return "failed";
    case TaskOutcome::kSummaryFailed: return "done, but its summary failed (see SEED.out; tried again next time)";
  }
  return "?";
}

RunState inspectRun(const PlannedRun& run) {
  if (fs::exists(run.dir / "result.ini")) return RunState::kDone;
  if (fs::exists(beside(run, ".failed"))) return RunState::kFailed;
  if (fs::exists(run.dir / "header.h5")) return RunState::kStarted;
  return RunState::kNew;
}

TaskOutcome runTask(const CampaignSpec& spec, const PlannedRun& run, const TaskOptions& options) {
  fs::create_directories(run.dir.parent_path());
  const RunLock lock(beside(run, ".lock"));
  if (!lock.held()) return TaskOutcome::kBusy;
  const RunState state = inspectRun(run);  // under the lock: no one else changes it now
  if (state == RunState::kDone) {
    if (runComplete(spec, run)) return TaskOutcome::kSkippedDone;
    if (!spec.summaries.empty() && !fs::exists(summaryPath(spec, run))) return summarize(spec, run, options);
    dropSnapshots(run);  // summarized, but killed while dropping its snapshots
    return TaskOutcome::kCompleted;
  }
  if (state == RunState::kFailed && !options.retry_failed) return TaskOutcome::kSkippedFailed;
  fs::remove(beside(run, ".failed"));

  const fs::path console = beside(run, ".out");
  int status = -1;
  // A run that failed is started over when retried (its config may have
  // been mended); a run that was killed continues from its log.
  if (state == RunState::kStarted) {
    status = runEngine(options.engine, resumeArguments(spec, run), console);
    if (status == kEngineBadInput)  // nothing to resume from: start over
      status = runEngine(options.engine, freshRunArguments(spec, run), console);
  } else {
    status = runEngine(options.engine, freshRunArguments(spec, run), console);
  }
  if (status == 0 && fs::exists(run.dir / "result.ini"))
    return spec.summaries.empty() ? TaskOutcome::kCompleted : summarize(spec, run, options);
  if (status >= 128) return TaskOutcome::kInterrupted;  // killed, not failed: resumed next time
  std::ofstream(beside(run, ".failed")) << "exit status " << status << "\n";
  return TaskOutcome::kFailed;
}

std::string startOver(const CampaignSpec& spec, const std::vector<const PlannedRun*>& runs) {
  std::vector<std::unique_ptr<RunLock>> locks;
  std::string busy;
  for (const PlannedRun* r : runs) {
    fs::create_directories(r->dir.parent_path());
    locks.push_back(std::make_unique<RunLock>(beside(*r, ".lock")));
    const long writer = fs::is_directory(r->dir) ? log::runWriter(r->dir.string()) : 0;
    if (!locks.back()->held() || writer != 0)
      busy += "\n  run " + std::to_string(r->index) + " (" + r->dir.string() + "): being run by " +
              (writer != 0 ? "process " + std::to_string(writer) : std::string("another process"));
  }
  if (!busy.empty()) return busy;
  for (const PlannedRun* r : runs) {
    fs::remove_all(r->dir);
    if (!summaryPath(spec, *r).empty()) fs::remove(summaryPath(spec, *r));
    fs::remove(beside(*r, ".failed"));
  }
  return "";
}

}  // namespace grainlog::campaign
