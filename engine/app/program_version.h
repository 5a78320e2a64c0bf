// The version string every file the engine writes records.
#pragma once

#include <string>

#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake

namespace grainlog::app {

inline const std::string kProgramVersion = std::string("grainlog ") + GRAINLOG_VERSION;

}  // namespace grainlog::app
