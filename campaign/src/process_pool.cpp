#include "grainlog/campaign/process_pool.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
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

}  // namespace

void runInProcessPool(const std::vector<size_t>& tasks, int jobs, const std::function<int(size_t)>& task,
                      const std::function<void(size_t, int)>& on_finish) {
  std::map<pid_t, size_t> running;
  size_t next = 0;
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && static_cast<int>(running.size()) < jobs) {
      std::fflush(nullptr);  // the child must not repeat the parent's buffered output
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        int code = kTaskThrew;
        try {
          code = task(tasks[next]);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "grainlog-campaign: run %zu: %s\n", tasks[next], e.what());
        }
        std::fflush(nullptr);
        ::_exit(code);
      }
      running[pid] = tasks[next++];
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
