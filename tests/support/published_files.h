// Waiting for a run's files as events, not times: a test that kills a run
// at a chosen moment waits for the k-th snapshot the run publishes (the
// engine renames each into snapshots/ complete), watching the folder with
// inotify so that the kill follows the publication at once, whatever the
// machine's load. Every wait is bounded.
#pragma once

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace grainlog::testing {

// The steps of the published snapshots in `run_dir`/snapshots (step_N.h5;
// a temporary's name ends otherwise), in no particular order.
inline std::vector<int64_t> publishedSnapshotSteps(const std::filesystem::path& run_dir) {
  std::error_code ec;
  std::vector<int64_t> steps;
  for (const auto& e : std::filesystem::directory_iterator(run_dir / "snapshots", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("step_", 0) == 0 && name.size() > 8 && name.compare(name.size() - 3, 3, ".h5") == 0)
      steps.push_back(std::stoll(name.substr(5, name.size() - 8)));
  }
  return steps;
}

inline size_t publishedSnapshots(const std::filesystem::path& run_dir) {
  return publishedSnapshotSteps(run_dir).size();
}

// Blocks until `predicate()` holds, watching `folder` (which must exist)
// with inotify for `events`; false when `done()` says waiting is pointless
// or the deadline passes first (`predicate()` is then asked once more).
template <typename Predicate, typename Done>
bool waitForChangeIn(const std::filesystem::path& folder, uint32_t events, Predicate predicate, Done done,
                     std::chrono::steady_clock::time_point deadline) {
  const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) return false;
  const int watch = inotify_add_watch(fd, folder.c_str(), events);
  bool there = false;
  while (watch >= 0) {
    if (predicate()) {  // after the watch: no change is missed
      there = true;
      break;
    }
    if (done() || std::chrono::steady_clock::now() > deadline) {
      there = predicate();
      break;
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) {
      char buffer[4096];
      while (::read(fd, buffer, sizeof buffer) > 0) {}
    }
  }
  ::close(fd);
  return there;
}

// Blocks until `run_dir` holds at least `k` published snapshots, or
// `done()` says waiting is pointless (the writer ended), or `timeout_s`
// passes; true when the snapshots are there (also when the writer ended
// after publishing them).
template <typename Done>
bool waitForPublishedSnapshots(const std::filesystem::path& run_dir, size_t k, double timeout_s, Done done) {
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
  const std::filesystem::path folder = run_dir / "snapshots";
  // The folder appears when the run starts: wait for each missing level of
  // it to be created in the one above, the nearest that exists.
  for (;;) {
    std::filesystem::path missing = folder;
    while (!std::filesystem::is_directory(missing.parent_path())) missing = missing.parent_path();
    if (std::filesystem::is_directory(missing)) break;
    const bool created = waitForChangeIn(
        missing.parent_path(), IN_CREATE | IN_MOVED_TO, [&] { return std::filesystem::is_directory(missing); }, done,
        deadline);
    if (!created) return publishedSnapshots(run_dir) >= k;
  }
  return waitForChangeIn(
      folder, IN_MOVED_TO | IN_CREATE | IN_CLOSE_WRITE, [&] { return publishedSnapshots(run_dir) >= k; }, done,
      deadline);
}

// Starts `command` through the shell in a process group of its own; its pid
// (the group's id), so that `kill(-pid, SIGKILL)` ends it and its children.
inline pid_t startInOwnGroup(const std::string& command) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid > 0) ::setpgid(pid, pid);
  return pid;
}

// Whether the process `pid` (a child) has ended, without waiting.
inline bool childEnded(pid_t pid, int* status = nullptr) {
  int s = 0;
  const pid_t r = ::waitpid(pid, &s, WNOHANG);
  if (r == pid && status) *status = s;
  return r == pid;
}

}  // namespace grainlog::testing
