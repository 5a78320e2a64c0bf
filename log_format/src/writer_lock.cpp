#include "grainlog/log_format/writer_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "grainlog/log_format/format_error.h"

namespace grainlog::log {
namespace {

std::string lockPath(const std::string& dir) {
  return dir + "/writer.lock";
}

struct flock wholeFile(short type) {
  struct flock l {};
  l.l_type = type;
  l.l_whence = SEEK_SET;
  l.l_start = 0;
  l.l_len = 0;
  return l;
}

}  // namespace

std::optional<WriterLock> WriterLock::acquire(const std::string& dir, long* holder) {
  const int fd = ::open(lockPath(dir).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw FormatError(lockPath(dir) + ": cannot open the run's lock: " + std::strerror(errno));
  struct flock l = wholeFile(F_WRLCK);
  if (::fcntl(fd, F_SETLK, &l) == 0) return WriterLock(fd);
  const int cause = errno;
  ::close(fd);
  if (cause != EACCES && cause != EAGAIN)
    throw FormatError(lockPath(dir) + ": cannot lock the run: " + std::strerror(cause));
  if (holder) *holder = runWriter(dir);
  return std::nullopt;
}

WriterLock::WriterLock(WriterLock&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

long runWriter(const std::string& dir) {
  const int fd = ::open(lockPath(dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;  // no lock file: never written by a locking writer
  struct flock l = wholeFile(F_WRLCK);
  const int rc = ::fcntl(fd, F_GETLK, &l);
  ::close(fd);
  return rc == 0 && l.l_type != F_UNLCK ? static_cast<long>(l.l_pid) : 0;
}

}  // namespace grainlog::log
