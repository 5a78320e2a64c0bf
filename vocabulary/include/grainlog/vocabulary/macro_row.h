// The macro series' row, declared once: the engine samples into it
// (engine/protocols/observables.h), the stream's codec (log_format's
// records.cpp), macro.csv, the run summary's table and FORMAT.md's
// description of them take its columns, in this order, from kMacroColumns;
// tests hold FORMAT.md and the Python package's dtype to it. A column is a
// float64 or an int64 field; `phase`, a word, ends every row after them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "grainlog/vocabulary/run_phase.h"

namespace grainlog {

// One sample of the macro observables. Stresses in units of sigma3
// (compression positive), the internal stress of contacts and motion;
// strains dimensionless.
struct MacroRow {
  int64_t step = 0;
  double time = 0.0;
  double sigma_xx = 0.0, sigma_yy = 0.0, sigma_xy = 0.0;
  double tau = 0.0;              // the imposed deviator sigma1_ext - sigma3_ext
  double eps1 = 0.0;             // (h_y0 - h_y) / h_y0
  double dS_S0 = 0.0;            // (S - S0) / S0
  double inertial_number = 0.0;  // |d eps1 / dt| sqrt(mbar / sigma3) over the last macro interval
  double phi = 0.0;
  double z_star = 0.0;
  double rattler_fraction = 0.0;
  double sliding_fraction = 0.0;  // sliding / force-carrying contacts
  int64_t contacts = 0;           // force-carrying contacts
  double kinetic_energy = 0.0;    // fluctuating, translational + rotational
  RunPhase phase = RunPhase::kPrepare;
};

struct MacroColumn {
  const char* name;
  double MacroRow::*real;      // a float64 column, or
  int64_t MacroRow::*integer;  // an int64 one
  const char* csv_format;      // printf format in macro.csv

  double valueOf(const MacroRow& m) const { return real ? m.*real : static_cast<double>(m.*integer); }
};

inline constexpr std::array<MacroColumn, 15> kMacroColumns{{
    {"step", nullptr, &MacroRow::step, "%lld"},
    {"time", &MacroRow::time, nullptr, "%.10g"},
    {"sigma_xx", &MacroRow::sigma_xx, nullptr, "%.10g"},
    {"sigma_yy", &MacroRow::sigma_yy, nullptr, "%.10g"},
    {"sigma_xy", &MacroRow::sigma_xy, nullptr, "%.10g"},
    {"tau", &MacroRow::tau, nullptr, "%.10g"},
    {"eps1", &MacroRow::eps1, nullptr, "%.10g"},
    {"dS_S0", &MacroRow::dS_S0, nullptr, "%.10g"},
    {"inertial_number", &MacroRow::inertial_number, nullptr, "%.6g"},
    {"phi", &MacroRow::phi, nullptr, "%.10g"},
    {"z_star", &MacroRow::z_star, nullptr, "%.6g"},
    {"rattler_fraction", &MacroRow::rattler_fraction, nullptr, "%.6g"},
    {"sliding_fraction", &MacroRow::sliding_fraction, nullptr, "%.6g"},
    {"contacts", nullptr, &MacroRow::contacts, "%lld"},
    {"kinetic_energy", &MacroRow::kinetic_energy, nullptr, "%.6g"},
}};

// The float64 columns' count: what the stream's codec XORs row by row.
constexpr size_t macroRealColumnCount() {
  size_t n = 0;
  for (const MacroColumn& c : kMacroColumns) n += c.real ? 1 : 0;
  return n;
}
inline constexpr size_t kMacroRealColumns = macroRealColumnCount();

}  // namespace grainlog
