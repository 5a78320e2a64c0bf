// Numbers and lists as users write them on the command line, and numbers
// as error messages show them.
#pragma once

#include <string>
#include <vector>

namespace grainlog::reanalysis {

// The items of a comma-separated list; `what` names the option in errors.
std::vector<std::string> splitList(const std::string& text, const std::string& what);
// A finite number filling `text` exactly.
double parseNumber(const std::string& text, const std::string& what);
// A value as a user would write it (%g: 1e-09, 0.25, 2.4).
std::string showNumber(double value);

}  // namespace grainlog::reanalysis
