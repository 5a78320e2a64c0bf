#include "run_recorder.h"

#include <cmath>

#include "grainlog/engine/log_records.h"
#include "grainlog/engine/state_capture.h"
#include "program_version.h"

namespace grainlog::app {

RunRecorder::RunRecorder(std::unique_ptr<log::RunLogWriter> log, const std::string& macro_csv_path, bool progress,
                         const SnapshotCadence& cadence, double next_snapshot_eps1)
    : log_(std::move(log)),
      macro_csv_(macro_csv_path),
      progress_(progress),
      cadence_(cadence),
      next_snapshot_eps1_(next_snapshot_eps1) {}

void RunRecorder::onMacroSample(const MacroSample& sample) {
  macro_csv_.write(sample);
  last_inertial_number_ = sample.inertial_number;
  log_->addMacro(macroRecord(sample));
  // One flush per sample: a killed run loses at most one macro interval.
  log_->flush(sample.step);
}

void RunRecorder::onState(const Simulation& sim, const PhaseReference& ref, bool phase_start) {
  if (!phase_start) log_->addSlipEvents(slipEventsOfLastStep(sim));
  if (snapshotDue(sim, ref, phase_start))
    log_->writeSnapshot(captureState(sim, ref, next_snapshot_eps1_), kProgramVersion);
}

bool RunRecorder::snapshotDue(const Simulation& sim, const PhaseReference& ref, bool phase_start) {
  const bool strain_cadence = ref.phase == "biaxial" && cadence_.every_eps1 > 0.0;
  if (phase_start) {
    next_snapshot_eps1_ = strain_cadence ? cadence_.every_eps1 : 0.0;
    return true;
  }
  bool due = sim.stepCount() % cadence_.every_steps == 0;
  if (strain_cadence) {
    const double eps1 = (ref.h_y0 - sim.cell().h[1]) / ref.h_y0;
    if (eps1 >= next_snapshot_eps1_) {
      // The next multiple of the cadence above eps1 (a fast step may cross several).
      next_snapshot_eps1_ = (std::floor(eps1 / cadence_.every_eps1) + 1.0) * cadence_.every_eps1;
      due = due || last_inertial_number_ < cadence_.max_inertial_number;
    }
  }
  return due;
}

}  // namespace grainlog::app
