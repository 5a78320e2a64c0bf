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
#include <thread>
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

// Blocks until `run_dir` holds at least `k` published snapshots, or
// `done()` says waiting is pointless (the writer ended), or `timeout_s`
// passes; true when the snapshots are there (also when the writer ended
// after publishing them).
template <typename Done>
bool waitForPublishedSnapshots(const std::filesystem::path& run_dir, size_t k, double timeout_s, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  const std::filesystem::path folder = run_dir / "snapshots";
  // The folder appears when the run starts: a bounded wait for that event.
  while (!std::filesystem::is_directory(folder)) {
    if (done() || std::chrono::steady_clock::now() > deadline) return publishedSnapshots(run_dir) >= k;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) return false;
  const int watch = inotify_add_watch(fd, folder.c_str(), IN_MOVED_TO | IN_CREATE | IN_CLOSE_WRITE);
  bool there = false;
  while (watch >= 0) {
    if (publishedSnapshots(run_dir) >= k) {  // after the watch: nothing published is missed
      there = true;
      break;
    }
    if (done() || std::chrono::steady_clock::now() > deadline) {
      there = publishedSnapshots(run_dir) >= k;  // what the writer published before it ended
      break;
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) {
      char events[4096];
      while (::read(fd, events, sizeof events) > 0) {}
    }
  }
  ::close(fd);
  return there;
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
