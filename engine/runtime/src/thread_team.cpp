#include "grainlog/engine/runtime/thread_team.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace grainlog {
namespace {

// A wait first spins (a pass's hand-over takes microseconds), then yields
// the core to whoever else wants it (more threads than cores: the one
// awaited may be waiting for the core), and a worker with no job for a long
// while (a neighbour rebuild, the end of the run) sleeps. A spin is a pause
// of some tens of nanoseconds.
constexpr int kSpinsBeforeYield = 1 << 10;
constexpr int kSpinsBeforeSleep = 1 << 14;

void relax(int spins) {
  if (spins < kSpinsBeforeYield) {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  } else {
    std::this_thread::yield();
  }
}

}  // namespace

ThreadTeam::ThreadTeam(int size) : size_(size < 1 ? 1 : size) {
  workers_.reserve(static_cast<size_t>(size_ - 1));
  for (int member = 1; member < size_; ++member) workers_.emplace_back([this, member] { serve(member); });
}

ThreadTeam::~ThreadTeam() {
  stop_ = true;
  publish();
  for (std::thread& w : workers_) w.join();
}

void ThreadTeam::dispatch(Invoke invoke, void* part) {
  invoke_ = invoke;
  part_ = part;
  pending_.store(size_ - 1, std::memory_order_relaxed);
  publish();
  invoke(part, 0);
  for (int spins = 0; pending_.load(std::memory_order_acquire) != 0; ++spins) relax(spins);
}

// Everything written before is visible to a worker that sees the new generation.
void ThreadTeam::publish() {
  generation_.fetch_add(1, std::memory_order_seq_cst);
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    std::lock_guard<std::mutex> lock(sleep_mutex_);
    wake_.notify_all();
  }
}

// Returns once generation_ has moved past `seen`. A worker about to sleep
// counts itself in sleepers_ before its last look at generation_, and
// dispatch() bumps generation_ before it looks at sleepers_: one of the two
// sees the other (both are sequentially consistent), so no wake-up is lost.
void ThreadTeam::awaitJob(uint64_t seen) {
  for (int spins = 0; generation_.load(std::memory_order_acquire) == seen; ++spins) {
    if (spins < kSpinsBeforeSleep) {
      relax(spins);
      continue;
    }
    std::unique_lock<std::mutex> lock(sleep_mutex_);
    sleepers_.fetch_add(1, std::memory_order_seq_cst);
    wake_.wait(lock, [&] { return generation_.load(std::memory_order_seq_cst) != seen; });
    sleepers_.fetch_sub(1, std::memory_order_relaxed);
  }
}

void ThreadTeam::serve(int member) {
  uint64_t seen = 0;
  for (;;) {
    awaitJob(seen);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_) return;
    invoke_(part_, member);
    pending_.fetch_sub(1, std::memory_order_release);
  }
}

// Sense by phase number: a member reads the phase before it arrives, so the
// phase cannot move on before it has arrived; the last to arrive resets the
// count before it moves the phase, so the next barrier starts from zero.
void ThreadTeam::barrier() {
  if (size_ == 1) return;
  const uint64_t phase = barrier_phase_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
    arrived_.store(0, std::memory_order_relaxed);
    barrier_phase_.store(phase + 1, std::memory_order_release);
    return;
  }
  for (int spins = 0; barrier_phase_.load(std::memory_order_acquire) == phase; ++spins) relax(spins);
}

}  // namespace grainlog
