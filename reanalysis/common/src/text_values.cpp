#include "grainlog/reanalysis/common/text_values.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace grainlog::reanalysis {

std::vector<std::string> splitList(const std::string& text, const std::string& what) {
  std::vector<std::string> items;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    if (item.empty()) throw std::invalid_argument(what + " '" + text + "': empty item in the list");
    items.push_back(item);
    begin = end + 1;
  }
  return items;
}

double parseNumber(const std::string& text, const std::string& what) {
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  return value;
}

std::string showNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace grainlog::reanalysis
