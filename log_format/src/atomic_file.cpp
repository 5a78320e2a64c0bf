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

std::string temporaryPathFor(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

void publishFile(const std::string& temporary, const std::string& path) {
  syncPath(temporary, O_RDONLY);
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw FormatError(path + ": cannot rename " + temporary + ": " + std::strerror(errno));
  syncPath(parentDirectory(path), O_RDONLY | O_DIRECTORY);
}

}  // namespace grainlog::log
