#include "snapshot_worker.h"

#include <chrono>
#include <ctime>

#include "grainlog/log_format/state_file.h"

namespace grainlog::log {
namespace {

constexpr size_t kMaxWaiting = 2;

// The calling thread's CPU time (POSIX): what it ran, not what it waited.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

SnapshotWorker::SnapshotWorker(std::function<void()> sync_stream)
    : sync_stream_(std::move(sync_stream)), thread_([this] { run(); }) {}

SnapshotWorker::~SnapshotWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();  // writes what is queued first
}

void SnapshotWorker::submit(StateRecord state, std::string path, std::string program_version) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kMaxWaiting || failure_; });
  rethrow();
  queue_.push_back(Job{std::move(state), std::move(path), std::move(program_version)});
  changed_.notify_all();
}

void SnapshotWorker::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || failure_; });
  rethrow();
}

double SnapshotWorker::busySeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_seconds_;
}

double SnapshotWorker::cpuSeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cpu_seconds_;
}

void SnapshotWorker::rethrow() {
  if (failure_) std::rethrow_exception(failure_);
}

void SnapshotWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty() || failure_) return;  // stopping, or failed: nothing more is written
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = threadCpuSeconds();
    std::exception_ptr failure;
    try {
      sync_stream_();
      writeStateFile(job.path, job.state, job.program_version);
    } catch (...) {
      failure = std::current_exception();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = threadCpuSeconds() - cpu_start;
    lock.lock();
    busy_ = false;
    busy_seconds_ += seconds;
    cpu_seconds_ += cpu;
    if (failure) failure_ = failure;
    changed_.notify_all();
  }
}

}  // namespace grainlog::log
