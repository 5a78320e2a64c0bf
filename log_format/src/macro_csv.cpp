#include "grainlog/log_format/macro_csv.h"

#include <cstdio>

namespace grainlog::log {

std::string macroCsvRow(const MacroRecord& m) {
  char row[512];
  std::snprintf(row, sizeof row,
                "%lld,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.6g,%.10g,%.6g,%.6g,%.6g,%lld,%.6g,%s\n",
                static_cast<long long>(m.step), m.time, m.sigma_xx, m.sigma_yy, m.sigma_xy, m.tau, m.eps1, m.dS_S0,
                m.inertial_number, m.phi, m.z_star, m.rattler_fraction, m.sliding_fraction,
                static_cast<long long>(m.contacts), m.kinetic_energy, m.phase.c_str());
  return row;
}

}  // namespace grainlog::log
