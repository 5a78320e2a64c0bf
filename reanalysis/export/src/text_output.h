// A text file for the exporters, written whole or not at all: into a
// temporary beside it, renamed over `path` by close() (an export killed
// midway leaves no half frame under a frame's name); a failed write is
// reported by the file's name.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace grainlog::reanalysis {

class TextFile {
 public:
  explicit TextFile(const std::string& path)
      : path_(path),
        temporary_(path + ".tmp-" + std::to_string(::getpid())),
        file_(std::fopen(temporary_.c_str(), "w")) {
    if (!file_) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  }
  ~TextFile() {  // not closed: abandoned
    if (!file_) return;
    std::fclose(file_);
    std::remove(temporary_.c_str());
  }
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

  template <typename... Args>
  void print(const char* format, Args... args) {
    if (std::fprintf(file_, format, args...) < 0) fail();
  }
  void write(const std::string& text) {
    if (std::fputs(text.c_str(), file_) < 0) fail();
  }
  void writeBytes(const void* data, size_t bytes) {
    if (bytes > 0 && std::fwrite(data, 1, bytes, file_) != bytes) fail();
  }
  void close() {
    const int rc = std::fclose(file_);
    file_ = nullptr;
    if (rc != 0 || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
      const int cause = errno;
      std::remove(temporary_.c_str());
      errno = cause;
      fail();
    }
  }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail() { throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno)); }
  std::string path_;
  std::string temporary_;
  std::FILE* file_;
};

inline std::string stepName(const char* prefix, int64_t step, const char* suffix) {
  char name[96];
  std::snprintf(name, sizeof name, "%s%012lld%s", prefix, static_cast<long long>(step), suffix);
  return name;
}

}  // namespace grainlog::reanalysis
