// Slurm job arrays for a campaign: one array task per run, each running
// `grainlog-campaign CAMPAIGN.ini --task K`, which skips, resumes or starts
// run K exactly as the local pool does. Resubmitting after a partial run
// finishes what is left.
//
// A group that continues another's preparations (prepared_by) gets an
// array of its own, submitted with --dependency=aftercorr on the first, so
// that each of its runs starts once the run whose preparation it continues
// has completed; submitted together, the runs would all start before any
// source is prepared and prepare their packings themselves.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "grainlog/campaign/campaign_spec.h"
#include "grainlog/campaign/run_plan.h"

namespace grainlog::campaign {

struct SlurmSettings {
  std::filesystem::path campaign_program;  // absolute
  std::filesystem::path campaign_file;     // absolute
  std::filesystem::path engine;            // absolute
  std::filesystem::path reanalyzer;        // absolute
  std::filesystem::path output;            // absolute
  std::filesystem::path summaries;         // absolute; empty: none
};

// One sbatch script.
struct SlurmJob {
  std::string file;  // its name in the campaign's output folder
  std::string text;
  // Its array task K runs the run continuing run K's preparation, after
  // task K of the first job (aftercorr).
  bool after_first = false;
};

// The first job holds every run that prepares its own packing (campaign.sbatch);
// each prepared_by group follows in a job of its own (campaign_GROUP.sbatch).
std::vector<SlurmJob> slurmJobs(const CampaignSpec& spec, const SlurmSettings& settings,
                                const std::vector<PlannedRun>& runs);

// submit.sh: submits the first job, then every other one depending on it
// task by task. Only needed when there is more than one job.
std::string slurmSubmitScript(const CampaignSpec& spec, const SlurmSettings& settings,
                              const std::vector<SlurmJob>& jobs);

}  // namespace grainlog::campaign
