#include "grainlog/campaign/slurm_script.h"

#include <algorithm>
#include <cassert>

namespace grainlog::campaign {

namespace {

// Single quotes for the shell; a quote inside becomes '\''.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Sorted indices as sbatch's --array list: "0-7,12-15".
std::string arrayList(const std::vector<size_t>& indices) {
  std::string list;
  for (size_t k = 0; k < indices.size();) {
    size_t last = k;
    while (last + 1 < indices.size() && indices[last + 1] == indices[last] + 1) ++last;
    list += (list.empty() ? "" : ",") + std::to_string(indices[k]) +
            (last > k ? "-" + std::to_string(indices[last]) : std::string());
    k = last + 1;
  }
  return list;
}

// The #SBATCH lines every job shares but its name, array and output file.
std::string jobOptions(const CampaignSpec& spec, const std::string& name, const std::vector<size_t>& array,
                       const std::string& output) {
  std::string text = "#SBATCH --job-name=" + name + "\n";
  text += "#SBATCH --array=" + arrayList(array) + "\n";
  text += "#SBATCH --ntasks=1\n";
  text += "#SBATCH --cpus-per-task=" + std::to_string(spec.threads_per_run) + "\n";
  text += "#SBATCH --output=" + output + "\n";
  for (const auto& [key, value] : spec.slurm) text += "#SBATCH --" + key + "=" + value + "\n";
  return text;
}

// `grainlog-campaign ... --task TASK`.
std::string taskCommand(const SlurmSettings& s, const std::string& task) {
  return "exec " + quoted(s.campaign_program.string()) + " " + quoted(s.campaign_file.string()) + " --output " +
         quoted(s.output.string()) + " --sim " + quoted(s.engine.string()) +
         (s.summaries.empty()
              ? std::string()
              : " --reanalyze " + quoted(s.reanalyzer.string()) + " --summaries " + quoted(s.summaries.string())) +
         " --task " + task + "\n";
}

const char* kResubmitting = "# Resubmitting skips finished runs and resumes killed ones from their logs.\n";

// campaign.sbatch: every run that prepares its own packing.
SlurmJob firstJob(const CampaignSpec& spec, const SlurmSettings& s, const std::vector<PlannedRun>& runs) {
  std::vector<size_t> own;
  for (const PlannedRun& run : runs)
    if (run.group->prepared_by.empty()) own.push_back(run.index);
  const size_t continuing = runs.size() - own.size();
  SlurmJob job{"campaign.sbatch", "#!/bin/bash\n", false};
  job.text += "# Campaign '" + spec.name + "': " + std::to_string(runs.size()) + " runs, one Slurm array task each" +
              (continuing == 0 ? std::string(".\n")
                               : "; the " + std::to_string(own.size()) + " here prepare their own packings, the " +
                                     std::to_string(continuing) + " in campaign_GROUP.sbatch continue them.\n");
  job.text += "# Submit: " +
              (continuing == 0 ? "sbatch " + quoted((s.output / job.file).string())
                               : "bash " + quoted((s.output / "submit.sh").string()) + " (every job, in order)") +
              "\n";
  job.text += kResubmitting;
  job.text += jobOptions(spec, "grainlog-" + spec.name, own, s.output.string() + "/slurm/task_%a.out");
  job.text += taskCommand(s, "\"$SLURM_ARRAY_TASK_ID\"");
  return job;
}

// campaign_GROUP.sbatch of a prepared_by group: its array task K (the
// source's run number) runs the run that continues run K.
SlurmJob continuingJob(const CampaignSpec& spec, const SlurmSettings& s, const std::vector<PlannedRun>& runs,
                       const RunGroup& group) {
  std::vector<size_t> sources;
  std::string map;
  for (const PlannedRun& run : runs) {
    if (run.group != &group) continue;
    const auto source = std::find_if(runs.begin(), runs.end(), [&](const PlannedRun& r) {
      return r.group->name == group.prepared_by && r.seed == run.seed;
    });
    assert(source != runs.end() && "the spec checks that the source group has every seed");
    sources.push_back(source->index);
    map += (map.empty() ? "" : " ") + ("[" + std::to_string(source->index) + "]=" + std::to_string(run.index));
  }
  SlurmJob job{"campaign_" + group.name + ".sbatch", "#!/bin/bash\n", true};
  job.text += "# Campaign '" + spec.name + "', group '" + group.name + "': " + std::to_string(sources.size()) +
              " runs, each continuing the preparation of the run of its seed in group '" + group.prepared_by + "'.\n";
  job.text +=
      "# Array task K runs the run that continues run K, once run K has completed (submit.sh "
      "submits this job with --dependency=aftercorr on campaign.sbatch's).\n";
  job.text += kResubmitting;
  job.text += jobOptions(spec, "grainlog-" + spec.name + "-" + group.name, sources,
                         s.output.string() + "/slurm/" + group.name + "_after_task_%a.out");
  job.text += "continuing=(" + map + ")\n";
  job.text += taskCommand(s, "\"${continuing[$SLURM_ARRAY_TASK_ID]}\"");
  return job;
}

}  // namespace

std::vector<SlurmJob> slurmJobs(const CampaignSpec& spec, const SlurmSettings& s, const std::vector<PlannedRun>& runs) {
  std::vector<SlurmJob> jobs{firstJob(spec, s, runs)};
  for (const RunGroup& group : spec.groups)
    if (!group.prepared_by.empty()) jobs.push_back(continuingJob(spec, s, runs, group));
  return jobs;
}

std::string slurmSubmitScript(const CampaignSpec& spec, const SlurmSettings& s, const std::vector<SlurmJob>& jobs) {
  std::string text = "#!/bin/bash\n";
  text += "# Campaign '" + spec.name +
          "': submits its Slurm jobs. A run continuing another's preparation starts "
          "once that run has completed.\n";
  text += "set -euo pipefail\n";
  text += "first=$(sbatch --parsable " + quoted((s.output / jobs.front().file).string()) + ")\n";
  text += "first=${first%%;*}  # the job id, less a cluster name\n";
  text += "echo \"submitted " + jobs.front().file + ": job $first\"\n";
  for (const SlurmJob& job : jobs)
    if (job.after_first)
      text += "sbatch --dependency=aftercorr:\"$first\" " + quoted((s.output / job.file).string()) + "\n";
  return text;
}

}  // namespace grainlog::campaign
