// `summarize`: one log reduced to a run summary, everything that collapse,
// chi4 and compare take from it, in one small file (log_reduction.h).
#include <cstdio>
#include <filesystem>

#include "arguments.h"
#include "grainlog/log_format/run_summary.h"
#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake
#include "multiscale_setup.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze summarize LOG --out FILE [analysis options]\n"
    "  Reduces a finished run log to what collapse, chi4 and compare need from it (the macro series,\n"
    "  the critical point, l* and l*_null per Delta and window for both fields, the decay exponents,\n"
    "  chi4's counts per initial snapshot and network) in one HDF5 file of a few hundred kB, with the\n"
    "  run's config, the analysis options and both programs' versions. Those commands take the file\n"
    "  in place of the log and give the same tables, for the options it was made with (a subset of\n"
    "  its --deltas and --strain-windows will do).";

}  // namespace

namespace {

bool isReplaceableSummary(const std::string& path) {
  try {
    log::readRunSummary(path);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int summarizeCommand(const Arguments& args) {
  po::options_description options("summarize options");
  std::string dir, out;
  SummarySettings settings;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "run log")(
      "out", po::value<std::string>(&out)->required(), "summary file to write");
  addSummaryOptions(options, settings);
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  refuseOutputInRunLog(out);
  if (vm.count("init-spacing") && !(settings.init_spacing > 0.0))
    throw std::invalid_argument("--init-spacing " + showNumber(settings.init_spacing) + " must be positive");
  checkSummarySettings(settings);
  if (std::filesystem::is_directory(out))
    throw std::invalid_argument("--out " + out + " is a directory; name the summary file to write");
  // Replacing a summary is fine; replacing anything else (a log's
  // header.h5, a state file) would destroy it.
  if (std::filesystem::exists(out) && !isReplaceableSummary(out))
    throw std::invalid_argument("--out " + out + " exists and is not a run summary; it is left alone");
  log::RunSummary summary =
      summarizeLog(dir, settings, kMacroSection | kSlipEventSection | kCrossoverSection | kOverlapSection);
  summary.program_version = std::string("grainlog ") + GRAINLOG_VERSION;
  log::writeRunSummary(out, summary);
  std::printf(
      "grainlog-reanalyze summarize: %s -> %s: %zu macro rows, %zu l* samples%s, %zu chi4 samples%s, %ju bytes\n",
      dir.c_str(), out.c_str(), summary.macro.size(), summary.crossovers.size(),
      summary.crossovers_done ? "" : (" (none: " + summary.crossovers_skipped + ")").c_str(), summary.overlaps.size(),
      summary.overlaps_skipped.empty() ? "" : (" (none: " + summary.overlaps_skipped + ")").c_str(),
      static_cast<uintmax_t>(std::filesystem::file_size(out)));
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
