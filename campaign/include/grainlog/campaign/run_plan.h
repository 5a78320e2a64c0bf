// The runs of a campaign, numbered in a fixed order (groups in file order,
// then seeds): the number is the Slurm array index and the manifest's row.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "grainlog/campaign/campaign_spec.h"

namespace grainlog::campaign {

struct PlannedRun {
  size_t index = 0;
  const RunGroup* group = nullptr;
  int64_t seed = 0;
  std::filesystem::path dir;  // output/GROUP/seed_SEED: the run's output.dir
};

std::vector<PlannedRun> planRuns(const CampaignSpec& spec);

// prepared_by: the run whose preparation `run` continues (the same seed in
// that group); empty for a group that prepares its own packings.
std::filesystem::path preparationSource(const CampaignSpec& spec, const PlannedRun& run);
// Whether `run` starts from that run's prepared.h5 (grains.from_run) when it
// starts now: once the source has one. Before, it prepares the same packing
// itself, which gives the same biaxial test.
bool continuesPreparation(const CampaignSpec& spec, const PlannedRun& run);

// The engine's arguments for a fresh run (after the program name).
std::vector<std::string> freshRunArguments(const CampaignSpec& spec, const PlannedRun& run);
// ... and for continuing a killed one from its log.
std::vector<std::string> resumeArguments(const CampaignSpec& spec, const PlannedRun& run);

// manifest.csv: run,group,grains,dsigma1,seed,dir (one row per run).
std::string manifestCsv(const std::vector<PlannedRun>& runs);

}  // namespace grainlog::campaign
