// A campaign: an ensemble of engine runs (sizes x loading rates x seeds)
// described by one INI file.
//
//   [campaign]
//   name = small                 ; letters, digits, '_' and '-'
//   base = paper_2500.ini        ; engine config, relative to this file
//   output = runs/campaign_small ; relative to the working directory
//   first_seed = 1
//   threads_per_run = 1
//   summaries = results/small    ; optional: a run summary per finished run,
//                                ; SUMMARIES/GROUP/seed_SEED.h5 (grainlog-reanalyze summarize)
//   drop_snapshots = false       ; true: delete a run's snapshots once summarized
//
//   [group.n1000]                ; one folder of runs per group
//   grains = 1000                ; grains.count
//   dsigma1 = 1e-6               ; biaxial.dsigma1
//   samples = 32                 ; seeds first_seed .. first_seed + 31
//   biaxial.stop_tau = 4         ; any other key: an engine override
//
//   [group.n1000_fast]
//   grains = 1000
//   dsigma1 = 5e-6
//   samples = 8
//   prepared_by = n1000          ; optional: seed s continues the preparation of
//                                ; n1000's seed s (grains.from_run) once that run has
//                                ; its prepared.h5, else prepares the same packing
//                                ; itself: the same test bit for bit either way
//
//   [slurm]                      ; optional: #SBATCH --KEY=VALUE lines
//   time = 12:00:00              ; time, partition, account, qos, mem
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <utility>
#include <vector>

namespace grainlog::campaign {

using EngineOverride = std::pair<std::string, std::string>;  // section.key, value

struct RunGroup {
  std::string name;
  int64_t grains = 0;
  double dsigma1 = 0.0;
  int64_t samples = 0;
  std::vector<EngineOverride> overrides;  // in file order
  std::string prepared_by;                // a group whose preparations this one continues; empty: none
};

struct CampaignSpec {
  std::string name;
  std::filesystem::path base_config;  // resolved against the campaign file's folder
  std::filesystem::path output;
  int64_t first_seed = 1;
  int threads_per_run = 1;
  std::filesystem::path summaries;  // empty: no summaries
  bool drop_snapshots = false;
  std::vector<RunGroup> groups;                            // in file order
  std::vector<std::pair<std::string, std::string>> slurm;  // sbatch option, value
};

// Throws InputError naming the key and the value on any bad entry.
CampaignSpec parseCampaign(std::istream& in, const std::filesystem::path& campaign_dir);
CampaignSpec readCampaign(const std::filesystem::path& file);

}  // namespace grainlog::campaign
