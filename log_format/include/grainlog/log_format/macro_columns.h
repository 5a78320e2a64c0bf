// The macro series' columns, declared once: the stream's codec (records.cpp),
// macro.csv (macro_csv.h), the run summary's table (run_summary.cpp) and
// FORMAT.md's table of them all take their columns, in this order, from
// here; tests hold FORMAT.md and the Python package's dtype to it. A column
// is a float64 or an int64 field of MacroRecord; `phase`, a string, ends
// every row after them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "grainlog/log_format/records.h"

namespace grainlog::log {

struct MacroColumn {
  const char* name;
  double MacroRecord::*real;      // a float64 column, or
  int64_t MacroRecord::*integer;  // an int64 one
  const char* csv_format;         // printf format in macro.csv

  double valueOf(const MacroRecord& m) const { return real ? m.*real : static_cast<double>(m.*integer); }
};

inline constexpr std::array<MacroColumn, 15> kMacroColumns{{
    {"step", nullptr, &MacroRecord::step, "%lld"},
    {"time", &MacroRecord::time, nullptr, "%.10g"},
    {"sigma_xx", &MacroRecord::sigma_xx, nullptr, "%.10g"},
    {"sigma_yy", &MacroRecord::sigma_yy, nullptr, "%.10g"},
    {"sigma_xy", &MacroRecord::sigma_xy, nullptr, "%.10g"},
    {"tau", &MacroRecord::tau, nullptr, "%.10g"},
    {"eps1", &MacroRecord::eps1, nullptr, "%.10g"},
    {"dS_S0", &MacroRecord::dS_S0, nullptr, "%.10g"},
    {"inertial_number", &MacroRecord::inertial_number, nullptr, "%.6g"},
    {"phi", &MacroRecord::phi, nullptr, "%.10g"},
    {"z_star", &MacroRecord::z_star, nullptr, "%.6g"},
    {"rattler_fraction", &MacroRecord::rattler_fraction, nullptr, "%.6g"},
    {"sliding_fraction", &MacroRecord::sliding_fraction, nullptr, "%.6g"},
    {"contacts", nullptr, &MacroRecord::contacts, "%lld"},
    {"kinetic_energy", &MacroRecord::kinetic_energy, nullptr, "%.6g"},
}};

// The float64 columns, in order: what the stream's codec XORs row by row.
inline constexpr size_t kMacroRealColumns = 13;

}  // namespace grainlog::log
