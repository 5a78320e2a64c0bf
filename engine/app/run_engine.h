// The engine program: from a parsed command line to the files of a run.
#pragma once

#include "cli.h"

namespace grainlog::app {

// Exit codes of grainlog-sim.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // I/O failure
inline constexpr int kExitBadInput = 2;  // invalid config or input file; nothing written
inline constexpr int kExitRunError = 3;  // the numerics failed; what was written is kept

// A new run, or (--resume) the continuation of a logged one.
int runEngine(const CommandLine& command_line);
int resumeEngine(const CommandLine& command_line);
int convertPacking(const CommandLine& command_line);
// --check: everything a run checks before it writes, and nothing else.
int checkRun(const CommandLine& command_line);

}  // namespace grainlog::app
