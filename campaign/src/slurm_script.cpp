#include "grainlog/campaign/slurm_script.h"

namespace grainlog::campaign {

namespace {

// Single quotes for the shell; a quote inside becomes '\''.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string slurmScript(const CampaignSpec& spec, const SlurmSettings& s) {
  const std::string output = s.output.string();
  std::string text = "#!/bin/bash\n";
  text += "# Campaign '" + spec.name + "': " + std::to_string(s.run_count) + " runs, one Slurm array task each.\n";
  text += "# Submit: sbatch " + quoted((s.output / "campaign.sbatch").string()) + "\n";
  text += "# Resubmitting skips finished runs and resumes killed ones from their logs.\n";
  text += "#SBATCH --job-name=grainlog-" + spec.name + "\n";
  text += "#SBATCH --array=0-" + std::to_string(s.run_count - 1) + "\n";
  text += "#SBATCH --ntasks=1\n";
  text += "#SBATCH --cpus-per-task=" + std::to_string(spec.threads_per_run) + "\n";
  text += "#SBATCH --output=" + output + "/slurm/task_%a.out\n";
  for (const auto& [key, value] : spec.slurm) text += "#SBATCH --" + key + "=" + value + "\n";
  text += "exec " + quoted(s.campaign_program.string()) + " " + quoted(s.campaign_file.string()) + " --output " +
          quoted(output) + " --sim " + quoted(s.engine.string()) +
          (s.summaries.empty()
               ? std::string()
               : " --reanalyze " + quoted(s.reanalyzer.string()) + " --summaries " + quoted(s.summaries.string())) +
          " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  return text;
}

}  // namespace grainlog::campaign
