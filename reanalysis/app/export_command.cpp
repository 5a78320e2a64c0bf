// `export`: snapshots of a step range to VTK, H5MD, LAMMPS dump or CSV.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "arguments.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/export/snapshot_export.h"
#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake
#include "output_paths.h"

namespace grainlog::reanalysis::app {
namespace {

struct StepRange {
  int64_t first = std::numeric_limits<int64_t>::min();
  int64_t last = std::numeric_limits<int64_t>::max();
};

int64_t parseStep(const std::string& text, const std::string& whole) {
  size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 0)
    throw std::invalid_argument("--snapshots " + whole + ": '" + text + "' is not a step (a non-negative integer)");
  return v;
}

// "A:B", "A:", ":B", ":" or "all"; both ends inclusive.
StepRange parseRange(const std::string& text) {
  StepRange r;
  if (text == "all") return r;
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw std::invalid_argument("--snapshots " + text + ": expected A:B (steps)");
  if (colon > 0) r.first = parseStep(text.substr(0, colon), text);
  if (colon + 1 < text.size()) r.last = parseStep(text.substr(colon + 1), text);
  if (r.first > r.last) throw std::invalid_argument("--snapshots " + text + ": the range is empty (A > B)");
  return r;
}

}  // namespace

int exportCommand(const Arguments& args) {
  po::options_description options("export options");
  std::string dir, range_text, format_text, out;
  const char* user = std::getenv("USER");
  ExportProvenance provenance;
  provenance.author = user && *user ? user : "unknown";
  provenance.creator_version = GRAINLOG_VERSION;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log")(
      "snapshots", po::value<std::string>(&range_text)->required(), "steps A:B (inclusive; A: or :B or all)")(
      "format", po::value<std::string>(&format_text)->required(), "vtk, h5md, lammps-dump or csv")(
      "out", po::value<std::string>(&out),
      "output directory, not inside the log (default: LOG-export-FORMAT beside it)")(
      "author", po::value<std::string>(&provenance.author)->default_value(provenance.author),
      "the H5MD file's author (default: $USER)");
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args,
                      "Usage: grainlog-reanalyze export LOG --snapshots A:B --format vtk|h5md|lammps-dump|csv "
                      "[--out DIR]",
                      options, positional, vm))
    return kExitOk;
  const ExportFormat format = parseExportFormat(format_text);
  const StepRange range = parseRange(range_text);
  const log::RunLogReader reader(dir);
  if (out.empty()) {
    std::filesystem::path log_dir = std::filesystem::path(dir).lexically_normal();
    if (!log_dir.has_filename()) log_dir = log_dir.parent_path();  // LOG/ spelt with its slash
    out = log_dir.string() + "-export-" + format_text;
  }
  OutputPaths outputs;
  outputs.folder(out);
  // Frames of an earlier export would mix with these in the client's series.
  if (std::filesystem::is_directory(out) && !std::filesystem::is_empty(out))
    throw std::invalid_argument("--out " + out + " is not empty (an earlier export?): name a new or empty folder");
  std::vector<log::SnapshotEntry> chosen;
  for (const log::SnapshotEntry& s : reader.snapshots())
    if (s.step >= range.first && s.step <= range.last) chosen.push_back(s);
  if (chosen.empty())
    throw std::invalid_argument("--snapshots " + range_text + ": the log has no snapshot in that range (it has " +
                                std::to_string(reader.snapshots().size()) + ")");
  std::unique_ptr<SnapshotExporter> exporter = makeExporter(format, out, provenance);
  for (const log::SnapshotEntry& s : chosen) {
    const log::StateRecord state = reader.readSnapshot(s);
    exporter->add(SnapshotView(state), static_cast<double>(state.step) * reader.header().dt);
  }
  const std::vector<std::string> files = exporter->finish();
  std::printf("grainlog-reanalyze export: %zu snapshot%s to %zu file%s in %s\n", chosen.size(),
              chosen.size() == 1 ? "" : "s", files.size(), files.size() == 1 ? "" : "s", out.c_str());
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
