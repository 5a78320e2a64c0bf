// The numbers of a campaign file and of grainlog-campaign's command line,
// and the values each takes, in one place (the config keys' KeyCheck):
// each is read through numberOf, which refuses a value outside its row
// naming the key and the value; Campaign.EveryNumberRefusesWhatItsRangeRefuses
// feeds each of them nan, inf, 0, a negative and a huge value.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "grainlog/vocabulary/config_keys.h"

namespace grainlog::campaign {

struct CampaignNumber {
  const char* name;  // a [campaign] key, a group's key as group.KEY, or an option as --NAME
  KeyKind kind;      // kInteger or kReal
  KeyCheck check;
};

inline constexpr std::array<CampaignNumber, 7> kCampaignNumbers{{
    {"campaign.first_seed", KeyKind::kInteger, within(0, 4611686018427387904.0, "[]", "seeds count up from it")},
    {"campaign.threads_per_run", KeyKind::kInteger, within(1, 1024, "[]", "the engine's run.threads")},
    {"group.grains", KeyKind::kInteger, within(2, 2147483648.0, "[]", "grain ids are 32-bit")},
    {"group.dsigma1", KeyKind::kReal, kPositive},
    // A typo must not plan more runs than memory holds.
    {"group.samples", KeyKind::kInteger, within(1, 1000000, "[]", "runs a group")},
    {"--jobs", KeyKind::kInteger, within(1, 4096, "[]")},
    {"--task", KeyKind::kInteger, atLeast(0, "a run number")},
}};

// `text` as the number of row `row`, or an InputError "KEY = TEXT: why"
// (`key` as the file or the command line spells it).
double numberOf(const std::string& row, const std::string& key, const std::string& text);

}  // namespace grainlog::campaign
