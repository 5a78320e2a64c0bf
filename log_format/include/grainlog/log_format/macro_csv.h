// The macro series as CSV: one header, one row format, shared by the engine
// (macro.csv) and the reanalysis (`grainlog-reanalyze macro`), so that both
// print the same bytes for the same record.
#pragma once

#include <string>

#include "grainlog/log_format/records.h"

namespace grainlog::log {

inline constexpr const char* kMacroCsvHeader =
    "step,time,sigma_xx,sigma_yy,sigma_xy,tau,eps1,dS_S0,inertial_number,phi,z_star,rattler_fraction,"
    "sliding_fraction,contacts,kinetic_energy,phase";

// One row, newline-terminated.
std::string macroCsvRow(const MacroRecord& m);

}  // namespace grainlog::log
