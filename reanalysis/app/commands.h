// The subcommands of grainlog-reanalyze. Each takes its own arguments
// (after the subcommand name) and returns the exit code. Bad arguments
// throw std::invalid_argument (exit 2); unreadable logs throw
// log::FormatError (exit 1).
#pragma once

#include <string>
#include <vector>

namespace grainlog::reanalysis::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // unreadable or corrupt log, I/O error
inline constexpr int kExitBadInput = 2;  // bad arguments

using Arguments = std::vector<std::string>;

int inspectCommand(const Arguments& args);
int macroCommand(const Arguments& args);
int eventsCommand(const Arguments& args);
int exportCommand(const Arguments& args);
int multiscaleCommand(const Arguments& args);
int mapCommand(const Arguments& args);
int figuresCommand(const Arguments& args);
int chi4Command(const Arguments& args);
int collapseCommand(const Arguments& args);
int compareCommand(const Arguments& args);
int summarizeCommand(const Arguments& args);

}  // namespace grainlog::reanalysis::app
