// Where a grainlog program finds what is installed beside it. The three
// programs lie in one folder (bin/ of an installed prefix, and of the build
// folder), and the Python package that draws the figures at a fixed path
// from it (GRAINLOG_INSTALL_PYTHONDIR, CMakeLists.txt). Both are found from
// the program's own file, never from a path compiled in, so that a prefix
// can be moved and the source and build folders deleted.
#pragma once

#include <filesystem>
#include <string>

namespace grainlog {

// The folder of the running program's file.
std::filesystem::path programDirectory();

// The program NAME beside the running one (grainlog-sim beside grainlog-campaign).
std::filesystem::path companionProgram(const std::string& name);

// The folder that holds the Python package grainlog (for PYTHONPATH).
std::filesystem::path pythonPackageParent();

// What --version prints: "PROGRAM NUMBER (revision REVISION)".
std::string versionLine(const std::string& program, const std::string& number, const std::string& revision);

}  // namespace grainlog
