// A fixed team of threads for the step's passes: run() hands every member
// its part of a pass and returns when all are done; barrier() meets them
// inside a pass.
//
// Why not OpenMP's parallel regions: on the 2-core development machine (kernel page-table
// isolation on, so every system call is dear) a libgomp region costs 3.3 us
// and a barrier 1.6 us, because the last thread to arrive always makes a
// futex system call to wake the others. A step has three regions and three
// barriers. Here the members wait by spinning on a shared counter, which
// costs one cache-line hand-over (0.25 us), and only a member idle for
// longer than a step (a neighbour rebuild, a snapshot) goes to sleep.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace grainlog {

class ThreadTeam {
 public:
  // size - 1 worker threads; a team of one runs everything on the caller.
  explicit ThreadTeam(int size);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return size_; }

  // Workers gone to sleep for want of a job (or about to: counted before
  // their last look for one); what a test waits for to exercise the wake-up.
  int sleepingWorkers() const { return sleepers_.load(std::memory_order_seq_cst); }

  // part(t) for every member t, part(0) on the calling thread; returns when
  // every part has returned, with their writes visible. Not reentrant: a
  // part must not call run() on its own team. Parts must not throw.
  template <typename Part>
  void run(Part& part) {
    if (size_ == 1) {
      part(0);
      return;
    }
    dispatch(&invoke<Part>, &part);
  }

  // Inside run(): returns once every member has called it.
  void barrier();

 private:
  using Invoke = void (*)(void* part, int member);
  template <typename Part>
  static void invoke(void* part, int member) {
    (*static_cast<Part*>(part))(member);
  }

  void dispatch(Invoke invoke, void* part);
  void publish();
  void serve(int member);
  void awaitJob(uint64_t seen);

  const int size_;
  // The job: published by a release increment of generation_.
  Invoke invoke_ = nullptr;
  void* part_ = nullptr;
  bool stop_ = false;
  alignas(64) std::atomic<uint64_t> generation_{0};
  alignas(64) std::atomic<int> pending_{0};  // workers still in the current job
  alignas(64) std::atomic<int> arrived_{0};  // at the current barrier
  alignas(64) std::atomic<uint64_t> barrier_phase_{0};
  // For workers that have waited long enough to sleep.
  alignas(64) std::atomic<int> sleepers_{0};
  std::mutex sleep_mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> workers_;
};

}  // namespace grainlog
