// What the multi-scale and ensemble subcommands share on the command line:
// their options, and writing a sweep's table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arguments.h"
#include "grainlog/reanalysis/reductions/log_reduction.h"
#include "grainlog/reanalysis/reductions/multiscale_session.h"

namespace grainlog::reanalysis::app {

void addMultiscaleOptions(po::options_description& options, MultiscaleOptions& values);
// The summary settings' options (and the multi-scale ones).
void addSummaryOptions(po::options_description& options, SummarySettings& settings);
// How chi4 counts (--init-spacing, --opened, --count-to, --networks): the
// chi4 command's options, and the summary's.
void addChi4CountOptions(po::options_description& options, SummarySettings& settings);
// What an ensemble command may pool beyond its rules (EnsembleRules):
// --allow-mixed KEY,... (config keys in which its members may still
// differ; the text, split after parsing) and --allow-dirty.
struct EnsembleOptions {
  std::optional<std::string> allow_mixed;  // given, though perhaps empty
  bool allow_dirty = false;
};
void addEnsembleOptions(po::options_description& options, EnsembleOptions& values);
EnsembleRules ensembleRules(const EnsembleOptions& values);
// A note when the members come from different builds.
void noteBuilds(Notes& notes, const std::vector<log::RunSummary>& members);
// The reductions' notes, each said on stderr as `command` as it comes.
Notes notesOnStderr(const char* command);

// One of the sweep's tables (header, then `rows` of every curve) to `path`,
// or to stdout for "-" or "".
void writeTable(const std::string& path, const char* header, const SweepResult& result,
                void (*rows)(std::ostream&, const Curve&));

}  // namespace grainlog::reanalysis::app
