#include "snapshot_worker.h"

#include <chrono>

#include "grainlog/log_format/state_file.h"

namespace grainlog::log {
namespace {

constexpr size_t kMaxWaiting = 2;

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
    std::exception_ptr failure;
    try {
      sync_stream_();
      writeStateFile(job.path, job.state, job.program_version);
    } catch (...) {
      failure = std::current_exception();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    lock.lock();
    busy_ = false;
    busy_seconds_ += seconds;
    if (failure) failure_ = failure;
    changed_.notify_all();
  }
}

}  // namespace grainlog::log
