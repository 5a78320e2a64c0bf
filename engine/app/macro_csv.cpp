#include "macro_csv.h"

#include <cerrno>
#include <cstring>

#include "grainlog/engine/log_bridge/log_records.h"
#include "grainlog/log_format/macro_csv.h"
#include "grainlog/vocabulary/input_error.h"

namespace grainlog::app {

MacroCsvWriter::MacroCsvWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  std::fprintf(file_, "%s\n", log::macroCsvHeader().c_str());
  std::fflush(file_);
}

MacroCsvWriter::~MacroCsvWriter() {
  if (file_) std::fclose(file_);
}

void MacroCsvWriter::write(const MacroRow& m) {
  const std::string row = log::macroCsvRow(m);
  if (std::fputs(row.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace grainlog::app
