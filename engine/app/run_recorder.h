// What a run records as it goes: macro.csv, the run log (slip onsets, macro
// samples, snapshots at both cadences) and the progress line. The engine's
// protocols call it; it decides nothing about the physics.
#pragma once

#include <memory>
#include <string>

#include "grainlog/engine/protocols/protocols.h"
#include "grainlog/log_format/run_log.h"
#include "macro_csv.h"
#include "progress_line.h"

namespace grainlog::app {

struct SnapshotCadence {
  int64_t every_steps = 1;  // on the global step count
  double every_eps1 = 0.0;  // of axial strain in the biaxial test; 0: off
  // The strain cadence pauses while the last sample's I is at or above
  // this (dense flow: a strain window there lasts a few steps).
  double max_inertial_number = 1e-3;
  // false: strain-cadence snapshots are written as float32 (output.
  // strain_snapshot_precision); step-cadence ones are always exact.
  bool exact_strain_snapshots = true;
};

class RunRecorder : public RunObserver {
 public:
  // next_snapshot_eps1: the strain trigger, from the snapshot a resumed run
  // continues from (0 for a new run: the biaxial start sets it).
  RunRecorder(std::unique_ptr<log::RunLogWriter> log, const std::string& macro_csv_path, bool progress,
              const SnapshotCadence& cadence, double next_snapshot_eps1);

  // A resumed run rewrites macro.csv with the rows the log kept.
  void replayMacroRow(const MacroRow& sample) {
    macro_csv_.write(sample);
    last_inertial_number_ = sample.inertial_number;
  }

  void onMacroRow(const MacroRow& sample) override;
  void onProgress(const ProgressState& state) override { progress_.update(state); }
  void onState(const Simulation& sim, const PhaseReference& ref, bool phase_start) override;

  void endPhase() { progress_.finish(); }
  // Everything pending goes to the log (the run's last step, after its
  // closing sample).
  void finish(int64_t last_step) {
    log_->flush(last_step);
    sample_pending_ = false;
  }
  const log::RunLogWriter& log() const { return *log_; }
  // Waits for the snapshots being written (before any other HDF5 use).
  void drainSnapshots() { log_->drainSnapshots(); }
  // Time the steps spent on the log (encoding, the stream, handing snapshots
  // over), and time the snapshot thread spent writing beside them.
  double secondsWritingLog() const { return seconds_writing_log_; }
  double secondsWritingSnapshots() const { return log_->snapshotSeconds(); }
  double cpuSecondsWritingSnapshots() const { return log_->snapshotCpuSeconds(); }

 private:
  enum class SnapshotReason { kNone, kStepCadence, kStrainCadence };  // a phase start counts as the step cadence
  SnapshotReason snapshotDue(const Simulation& sim, const PhaseReference& ref, bool phase_start);

  std::unique_ptr<log::RunLogWriter> log_;
  MacroCsvWriter macro_csv_;
  ProgressLine progress_;
  SnapshotCadence cadence_;
  double next_snapshot_eps1_;
  double last_inertial_number_ = 0.0;
  double seconds_writing_log_ = 0.0;
  bool sample_pending_ = false;
};

}  // namespace grainlog::app
