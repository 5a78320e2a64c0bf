// `summarize`: one log reduced to a run summary, everything that collapse,
// chi4 and compare take from it, in one small file (log_reduction.h).
#include <cstdio>
#include <filesystem>

#include "arguments.h"
#include "grainlog/log_format/run_summary.h"
#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake
#include "multiscale_setup.h"
#include "output_paths.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze summarize LOG --out FILE [--force] [analysis options]\n"
    "  Reduces a finished run log to what collapse, chi4 and compare need from it (the macro series,\n"
    "  the critical point, l* and l*_null per Delta and window for both fields, the decay exponents,\n"
    "  chi4's counts per initial snapshot and network) in one HDF5 file of a few hundred kB, with the\n"
    "  run's config, the analysis options and both programs' versions. Those commands take the file\n"
    "  in place of the log and give the same tables, for the options it was made with (a subset of\n"
    "  its --deltas and --strain-windows will do).";

}  // namespace

namespace {

// What a summary at `path` replaces: nothing (no file there, or an earlier
// summary of this very run: ""); a file that is not a summary is never
// replaced, the summary of another run only with --force (its description
// comes back, to be said once the new summary is written).
std::string claimSummaryPath(const std::string& path, const std::string& dir, bool force) {
  if (!std::filesystem::exists(path)) return "";
  log::RunSummary existing;
  try {
    existing = log::readRunSummary(path);
  } catch (const std::exception&) {
    throw std::invalid_argument("--out " + path + " exists and is not a run summary; it is left alone");
  }
  const std::string run_id = log::RunLogReader(dir).header().run_id;
  if (existing.run_id == run_id && !run_id.empty()) return "";
  const std::string whose = "the summary of another run (run id " +
                            (existing.run_id.empty() ? std::string("none") : existing.run_id) + ", " +
                            std::to_string(existing.grains) + " grains, summarized from " + existing.source + ")";
  if (!force) throw std::invalid_argument("--out " + path + " is " + whose + "; give --force to replace it");
  return whose;
}

}  // namespace

int summarizeCommand(const Arguments& args) {
  po::options_description options("summarize options");
  std::string dir, out;
  bool force = false;
  SummarySettings settings;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "run log")(
      "out", po::value<std::string>(&out)->required(), "summary file to write")(
      "force", po::bool_switch(&force), "replace a summary of another run at --out (one of this run's is replaced "
                                        "without it)");
  addSummaryOptions(options, settings);
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  outputs.file(out);
  if (vm.count("init-spacing") && !(settings.init_spacing > 0.0))
    throw std::invalid_argument("--init-spacing " + showNumber(settings.init_spacing) + " must be positive");
  checkSummarySettings(settings);
  const std::string replaced = claimSummaryPath(out, dir, force);
  Notes notes = notesOnStderr("summarize");
  log::RunSummary summary =
      summarizeLog(dir, settings, kMacroSection | kSlipEventSection | kCrossoverSection | kOverlapSection, notes);
  summary.program_version = std::string("grainlog ") + GRAINLOG_VERSION;
  log::writeRunSummary(out, summary);
  if (!replaced.empty())
    std::printf("grainlog-reanalyze summarize: --force: replaced %s, %s\n", out.c_str(), replaced.c_str());
  std::printf(
      "grainlog-reanalyze summarize: %s -> %s: %zu macro rows, %zu l* samples%s, %zu chi4 samples%s, %ju bytes\n",
      dir.c_str(), out.c_str(), summary.macro.size(), summary.crossovers.size(),
      summary.crossovers_done ? "" : (" (none: " + summary.crossovers_skipped + ")").c_str(), summary.overlaps.size(),
      summary.overlaps_skipped.empty() ? "" : (" (none: " + summary.overlaps_skipped + ")").c_str(),
      static_cast<uintmax_t>(std::filesystem::file_size(out)));
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
