// Whether a run's log was made with the config the campaign file plans for
// it now: a group's dsigma1 changed after some of its runs were made would
// otherwise mix two experiments in one group, the done runs skipped and the
// killed ones resumed with the old value.
#pragma once

#include <string>
#include <vector>

#include "grainlog/campaign/campaign_spec.h"
#include "grainlog/campaign/run_plan.h"

namespace grainlog::campaign {

struct ConfigDrift {
  std::string key, planned, logged;
};

// The keys in which `run`'s run.ini (every key in effect when its log was
// made) differs from what the campaign plans for it: the base config, then
// the group's size, seed, rate and keys; output.* and run.threads, which
// change no result, aside. Numbers compare by value, a packing file by
// its name. Empty for a run not yet started.
std::vector<ConfigDrift> configDrift(const CampaignSpec& spec, const PlannedRun& run);

// "KEY = logged in the log, planned in the campaign file; ..."
std::string describeDrift(const std::vector<ConfigDrift>& drift);

}  // namespace grainlog::campaign
