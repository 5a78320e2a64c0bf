// Runs one of the figure modules of the Python package (python/grainlog/
// plots/, as `python3 -m grainlog.plots.MODULE`) with Debian's matplotlib
// (/usr/bin/python3, or $GRAINLOG_PYTHON): the C++ side writes CSV tables,
// the module draws.
#pragma once

#include <string>
#include <vector>

namespace grainlog::reanalysis::app {

// Throws std::runtime_error naming the module when it fails.
void runPlotScript(const std::string& module, const std::vector<std::string>& args);

}  // namespace grainlog::reanalysis::app
