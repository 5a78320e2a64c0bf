#include "grainlog/log_format/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "atomic_file.h"
#include "grainlog/log_format/format_error.h"

namespace grainlog::log {

void writeTextFile(const std::string& path, const std::string& text) {
  const std::string temporary = temporaryPathFor(path);
  std::FILE* f = std::fopen(temporary.c_str(), "wb");
  if (!f) throw FormatError(path + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw FormatError(path + ": write failed: " + std::strerror(written ? errno : write_errno));
  }
  try {
    publishFile(temporary, path);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

}  // namespace grainlog::log
