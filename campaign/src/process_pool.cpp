#include "grainlog/campaign/process_pool.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <list>
#include <map>
#include <stdexcept>
#include <string>

namespace grainlog::campaign {

namespace {

// A task's exit code when it threw: outside any code a task returns.
constexpr int kTaskThrew = 255;

int exitCodeOf(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The task to start next: the first waiting one `preferred` accepts, else
// the first waiting one.
size_t takeNext(std::list<size_t>& waiting, const std::function<bool(size_t)>& preferred) {
  auto chosen = waiting.begin();
  if (preferred) {
    const auto first_preferred = std::find_if(waiting.begin(), waiting.end(), preferred);
    if (first_preferred != waiting.end()) chosen = first_preferred;
  }
  const size_t k = *chosen;
  waiting.erase(chosen);
  return k;
}

}  // namespace

void runInProcessPool(const std::vector<size_t>& tasks, int jobs, const std::function<int(size_t)>& task,
                      const std::function<void(size_t, int)>& on_finish, const std::function<bool(size_t)>& preferred) {
  std::map<pid_t, size_t> running;
  std::list<size_t> waiting(tasks.begin(), tasks.end());
  while (!waiting.empty() || !running.empty()) {
    while (!waiting.empty() && static_cast<int>(running.size()) < jobs) {
      const size_t k = takeNext(waiting, preferred);
      std::fflush(nullptr);  // the child must not repeat the parent's buffered output
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        int code = kTaskThrew;
        try {
          code = task(k);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "grainlog-campaign: run %zu: %s\n", k, e.what());
        }
        std::fflush(nullptr);
        ::_exit(code);
      }
      running[pid] = k;
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, 0);
    if (done < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;
    const size_t k = it->second;
    running.erase(it);
    on_finish(k, exitCodeOf(status));
  }
}

}  // namespace grainlog::campaign
