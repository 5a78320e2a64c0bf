// macro.csv: one row per macro sample, flushed as written, so a killed run
// keeps every row it reported. Row format: log_format/macro_csv.h.
#pragma once

#include <cstdio>
#include <string>

#include "grainlog/engine/protocols/observables.h"

namespace grainlog::app {

class MacroCsvWriter {
 public:
  explicit MacroCsvWriter(const std::string& path);
  ~MacroCsvWriter();
  MacroCsvWriter(const MacroCsvWriter&) = delete;
  MacroCsvWriter& operator=(const MacroCsvWriter&) = delete;

  void write(const MacroRow& m);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace grainlog::app
