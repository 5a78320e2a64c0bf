// Writes snapshot files on a thread of its own, so that a run's steps do not
// wait for HDF5, zlib and fsync. Snapshots are written in the order given;
// before each, the stream is forced to disk (the snapshot must never refer
// to stream data that power loss could take away). At most two wait: a
// third submit blocks. HDF5 is not thread-safe: the worker's writes, like
// every other call into it, hold lockHdf5() (hdf5_lock.h).
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "grainlog/log_format/state_record.h"

namespace grainlog::log {

class SnapshotWorker {
 public:
  // sync_stream: forces the stream to disk (called on the worker).
  explicit SnapshotWorker(std::function<void()> sync_stream);
  ~SnapshotWorker();
  SnapshotWorker(const SnapshotWorker&) = delete;
  SnapshotWorker& operator=(const SnapshotWorker&) = delete;

  void submit(StateRecord state, std::string path, std::string program_version);
  // Waits until every submitted snapshot is written; rethrows the first
  // failure.
  void drain();
  // Seconds the worker spent writing, and of them the seconds it ran on a
  // CPU (the rest it waited: for fsync, or for a core another run held).
  double busySeconds() const;
  double cpuSeconds() const;

 private:
  struct Job {
    StateRecord state;
    std::string path, program_version;
  };
  void run();
  void rethrow();

  std::function<void()> sync_stream_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr failure_;
  double busy_seconds_ = 0.0, cpu_seconds_ = 0.0;
  std::thread thread_;
};

}  // namespace grainlog::log
