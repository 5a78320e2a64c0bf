// The loading protocols (docs/model.md, "Protocols"), driving a Simulation:
//   preparation   dilute gas, mu = 0, isotropic sigma3, compressed at a
//                 bounded rate until mechanical equilibrium;
//   biaxial test  mu from the config, sigma_xx = sigma3 held, sigma_yy =
//                 sigma1 raised by dsigma1 every step, until a stop rule.
#pragma once

#include <cstdint>
#include <string>

#include "grainlog/engine/physics/simulation.h"
#include "grainlog/engine/protocols/config.h"
#include "grainlog/engine/protocols/observables.h"

namespace grainlog {

inline constexpr double kSigma3 = 1.0;  // the unit of stress

struct ProgressState {
  int64_t step = 0;
  RunPhase phase = RunPhase::kPrepare;
  double tau = 0.0;
  double eps1 = 0.0;
  double inertial_number = 0.0;  // of the last macro sample
  int64_t steps_left = -1;       // estimate; -1 when unknown
  std::string detail;            // phase-specific, e.g. distance to equilibrium
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onMacroRow(const MacroRow& sample) = 0;
  virtual void onProgress(const ProgressState& state) { (void)state; }
  // After every step (after its macro sample, if any), and once when a
  // phase starts (phase_start, after the phase's first sample): where slip
  // onsets are read and snapshots taken.
  virtual void onState(const Simulation& sim, const PhaseReference& ref, bool phase_start) {
    (void)sim;
    (void)ref;
    (void)phase_start;
  }
};

// Steps the run may still take (run.max_steps caps the global step count).
struct StepBudget {
  int64_t remaining = 0;
};

// Which rule ended a phase; its word is result.ini's stop_reason (the key
// of the rule's limit, or equilibrium).
enum class StopReason { kNone, kEquilibrium, kPrepareMaxSteps, kRunMaxSteps, kStopTau, kStopEps1, kStopInertialNumber };
inline constexpr Words<StopReason, 7> kStopReasonWords{
    {{StopReason::kNone, "none"},
     {StopReason::kEquilibrium, "equilibrium"},
     {StopReason::kPrepareMaxSteps, "prepare.max_steps"},
     {StopReason::kRunMaxSteps, "run.max_steps"},
     {StopReason::kStopTau, "biaxial.stop_tau"},
     {StopReason::kStopEps1, "biaxial.stop_eps1"},
     {StopReason::kStopInertialNumber, "biaxial.stop_inertial_number"}}};

struct PhaseOutcome {
  StepStatus status;                           // not ok: the run must stop with this error
  StopReason stop_reason = StopReason::kNone;  // which rule ended the phase
  MacroRow last;                            // the phase's last macro sample
};

// The engine's settings for a config and grain set: dt = factor sqrt(m_min/kn),
// skin in units of the smallest diameter, threads, overlap limit.
SimulationSettings simulationSettings(const EngineConfig& config, const Grains& grains);
ContactLaw contactLaw(const EngineConfig& config, double mu);
// Cell mass and damping from the config (ratios to the grains' mass and kn).
void applyCellInertia(const EngineConfig& config, const Grains& grains, PeriodicCell& cell);

void configurePreparation(Simulation& sim, const EngineConfig& config);
// resumed_last: when continuing a phase from a snapshot, its last macro
// sample before the snapshot (the phase's start is then not sampled again).
PhaseOutcome runPreparation(Simulation& sim, const EngineConfig& config, const PhaseReference& reference,
                            StepBudget& budget, RunObserver& observer, const MacroRow* resumed_last = nullptr);

void configureBiaxial(Simulation& sim, const EngineConfig& config);
PhaseOutcome runBiaxial(Simulation& sim, const EngineConfig& config, const PhaseReference& reference,
                        StepBudget& budget, RunObserver& observer, const MacroRow* resumed_last = nullptr);

// Strains of a phase that starts now count from the current cell.
PhaseReference phaseReferenceNow(const Simulation& sim, RunPhase phase);

}  // namespace grainlog
