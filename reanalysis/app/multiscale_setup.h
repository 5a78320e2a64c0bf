// What the multi-scale and ensemble subcommands share on the command line:
// their options, and writing a sweep's table.
#pragma once

#include <string>

#include "arguments.h"
#include "grainlog/reanalysis/log_reduction.h"
#include "grainlog/reanalysis/multiscale_session.h"

namespace grainlog::reanalysis::app {

void addMultiscaleOptions(po::options_description& options, MultiscaleOptions& values);
// The summary settings' options (and the multi-scale ones).
void addSummaryOptions(po::options_description& options, SummarySettings& settings);
// How chi4 counts (--init-spacing, --opened, --count-to, --networks): the
// chi4 command's options, and the summary's.
void addChi4CountOptions(po::options_description& options, SummarySettings& settings);
// --allow-mixed KEY,...: config keys in which an ensemble's members may
// still differ (EnsembleRules); its text, split after parsing.
void addAllowMixedOption(po::options_description& options, std::string& keys);
EnsembleRules ensembleRules(const std::string& allow_mixed);

// One of the sweep's tables (header, then `rows` of every curve) to `path`,
// or to stdout for "-" or "".
void writeTable(const std::string& path, const char* header, const SweepResult& result,
                void (*rows)(std::ostream&, const Curve&));

}  // namespace grainlog::reanalysis::app
