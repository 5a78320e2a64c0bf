// An enum's words in config files and on the command line: one table per
// enum (its values and their words, in the order help texts list them) and
// the lookups both ways, written once for every enum.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace grainlog {

template <typename Enum>
struct Word {
  Enum value;
  const char* name;
};

template <typename Enum, size_t N>
using Words = std::array<Word<Enum>, N>;

// The word of `value` (every value of the enum has one in its table).
template <typename Enum, size_t N>
constexpr const char* nameOf(const Words<Enum, N>& words, Enum value) {
  for (const Word<Enum>& w : words)
    if (w.value == value) return w.name;
  return "?";
}

// The value whose word is `name`, if any.
template <typename Enum, size_t N>
std::optional<Enum> valueOf(const Words<Enum, N>& words, std::string_view name) {
  for (const Word<Enum>& w : words)
    if (name == w.name) return w.value;
  return std::nullopt;
}

// "a, b or c": what a key takes, for its error message.
template <typename Enum, size_t N>
std::string wordList(const Words<Enum, N>& words) {
  std::string list;
  for (size_t k = 0; k < N; ++k) list += (k == 0 ? "" : k + 1 == N ? " or " : ", ") + std::string(words[k].name);
  return list;
}

}  // namespace grainlog
