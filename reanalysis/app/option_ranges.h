// The numeric options of every grainlog-reanalyze command and the values
// each takes, in one place: an option's value is checked against its row
// as the command line is parsed (rangedValue), naming the option and the
// value; OptionRanges.EveryOptionRefusesWhatItsRangeRefuses feeds each of
// them nan, inf, 0, a negative and a huge value through its command. The
// lists (--q, --deltas, --windows) are checked where they are parsed.
#pragma once

#include <array>
#include <boost/program_options.hpp>
#include <string>

#include "grainlog/vocabulary/config_keys.h"

namespace grainlog::reanalysis::app {

struct OptionRange {
  const char* name;     // the option, without its dashes
  const char* command;  // a command line that takes it, VALUE its value (for the test)
  KeyKind kind;         // kReal or kInteger
  KeyCheck check;
};

inline constexpr std::array<OptionRange, 14> kOptionRanges{{
    {"tau-c", "summarize LOG --out OUT --tau-c VALUE", KeyKind::kReal, kPositive},
    {"quasi-static-I", "summarize LOG --out OUT --quasi-static-I VALUE", KeyKind::kReal,
     within(0, 1, "()", "I is a ratio of time scales, the quasi-static range far below 1 (the paper's: 1e-4)")},
    {"null-seed", "summarize LOG --out OUT --null-seed VALUE", KeyKind::kInteger, atLeast(0)},
    // Boxes much smaller than a grain hold no grain centre: the micro-scale
    // is about one mesh element (the paper's smallest L is 1.1 Dmax).
    {"smallest-box", "summarize LOG --out OUT --smallest-box VALUE", KeyKind::kReal, atLeast(0.25, "in Dmax")},
    {"box-ratio", "summarize LOG --out OUT --box-ratio VALUE", KeyKind::kReal, within(1, kUnbounded, "()")},
    {"init-spacing", "summarize LOG --out OUT --init-spacing VALUE", KeyKind::kReal,
     within(0, 1, "[)", "an axial strain; 0 means the largest window")},
    {"bootstrap", "collapse LOG --out OUT --bootstrap VALUE", KeyKind::kInteger, within(0, 100000, "[]")},
    {"seed", "collapse LOG --out OUT --seed VALUE", KeyKind::kInteger, atLeast(0)},
    {"region", "figures LOG --out OUT --region VALUE", KeyKind::kReal, kPositive},
    {"W", "map LOG --field strain --state delta:0.1 --window 1p --out OUT.png --W VALUE", KeyKind::kReal, kPositive},
    {"interval", "inspect LOG --follow --interval VALUE", KeyKind::kReal, within(0, 86400, "(]", "seconds")},
    {"idle-timeout", "inspect LOG --follow --idle-timeout VALUE", KeyKind::kReal, within(0, 1e9, "(]", "seconds")},
    {"from-step", "events LOG --from-step VALUE", KeyKind::kInteger, atLeast(0)},
    {"to-step", "events LOG --to-step VALUE", KeyKind::kInteger, atLeast(0)},
}};

// The row of `name` (an assertion failure for an option the table lacks).
const OptionRange& optionRange(const std::string& name);

// invalid_argument "--NAME VALUE: must be ..." where `value` is outside the row's range.
void requireInRange(const std::string& name, double value);

// A value of option `name`, checked against its row as it is parsed.
template <typename T>
boost::program_options::typed_value<T>* rangedValue(const char* name, T* target) {
  return boost::program_options::value<T>(target)->notifier(
      [name](const T& value) { requireInRange(name, static_cast<double>(value)); });
}

}  // namespace grainlog::reanalysis::app
