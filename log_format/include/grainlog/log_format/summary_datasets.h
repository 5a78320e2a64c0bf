// The run summary's datasets, declared once: run_summary.cpp writes and
// reads them by these paths and column lists, and tests hold the written
// file, FORMAT.md's table and the Python package's reader to this table.
#pragma once

#include <array>

namespace grainlog::log {

struct SummaryDataset {
  const char* path;  // below the file's root
  const char* type;  // float64, int64 or int32
};

inline constexpr std::array<SummaryDataset, 12> kSummaryDatasets{{
    {"macro/values", "float64"},
    {"macro/phase", "int32"},
    {"macro/slip_events", "int64"},
    {"crossovers/study", "int32"},
    {"crossovers/values", "float64"},
    {"crossovers/bound", "int32"},
    {"crossovers/decay", "float64"},
    {"overlaps/step", "int64"},
    {"overlaps/contacts", "int64"},
    {"overlaps/slid", "int64"},
    {"overlaps/slid_by_tau_c", "int64"},
    {"overlaps/slid_to_end", "int64"},
}};

// The columns of /crossovers/values and /crossovers/decay (their
// attributes `columns` and `decay_columns`).
inline constexpr const char* kCrossoverColumnNames = "state,delta,xi,size,l_star,l_star_null,decay_exponent";
inline constexpr const char* kDecayColumnNames = "state,delta,q,exponent";
inline constexpr size_t kCrossoverColumns = 7;
inline constexpr size_t kDecayColumns = 4;

}  // namespace grainlog::log
