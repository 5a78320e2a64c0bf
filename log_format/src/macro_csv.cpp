#include "grainlog/log_format/macro_csv.h"

#include <cstdio>

#include "grainlog/vocabulary/macro_row.h"

namespace grainlog::log {

std::string macroCsvHeader() {
  std::string header;
  for (const MacroColumn& c : kMacroColumns) header += std::string(c.name) + ",";
  return header + "phase";
}

std::string macroCsvRow(const MacroRow& m) {
  std::string row;
  char field[64];
  for (const MacroColumn& c : kMacroColumns) {
    if (c.real)
      std::snprintf(field, sizeof field, c.csv_format, m.*c.real);
    else
      std::snprintf(field, sizeof field, c.csv_format, static_cast<long long>(m.*c.integer));
    row += field;
    row += ',';
  }
  return row + nameOf(kPhaseWords, m.phase) + "\n";
}

}  // namespace grainlog::log
