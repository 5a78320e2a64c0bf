#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "grainlog/log_format/state_file.h"

namespace grainlog::log {
namespace {

void syncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw FormatError(path + ": cannot open to flush: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw FormatError(path + ": fsync failed: " + std::strerror(errno));
}

std::string parentDirectory(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void publishFile(const std::string& temporary, const std::string& path) {
  syncPath(temporary, O_RDONLY);
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw FormatError(path + ": cannot rename " + temporary + ": " + std::strerror(errno));
  syncPath(parentDirectory(path), O_RDONLY | O_DIRECTORY);
}

void publishBytes(const std::string& path, const char* data, size_t size) {
  const std::string temporary = temporaryPathFor(path);
  std::FILE* f = std::fopen(temporary.c_str(), "wb");
  if (!f) throw FormatError(path + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(data, 1, size, f) == size && std::fflush(f) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    const int cause = written ? errno : write_errno;
    std::remove(temporary.c_str());
    throw FormatError(path + ": write failed: " + std::strerror(cause));
  }
  try {
    publishFile(temporary, path);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

}  // namespace grainlog::log
