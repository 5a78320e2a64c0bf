#include "plot_script.h"

#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>

namespace grainlog::reanalysis::app {

namespace {

// Single quotes for the shell, with embedded quotes closed and escaped.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void runPlotScript(const std::string& script, const std::vector<std::string>& args) {
  const char* python = std::getenv("GRAINLOG_PYTHON");
  std::string command = quoted(python && *python ? python : "/usr/bin/python3") + " " +
                        quoted(std::string(GRAINLOG_PLOTS_DIR) + "/" + script);
  for (const std::string& a : args) command += " " + quoted(a);
  const int status = std::system(command.c_str());
  if (status != 0)
    throw std::runtime_error("plot script " + script + " failed (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "); its tables are kept: " + command);
}

}  // namespace grainlog::reanalysis::app
