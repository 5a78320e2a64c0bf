// The per-log half of the ensemble commands (collapse, chi4, compare):
// what each takes from one log, as the sections of a run summary
// (grainlog/log_format/run_summary.h). `summarize` writes all of them to a
// file; the ensemble commands take each input either as a log, reduced
// here in memory, or as such a file, so their tables cannot tell which
// they were given.
#pragma once

#include <string>
#include <vector>

#include "grainlog/log_format/run_summary.h"
#include "grainlog/reanalysis/reductions/multiscale_session.h"

namespace grainlog::reanalysis {

// The analysis settings a summary is made with; an ensemble command can
// use a summary only where its own settings are served by these.
struct SummarySettings {
  MultiscaleOptions common;
  std::string deltas = "0.42,0.3,0.2,0.1,0.05,0.02,0.01,0.005";  // the collapse's states
  std::string strain_windows = "2p,4p,8p,16p,32p";               // eq. 3's windows
  std::string chi4_windows = "0.01p,0.02p,0.05p,0.1p,0.2p,0.5p,1p,2p,5p,10p,20p";
  std::string opened = "not-slid";  // chi4: a contact that opens without sliding
  double init_spacing = 0.0;        // chi4: eps1 between initial snapshots (0: the largest window)
  std::string count_to = "tau_c";   // chi4: the never-slid count ends at tau_c, or at the end of the run ("end")
  std::string networks = "fn";      // chi4: the major network by fn, or by |f| ("force")
};

// Refuses bad values, naming the option and the value.
void checkSummarySettings(const SummarySettings& settings);
// "key = value" lines, as a summary records them.
std::string settingsText(const SummarySettings& settings);

// What each command needs of a run.
// kStrainWindowUse: the command uses the strain-window samples, made at the
// smallest Delta (a summary then serves only that smallest Delta).
// kSlipEventSection: the slip onsets per macro row (a scan of the whole
// stream; what a summary file keeps, and no ensemble command reads).
enum SummarySection : int {
  kMacroSection = 1,
  kCrossoverSection = 2,
  kOverlapSection = 4,
  kStrainWindowUse = 8,
  kSlipEventSection = 16
};

// Reduces the log in `dir` to the sections asked for (program_version is
// left to the caller: the program that writes the summary).
log::RunSummary summarizeLog(const std::string& dir, const SummarySettings& settings, int sections, Notes& notes);

// What an ensemble may pool. Its members are one sample each: the same run
// given twice (a log and its own summary, a summary and its copy, an
// interrupted write's temporary) would count twice, and members whose
// configs differ in more than the sample (seed, size, packing file) and
// the output (output.*, run.threads, run.max_steps) are different
// experiments.
struct EnsembleRules {
  bool same_experiment = true;           // false for compare, whose members differ on purpose
  std::vector<std::string> allow_mixed;  // config keys that may still differ (--allow-mixed)
  // Members whose engine or summarizer was built from an uncommitted tree
  // ("-dirty"): git cannot rebuild their numbers, so an ensemble refuses
  // them unless allowed (--allow-dirty), or unless that build's version is
  // `own_build`, the pooling program's own (a working tree analysing the
  // runs it just made).
  bool allow_dirty = false;
  std::string own_build;
};

// The summaries of `inputs`, each a log directory (reduced here) or a
// summary file; `requested` says which settings the command uses:
// a summary made with other common options or chi4 windows, or lacking a
// requested Delta or strain window, is refused naming both values; so is
// a summary of an unfinished run (unless requested.common.allow_unfinished),
// a file named as a temporary (".tmp-"), the same run twice (naming both
// inputs), and, under `rules.same_experiment`, members whose configs
// differ in a key outside `rules.allow_mixed` (naming the key and values)
// and members from a "-dirty" build unless `rules.allow_dirty`.
// Logs that cannot be used keep an empty section with the reason. What the
// loading has to say (members pooled although they differ, logs analysed
// unfinished) goes to `notes`.
std::vector<log::RunSummary> loadSummaries(const std::vector<std::string>& inputs, const SummarySettings& requested,
                                           int sections, const EnsembleRules& rules, Notes& notes);

// "" when every member was made by one engine build and summarized by one
// build; else a sentence naming the builds and how many members each made.
std::string buildsNote(const std::vector<log::RunSummary>& members);

// The collapse's l* samples and the decay exponents (collapse, compare),
// from the open log (none without tau_c: the reason is kept).
void summarizeCrossovers(MultiscaleSession& session, const SummarySettings& settings, log::RunSummary& summary,
                         Notes& notes);
// chi4's counts at each initial snapshot, from the open log and
// its slip onsets (in stream order).
void summarizeOverlaps(const MultiscaleSession& session, const std::vector<log::SlipEvent>& events,
                       const SummarySettings& settings, log::RunSummary& summary, Notes& notes);

}  // namespace grainlog::reanalysis
