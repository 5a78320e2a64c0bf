#include "grainlog/vocabulary/input_error.h"

#include <cstdio>
#include <cstdlib>

namespace grainlog {

std::string invalidValue(const std::string& key, const std::string& value, const std::string& why) {
  return key + " = " + value + ": " + why;
}

std::string formatNumber(double value) {
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace grainlog
