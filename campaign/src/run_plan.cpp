#include "grainlog/campaign/run_plan.h"

#include <cstdio>

#include "grainlog/vocabulary/input_error.h"

namespace grainlog::campaign {

namespace {

std::string seedFolder(int64_t seed) {
  char name[32];
  std::snprintf(name, sizeof name, "seed_%04lld", static_cast<long long>(seed));
  return name;
}

// The shortest text that reads back as the very same double.
std::string exact(double x) {
  return formatNumber(x);
}

}  // namespace

std::vector<PlannedRun> planRuns(const CampaignSpec& spec) {
  std::vector<PlannedRun> runs;
  for (const RunGroup& group : spec.groups)
    for (int64_t k = 0; k < group.samples; ++k) {
      const int64_t seed = spec.first_seed + k;
      runs.push_back({runs.size(), &group, seed, spec.output / group.name / seedFolder(seed)});
    }
  return runs;
}

std::filesystem::path preparationSource(const CampaignSpec& spec, const PlannedRun& run) {
  if (run.group->prepared_by.empty()) return {};
  return spec.output / run.group->prepared_by / seedFolder(run.seed);
}

bool continuesPreparation(const CampaignSpec& spec, const PlannedRun& run) {
  const std::filesystem::path source = preparationSource(spec, run);
  return !source.empty() && std::filesystem::exists(source / "prepared.h5");
}

std::vector<std::string> freshRunArguments(const CampaignSpec& spec, const PlannedRun& run) {
  std::vector<std::string> args = {spec.base_config.string(),
                                   "--grains.count=" + std::to_string(run.group->grains),
                                   "--grains.seed=" + std::to_string(run.seed),
                                   "--biaxial.dsigma1=" + exact(run.group->dsigma1),
                                   "--run.threads=" + std::to_string(spec.threads_per_run),
                                   "--output.dir=" + run.dir.string()};
  for (const EngineOverride& o : run.group->overrides) args.push_back("--" + o.first + "=" + o.second);
  if (continuesPreparation(spec, run)) {
    args.push_back("--grains.from_run=" + preparationSource(spec, run).string());
    args.push_back("--run.protocol=biaxial");
  }
  args.push_back("--overwrite");  // a run without a resumable log starts over
  return args;
}

std::vector<std::string> resumeArguments(const CampaignSpec& spec, const PlannedRun& run) {
  return {"--resume", run.dir.string(), "--run.threads=" + std::to_string(spec.threads_per_run)};
}

std::string manifestCsv(const std::vector<PlannedRun>& runs) {
  std::string csv = "run,group,grains,dsigma1,seed,dir\n";
  for (const PlannedRun& r : runs)
    csv += std::to_string(r.index) + "," + r.group->name + "," + std::to_string(r.group->grains) + "," +
           exact(r.group->dsigma1) + "," + std::to_string(r.seed) + "," + r.dir.string() + "\n";
  return csv;
}

}  // namespace grainlog::campaign
