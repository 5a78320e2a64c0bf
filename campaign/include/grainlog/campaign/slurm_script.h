// A Slurm job array for a campaign: one array task per run, each running
// `grainlog-campaign CAMPAIGN.ini --task K`, which skips, resumes or starts
// run K exactly as the local pool does. Resubmitting the script after a
// partial run finishes what is left.
#pragma once

#include <filesystem>
#include <string>

#include "grainlog/campaign/campaign_spec.h"

namespace grainlog::campaign {

struct SlurmSettings {
  std::filesystem::path campaign_program;  // absolute
  std::filesystem::path campaign_file;     // absolute
  std::filesystem::path engine;            // absolute
  std::filesystem::path reanalyzer;        // absolute
  std::filesystem::path output;            // absolute
  std::filesystem::path summaries;         // absolute; empty: none
  size_t run_count = 0;
};

std::string slurmScript(const CampaignSpec& spec, const SlurmSettings& settings);

}  // namespace grainlog::campaign
