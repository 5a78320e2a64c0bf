// A local pool of worker processes: each task runs in a forked child, at
// most `jobs` at a time, and its exit code comes back to the parent.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace grainlog::campaign {

// task(k) runs in a child and returns its exit code (0..254); on_finish(k,
// code) runs in the parent as each child ends, in the order they end, with
// 255 for a task that threw and 128 + signal for one that was killed.
// Tasks start in their order, except that whenever a worker is free, the
// first waiting task that `preferred` accepts then (if any) goes first.
void runInProcessPool(const std::vector<size_t>& tasks, int jobs, const std::function<int(size_t)>& task,
                      const std::function<void(size_t, int)>& on_finish,
                      const std::function<bool(size_t)>& preferred = {});

}  // namespace grainlog::campaign
