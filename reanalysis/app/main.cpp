// grainlog-reanalyze: reads run logs (through log_format only, never the
// engine) and rebuilds what a study needs from them.
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <stdexcept>

#include "commands.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/vocabulary/installation.h"
#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze COMMAND LOG [options]   (COMMAND --help for its options; --version)\n"
    "  inspect LOG [--follow]             parameters, ranges, counts and sizes of a run log\n"
    "  macro LOG                          the macro series as CSV (the engine's macro.csv header)\n"
    "  events LOG [--from-step A] [--to-step B]   slip onsets as CSV step,i,j,fn,ft\n"
    "  export LOG --snapshots A:B --format vtk|h5md|lammps-dump|csv [--out DIR]\n"
    "  multiscale LOG --field stress-rate|strain --states SPEC --windows LIST [--out CSV] [--crossover CSV]\n"
    "  map LOG --field F --state SPEC --window W --W SIDE --out FILE.png   one coarse-grained field\n"
    "  figures LOG --out DIR              the paper's Figures 3, 4 and 5 (tables and PNGs)\n"
    "  chi4 LOG... --out DIR [--windows LIST]   self-overlap Q and chi4 of the contacts (Figure 6)\n"
    "  collapse LOG... --out DIR          nu, C, d, alpha, rho_tau with bootstrap errors over the logs\n"
    "  compare LOG... --out DIR           macro and l* curves of several logs, labelled by what differs\n"
    "  summarize LOG --out FILE           what chi4, collapse and compare need from a log, in one small file\n"
    "                                     (those three take such files in place of logs)\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace grainlog::reanalysis::app;
  const std::map<std::string, int (*)(const Arguments&)> commands = {
      {"inspect", inspectCommand},       {"macro", macroCommand},
      {"events", eventsCommand},         {"export", exportCommand},
      {"multiscale", multiscaleCommand}, {"map", mapCommand},
      {"figures", figuresCommand},       {"chi4", chi4Command},
      {"collapse", collapseCommand},     {"compare", compareCommand},
      {"summarize", summarizeCommand}};
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::puts(grainlog::versionLine("grainlog-reanalyze", GRAINLOG_VERSION_NUMBER, GRAINLOG_REVISION).c_str());
    return kExitOk;
  }
  const auto command = commands.find(argv[1]);
  if (command == commands.end()) {
    std::fprintf(stderr, "grainlog-reanalyze: unknown command '%s'\n%s", argv[1], kUsage);
    return kExitBadInput;
  }
  try {
    return command->second(Arguments(argv + 2, argv + argc));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "grainlog-reanalyze %s: invalid input: %s\n", argv[1], e.what());
    return kExitBadInput;
  } catch (const grainlog::log::FormatError& e) {
    std::fprintf(stderr, "grainlog-reanalyze %s: %s\n", argv[1], e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainlog-reanalyze %s: error: %s\n", argv[1], e.what());
    return kExitFailure;
  }
}
