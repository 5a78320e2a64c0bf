// Boost.Program_options for a subcommand: parses, reports bad arguments as
// std::invalid_argument, answers --help.
#pragma once

#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "grainlog/log_format/run_log.h"

namespace grainlog::reanalysis::app {

namespace po = boost::program_options;

// False when --help was asked (the usage is printed).
inline bool parseArguments(const Arguments& args, const std::string& usage, po::options_description& options,
                           const po::positional_options_description& positional, po::variables_map& vm) {
  options.add_options()("help,h", "print this help");
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::printf("%s\n%s", usage.c_str(),
                  [&] {
                    std::ostringstream out;
                    out << options;
                    return out.str();
                  }()
                      .c_str());
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw std::invalid_argument(std::string(e.what()) + "\n" + usage);
  }
  return true;
}

// A run directory is the engine's: no analysis writes into it (a file there
// could replace the log's own, and a resumed run would not know it).
// Throws std::invalid_argument when `out` lies in a run log or is one.
inline void refuseOutputInRunLog(const std::string& out, const char* option = "--out") {
  if (out.empty() || out == "-") return;
  std::error_code ignored;
  // The path as it resolves (.., links), not as it is spelt.
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(std::filesystem::absolute(out), ignored);
  for (std::filesystem::path dir = resolved; !dir.empty(); dir = dir.parent_path()) {
    if (log::isRunLog(dir.string()))
      throw std::invalid_argument(std::string(option) + " " + out + " lies in the run log " + dir.string() +
                                  ", which only the engine writes; write the outputs beside it");
    if (dir == dir.parent_path()) break;
  }
}

}  // namespace grainlog::reanalysis::app
