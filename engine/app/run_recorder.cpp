#include "run_recorder.h"

#include <chrono>
#include <cmath>

#include "grainlog/engine/log_bridge/log_records.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "program_version.h"

namespace grainlog::app {
namespace {

constexpr size_t kMaxRowsPerBlock = 64;
constexpr size_t kMaxEventsPerBlock = 1 << 16;

// Adds the lifetime of the scope to a counter.
class ScopedSeconds {
 public:
  explicit ScopedSeconds(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedSeconds() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

RunRecorder::RunRecorder(std::unique_ptr<log::RunLogWriter> log, const std::string& macro_csv_path, bool progress,
                         const SnapshotCadence& cadence, double next_snapshot_eps1)
    : log_(std::move(log)),
      macro_csv_(macro_csv_path),
      progress_(progress),
      cadence_(cadence),
      next_snapshot_eps1_(next_snapshot_eps1) {}

void RunRecorder::onMacroRow(const MacroRow& sample) {
  macro_csv_.write(sample);
  last_inertial_number_ = sample.inertial_number;
  ScopedSeconds timer(seconds_writing_log_);
  log_->addMacro(sample);
  sample_pending_ = true;  // written with the step's slip onsets, in onState
}

void RunRecorder::onState(const Simulation& sim, const PhaseReference& ref, bool phase_start) {
  // Timed only when there is work: reading the clock every step would cost
  // more than the check.
  if (!phase_start && sim.pairSums().slip_onsets > 0) {
    ScopedSeconds timer(seconds_writing_log_);
    log_->addSlipEvents(slipEventsOfLastStep(sim));
  }
  // A block per step-cadence snapshot (below): what a killed run loses past
  // its last snapshot, --resume recomputes; fewer, larger blocks compress
  // better. Without snapshots, a block every kMaxRowsPerBlock samples (or
  // kMaxEventsPerBlock onsets) bounds memory.
  if (sample_pending_) {
    sample_pending_ = false;
    if (log_->pendingMacroRows() >= kMaxRowsPerBlock || log_->pendingEvents() >= kMaxEventsPerBlock) {
      ScopedSeconds timer(seconds_writing_log_);
      log_->flush(sim.stepCount());
    }
  }
  if (const SnapshotReason reason = snapshotDue(sim, ref, phase_start); reason != SnapshotReason::kNone) {
    ScopedSeconds timer(seconds_writing_log_);
    // Blocks end at the step-cadence snapshots only: the strain cadence is
    // dense in the quasi-static test, and small blocks compress badly. A
    // resume from a strain snapshot rebuilds the block it falls in.
    log::StateRecord state = captureState(sim, ref, next_snapshot_eps1_);
    state.exact = reason == SnapshotReason::kStepCadence || cadence_.exact_strain_snapshots;
    log_->writeSnapshot(std::move(state), kProgramVersion, reason == SnapshotReason::kStepCadence);
  }
}

RunRecorder::SnapshotReason RunRecorder::snapshotDue(const Simulation& sim, const PhaseReference& ref,
                                                     bool phase_start) {
  const bool strain_cadence = ref.phase == RunPhase::kBiaxial && cadence_.every_eps1 > 0.0;
  if (phase_start) {
    next_snapshot_eps1_ = strain_cadence ? cadence_.every_eps1 : 0.0;
    return SnapshotReason::kStepCadence;
  }
  SnapshotReason reason =
      sim.stepCount() % cadence_.every_steps == 0 ? SnapshotReason::kStepCadence : SnapshotReason::kNone;
  if (strain_cadence) {
    const double eps1 = (ref.h_y0 - sim.cell().h[1]) / ref.h_y0;
    if (eps1 >= next_snapshot_eps1_) {
      // The next multiple of the cadence above eps1 (a fast step may cross several).
      next_snapshot_eps1_ = (std::floor(eps1 / cadence_.every_eps1) + 1.0) * cadence_.every_eps1;
      if (reason == SnapshotReason::kNone && last_inertial_number_ < cadence_.max_inertial_number)
        reason = SnapshotReason::kStrainCadence;
    }
  }
  return reason;
}

}  // namespace grainlog::app
