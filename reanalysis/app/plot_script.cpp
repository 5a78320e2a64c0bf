#include "plot_script.h"

#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>

#include "grainlog/vocabulary/installation.h"

namespace grainlog::reanalysis::app {

namespace {

// Single quotes for the shell, with embedded quotes closed and escaped.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void runPlotScript(const std::string& module, const std::vector<std::string>& args) {
  const char* python = std::getenv("GRAINLOG_PYTHON");
  // The package installed beside this program first, so that the figures
  // match it (vocabulary/installation.h).
  std::string command = "PYTHONPATH=" + quoted(pythonPackageParent().string()) + "${PYTHONPATH:+:$PYTHONPATH} " +
                        quoted(python && *python ? python : "/usr/bin/python3") + " -m grainlog.plots." + module;
  for (const std::string& a : args) command += " " + quoted(a);
  const int status = std::system(command.c_str());
  if (status != 0)
    throw std::runtime_error("plot module grainlog.plots." + module + " failed (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "); its tables are kept: " + command);
}

}  // namespace grainlog::reanalysis::app
