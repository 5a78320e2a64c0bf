// macro.csv: one row per macro sample, flushed as written, so a killed run
// keeps every row it reported.
#pragma once

#include <cstdio>
#include <string>

#include "grainlog/engine/observables.h"

namespace grainlog::app {

inline constexpr const char* kMacroHeader =
    "step,time,sigma_xx,sigma_yy,sigma_xy,tau,eps1,dS_S0,inertial_number,phi,z_star,rattler_fraction,"
    "sliding_fraction,contacts,kinetic_energy,phase";

class MacroCsvWriter {
 public:
  explicit MacroCsvWriter(const std::string& path);
  ~MacroCsvWriter();
  MacroCsvWriter(const MacroCsvWriter&) = delete;
  MacroCsvWriter& operator=(const MacroCsvWriter&) = delete;

  void write(const MacroSample& m);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace grainlog::app
