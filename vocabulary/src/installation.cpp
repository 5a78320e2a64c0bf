#include "grainlog/vocabulary/installation.h"

#include <stdexcept>
#include <system_error>

#ifndef GRAINLOG_PYTHON_FROM_BINDIR
#error "GRAINLOG_PYTHON_FROM_BINDIR (the Python package's folder relative to bin/) comes from vocabulary/CMakeLists.txt"
#endif

namespace grainlog {

std::filesystem::path programDirectory() {
  std::error_code error;
  // Linux's link to the file the kernel started; a symbolic link to the
  // program elsewhere (a user's ~/bin) resolves to the installed file.
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find this program's own file (/proc/self/exe): " + error.message());
  return self.parent_path();
}

std::filesystem::path companionProgram(const std::string& name) { return programDirectory() / name; }

std::filesystem::path pythonPackageParent() {
  return (programDirectory() / GRAINLOG_PYTHON_FROM_BINDIR).lexically_normal();
}

std::string versionLine(const std::string& program, const std::string& number, const std::string& revision) {
  return program + " " + number + " (revision " + revision + ")";
}

}  // namespace grainlog
