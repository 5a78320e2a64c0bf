// The macro series as CSV: one header, one row format, shared by the engine
// (macro.csv) and the reanalysis (`grainlog-reanalyze macro`), so that both
// print the same bytes for the same record.
#pragma once

#include <string>

#include "grainlog/log_format/records.h"

namespace grainlog::log {

// The header line (without its newline): the columns of vocabulary/macro_row.h, then phase.
std::string macroCsvHeader();

// One row, newline-terminated.
std::string macroCsvRow(const MacroRow& m);

}  // namespace grainlog::log
