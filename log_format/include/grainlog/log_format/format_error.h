#pragma once

#include <stdexcept>

namespace grainlog::log {

// A file that is not ours, is damaged, or is of a newer major version.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grainlog::log
