// What an interrupted run tells the user. Ctrl-C (SIGINT) and SIGTERM (a
// scheduler's cancel) end the run as before, with exit status 130 / 143;
// first a line on stderr says that the log is resumable and how.
#pragma once

#include <string>

namespace grainlog::app {

// From now on, SIGINT and SIGTERM print the resume command for `dir`, then
// end the process by the signal's own default action.
void announceResumeOnInterrupt(const std::string& dir);

}  // namespace grainlog::app
