#include "option_ranges.h"

#include <algorithm>
#include <stdexcept>

#include "grainlog/reanalysis/common/text_values.h"
#include "grainlog/vocabulary/assertions.h"

namespace grainlog::reanalysis::app {

const OptionRange& optionRange(const std::string& name) {
  const auto it = std::find_if(kOptionRanges.begin(), kOptionRanges.end(),
                               [&](const OptionRange& r) { return name == r.name; });
  GRAINLOG_ASSERT(it != kOptionRanges.end(), "every ranged option has its row");
  return *it;
}

void requireInRange(const std::string& name, double value) {
  const OptionRange& range = optionRange(name);
  if (const std::optional<std::string> why = numberProblem(range.kind, range.check, value))
    throw std::invalid_argument("--" + name + " " + showNumber(value) + ": " + *why);
}

}  // namespace grainlog::reanalysis::app
