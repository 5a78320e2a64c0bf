// The engine's front end: INI config files and command-line overrides
// (Boost.Program_options) filling EngineConfig. Only this layer sees strings.
#pragma once

#include <string>
#include <vector>

#include "grainlog/engine/protocols/config.h"

namespace grainlog::app {

struct CommandLine {
  EngineConfig config;
  bool help = false;
  bool version = false;  // --version
  bool overwrite = false;
  bool check = false;  // --check: validate, write nothing
  std::string config_file;
  std::string convert_from, convert_to;  // --convert IN OUT
  std::string resume_dir;                // --resume LOG
  std::string resolved_ini;              // every key = value in effect, INI syntax
  // Keys given (not at their defaults by omission) that this run has no
  // use for (runIgnoresKey): ignored, and said so when the run starts.
  std::vector<std::string> ignored_keys;
};

// Throws InputError on unknown keys, malformed values, or a missing file.
CommandLine parseCommandLine(int argc, const char* const* argv);

// The --help text: usage and every key with its default, unit and meaning.
std::string helpText();

}  // namespace grainlog::app
