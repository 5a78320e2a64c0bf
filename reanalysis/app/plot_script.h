// Runs one of reanalysis/plots/ with Debian's matplotlib (/usr/bin/python3,
// or $GRAINLOG_PYTHON): the C++ side writes CSV tables, the script draws.
#pragma once

#include <string>
#include <vector>

namespace grainlog::reanalysis::app {

// Throws std::runtime_error naming the script when it fails.
void runPlotScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace grainlog::reanalysis::app
