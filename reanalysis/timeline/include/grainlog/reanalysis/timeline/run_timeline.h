// What the reanalysis knows of a run before it loads any snapshot: the
// biaxial test's macro series (tau, eps1, I at every sample) and its
// snapshots (from the phase's start on), and the run's critical point
// detected from the series. Strains and states count in the biaxial test.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grainlog/log_format/run_log.h"

namespace grainlog::reanalysis {

class RunTimeline {
 public:
  // What a reader of the stream's blocks sees beside the timeline, in the
  // one scan the timeline makes (the slip onsets, for chi4 and the counts
  // per row).
  using BlockVisitor = std::function<void(const log::IntervalRecord&)>;

  // Reads the stream once (each block also to `visit`); throws without a biaxial test.
  explicit RunTimeline(const log::RunLogReader& reader, const BlockVisitor& visit = {});

  const std::vector<MacroRow>& macro() const { return macro_; }
  const std::vector<log::SnapshotEntry>& snapshots() const { return snapshots_; }
  int64_t biaxialStartStep() const { return biaxial_start_; }

  // Linear interpolation of the macro series at a step (clamped at its ends).
  double tauAt(int64_t step) const;
  double eps1At(int64_t step) const;

 private:
  double interpolate(int64_t step, double MacroRow::*column) const;

  std::vector<MacroRow> macro_;
  std::vector<log::SnapshotEntry> snapshots_;
  int64_t biaxial_start_ = 0;
};

// tau_c, the onset of sustained dense flow (docs/validation.md): the tau of
// the biaxial sample right after the last one with I below
// `quasi_static_inertial_number` (the paper's quasi-static range, I < 1e-4),
// so that I has left that range for good. Throws std::runtime_error when the
// series never leaves it (the run stopped before its critical point) or
// never is in it (dense flow from the start, as at dsigma1 = 5e-6).
double detectCriticalTau(const std::vector<MacroRow>& macro, double quasi_static_inertial_number = 1e-4);

// A tau_c given by hand must lie inside the log's biaxial test, with a
// sample of the test between its start and tau_c: else no state of the
// test has Delta in (0, 1), and every Delta would be served by its first
// snapshot. Throws std::invalid_argument naming `dir` and the test's range.
void requireCriticalTauInTest(double tau_c, const std::vector<MacroRow>& macro, const std::string& dir);

}  // namespace grainlog::reanalysis
