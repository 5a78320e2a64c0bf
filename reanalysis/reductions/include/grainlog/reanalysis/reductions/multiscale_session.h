// An open log as the multi-scale analyses use it: its timeline, critical
// point and snapshot cache, and the options they share (moments, the null
// model's seed, the box ladder, tau_c).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/common/notes.h"
#include "grainlog/reanalysis/reductions/sweep.h"

namespace grainlog::reanalysis {

struct MultiscaleOptions {
  std::string q = "1,2";
  std::optional<double> tau_c;  // absent: detected from the macro series
  double quasi_static_inertial_number = 1e-4;
  uint64_t null_seed = 1;
  LadderSettings ladder;
  bool fluctuations = false;
  // Analyse a run that has no outcome (result.ini): killed, failed or still
  // starting. Off by default: such a log holds part of its test only.
  bool allow_unfinished = false;
};

// Every analysis needs a finished run: a log still being written, or one
// without an outcome (killed, failed), would enter with part of its test.
// Throws invalid_argument naming the log (and its writer's pid); a run
// without an outcome passes with `allow_unfinished`, with a note of what it
// holds.
void requireFinishedRun(const std::string& dir, bool allow_unfinished, Notes& notes);
// Throws invalid_argument naming the option and the value.
SweepRequest sweepRequest(const MultiscaleOptions& options, FieldKind field, const std::string& states);

// What an open log does when tau_c is neither given nor detected: refuse the
// log (invalid_argument), note it (the Delta column is nan), or keep the
// reason for its caller (missingTauC()).
enum class MissingTauC { kRefused, kNoted, kKept };

// One finished log opened once for a command: the finished-run check, the
// header, one scan of the stream (the timeline, and each block to
// `visit`), the critical point and the snapshot cache.
class MultiscaleSession {
 public:
  MultiscaleSession(const std::string& dir, const MultiscaleOptions& options, MissingTauC missing, Notes& notes,
                    const RunTimeline::BlockVisitor& visit = {});
  const log::RunLogReader& reader() const { return reader_; }
  const RunTimeline& timeline() const { return timeline_; }
  SnapshotCache& cache() { return cache_; }
  std::optional<double> tauC() const { return tau_c_; }
  // Why there is no tau_c ("" when there is one).
  const std::string& missingTauC() const { return missing_tau_c_; }
  std::vector<WindowRequest> parseWindows(FieldKind field, const std::string& text) const;

 private:
  log::RunLogReader reader_;
  RunTimeline timeline_;
  SnapshotCache cache_;
  std::optional<double> tau_c_;
  std::string missing_tau_c_;
};

}  // namespace grainlog::reanalysis
