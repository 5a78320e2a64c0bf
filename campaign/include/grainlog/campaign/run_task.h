// One run of a campaign, brought to completion whatever state it was left
// in: done runs are skipped, killed ones resumed from their logs (or
// started over when the log holds no snapshot yet), new ones started.
//
// The run's folder sits beside three files: SEED.out (the engine's output,
// appended), SEED.lock (held while the run is being worked on, by this
// process and the engine it starts, so that two campaigns never write one
// log) and SEED.failed (the exit status of a run that failed; such runs are
// skipped until retried, and a retried one starts over). An engine killed
// by a signal is an interruption, not a failure: its run is resumed next
// time.
//
// With campaign.summaries, a finished run is reduced where it ran to its
// summary, SUMMARIES/GROUP/seed_SEED.h5, by grainlog-reanalyze summarize
// (its output appended to SEED.out), and with campaign.drop_snapshots its
// snapshots are deleted once the summary is written. A done run without
// its summary is summarized when the campaign next runs, and one killed
// while its snapshots were being deleted has the rest deleted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "grainlog/campaign/campaign_spec.h"
#include "grainlog/campaign/run_plan.h"

namespace grainlog::campaign {

enum class RunState { kNew, kStarted, kDone, kFailed };

const char* runStateName(RunState s);

// Asks the engine to check the arguments of `run` (--check: it validates
// and writes nothing); returns "" when it accepts them, else its message.
// `scratch` receives the engine's output.
std::string engineRefusal(const std::filesystem::path& engine, const CampaignSpec& spec, const PlannedRun& run,
                          const std::filesystem::path& scratch);
RunState inspectRun(const PlannedRun& run);

// Where the run's summary goes; empty when the campaign keeps none.
std::filesystem::path summaryPath(const CampaignSpec& spec, const PlannedRun& run);
// A summarized run of a drop_snapshots campaign that still has snapshots
// (killed while dropping them).
bool snapshotsToDrop(const CampaignSpec& spec, const PlannedRun& run);
// Done, summarized if the campaign keeps summaries, and its snapshots
// dropped if it drops them.
bool runComplete(const CampaignSpec& spec, const PlannedRun& run);
// The state --status reports: new, started, failed, done, or what a done
// run still lacks ("done but not summarized", "summarized but snapshots
// not dropped").
std::string runProgress(const CampaignSpec& spec, const PlannedRun& run);

enum class TaskOutcome { kSkippedDone, kSkippedFailed, kBusy, kCompleted, kInterrupted, kFailed, kSummaryFailed };

const char* taskOutcomeName(TaskOutcome o);

struct TaskOptions {
  std::filesystem::path engine;      // grainlog-sim
  std::filesystem::path reanalyzer;  // grainlog-reanalyze
  bool retry_failed = false;
};

TaskOutcome runTask(const CampaignSpec& spec, const PlannedRun& run, const TaskOptions& options);

// Starts `runs` over: each one's folder, summary and failure mark removed,
// under its lock. When another process is working on any of them (it holds
// the run's lock, or an engine holds its log's writer lock), nothing is
// removed and the answer names each such run; else it is empty.
std::string startOver(const CampaignSpec& spec, const std::vector<const PlannedRun*>& runs);

}  // namespace grainlog::campaign
