// The single-writer lock of a run directory: an fcntl write lock on
// DIR/writer.lock, held by the process that writes the run (a new run, a
// resume, an --overwrite) for as long as it does, and released by the
// system when that process ends, however it ends. Readers ask who holds it
// without taking it, so they never stand in a writer's way.
#pragma once

#include <optional>
#include <string>

namespace grainlog::log {

class WriterLock {
 public:
  // The lock of `dir` (which must exist), or nullopt when another process
  // holds it; `holder` then gets that process's id.
  static std::optional<WriterLock> acquire(const std::string& dir, long* holder);

  WriterLock(WriterLock&& other) noexcept;
  WriterLock& operator=(WriterLock&&) = delete;
  WriterLock(const WriterLock&) = delete;
  ~WriterLock();

 private:
  explicit WriterLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// The id of the process writing the run in `dir`, or 0 when none is. For
// readers only: fcntl locks belong to the process, and closing any
// descriptor of the lock file (as this does) would drop a lock that the
// calling process holds itself.
long runWriter(const std::string& dir);

}  // namespace grainlog::log
