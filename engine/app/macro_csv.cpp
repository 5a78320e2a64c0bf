#include "macro_csv.h"

#include <cerrno>
#include <cstring>

#include "grainlog/engine/errors.h"

namespace grainlog::app {

MacroCsvWriter::MacroCsvWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  std::fprintf(file_, "%s\n", kMacroHeader);
  std::fflush(file_);
}

MacroCsvWriter::~MacroCsvWriter() {
  if (file_) std::fclose(file_);
}

void MacroCsvWriter::write(const MacroSample& m) {
  std::fprintf(file_, "%lld,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.6g,%.10g,%.6g,%.6g,%.6g,%ld,%.6g,%s\n",
               static_cast<long long>(m.step), m.time, m.stress.xx, m.stress.yy, m.stress.xy, m.tau, m.eps1, m.dS_S0,
               m.inertial_number, m.phi, m.z_star, m.rattler_fraction, m.sliding_fraction, m.contacts,
               m.kinetic_energy, m.phase.c_str());
  if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace grainlog::app
