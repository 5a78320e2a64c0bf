#include "grainlog/vocabulary/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace grainlog::log {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool unitDensity(const std::vector<double>& radius, const std::vector<double>& mass) {
  if (radius.size() != mass.size()) return false;
  for (size_t k = 0; k < radius.size(); ++k)
    if (std::fabs(mass[k] - kPi * radius[k] * radius[k]) > 1e-12 * mass[k]) return false;
  return true;
}

}  // namespace

std::string unitsDescription(const std::vector<double>& radius, const std::vector<double>& mass) {
  const double dmax = radius.empty() ? 1.0 : 2.0 * *std::max_element(radius.begin(), radius.end());
  const bool density_one = unitDensity(radius, mass);
  if (dmax <= 1.0 && density_one) return "sigma3 = 1, Dmax = 1, 2D mass density = 1";
  char text[200];
  std::snprintf(text, sizeof text, "sigma3 = 1; lengths in the packing's own unit, largest diameter %.17g; %s", dmax,
                density_one ? "2D mass density = 1" : "masses as the packing gives them");
  return text;
}

}  // namespace grainlog::log
