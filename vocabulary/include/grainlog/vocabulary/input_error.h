// Exceptions are used only at the edges: configuration, input files, I/O.
// The step loop reports physics trouble through StepStatus instead.
#pragma once

#include <stdexcept>
#include <string>

namespace grainlog {

// Invalid user input (a config key, a packing file): the program exits with
// status 2 and writes nothing.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "key = value: why" in one place, so every message has the same shape.
std::string invalidValue(const std::string& key, const std::string& value, const std::string& why);

// Shortest text that reads back as the same double (%.17g trimmed).
std::string formatNumber(double value);

}  // namespace grainlog
