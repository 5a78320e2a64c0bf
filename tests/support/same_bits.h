// Bit-for-bit equality of two arrays (NaN == NaN, -0 != +0): what the
// determinism and equivalence tests promise.
#pragma once

#include <cstring>
#include <vector>

namespace grainlog::testing {

template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace grainlog::testing
