// The version string every file the engine writes records.
#pragma once

#include <string>

#ifndef GRAINLOG_VERSION
#define GRAINLOG_VERSION "unknown"
#endif

namespace grainlog::app {

inline const std::string kProgramVersion = std::string("grainlog ") + GRAINLOG_VERSION;

}  // namespace grainlog::app
