// Boost.Program_options for a subcommand: parses, reports bad arguments as
// std::invalid_argument, answers --help.
#pragma once

#include <boost/program_options.hpp>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "commands.h"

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

}  // namespace grainlog::reanalysis::app
