#include "grainlog/engine/protocols/protocols.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>

namespace grainlog {
namespace {

constexpr int64_t kProgressEvery = 1024;

// Returns the reason to stop, if any. `sampled` tells whether `last` was
// taken at this step.
using StopRule = std::function<std::optional<StopReason>(const Simulation&, const MacroRow& last, bool sampled)>;
// Fills what only the phase knows: steps left (estimate) and a detail text.
using DescribeProgress = std::function<void(const Simulation&, ProgressState&)>;
// What the phase changes in the loading before each step (its schedule).
using BeforeStep = std::function<void(Simulation&)>;

// The loop both protocols share: step, sample every macro_every steps (on
// the global step count, so a resumed run samples the same steps), report
// progress, and stop on the phase's rule, the step budget or an error.
PhaseOutcome runPhase(Simulation& sim, const PhaseReference& ref, int64_t macro_every, StepBudget& budget,
                      RunObserver& observer, const StopRule& stop, const DescribeProgress& describe,
                      const MacroRow* resumed_last, const BeforeStep& before_step = {}) {
  PhaseOutcome out;
  if (resumed_last) {
    out.last = *resumed_last;  // the phase's start was sampled before the snapshot
    // A snapshot is taken before the stop rule is asked at its step: the
    // uninterrupted run may have stopped right there, and so must this one.
    if (auto reason = stop(sim, out.last, out.last.step == sim.stepCount())) {
      out.stop_reason = *reason;
      return out;
    }
  } else {
    out.last = measureMacro(sim, ref, nullptr);
    observer.onMacroRow(out.last);
    observer.onState(sim, ref, true);
    if (auto reason = stop(sim, out.last, true)) {
      out.stop_reason = *reason;
      return out;
    }
  }
  while (true) {
    if (budget.remaining <= 0) {
      out.stop_reason = StopReason::kRunMaxSteps;
      break;
    }
    if (before_step) before_step(sim);
    out.status = sim.step();
    --budget.remaining;
    if (!out.status.ok()) return out;
    const bool sampled = sim.stepCount() % macro_every == 0;
    if (sampled) {
      out.last = measureMacro(sim, ref, &out.last);
      observer.onMacroRow(out.last);
    }
    observer.onState(sim, ref, false);
    if (auto reason = stop(sim, out.last, sampled)) {
      out.stop_reason = *reason;
      break;
    }
    if (sim.stepCount() % kProgressEvery == 0) {
      const PeriodicCell& cell = sim.cell();
      ProgressState p;
      p.step = sim.stepCount();
      p.phase = ref.phase;
      p.tau = deviator(sim) / ref.sigma3;
      p.eps1 = (ref.h_y0 - cell.h[1]) / ref.h_y0;
      p.inertial_number = out.last.inertial_number;
      describe(sim, p);
      if (p.steps_left >= 0) p.steps_left = std::min(p.steps_left, budget.remaining);
      observer.onProgress(p);
    }
  }
  // The phase's final state is always in the series.
  if (out.last.step != sim.stepCount()) {
    out.last = measureMacro(sim, ref, &out.last);
    observer.onMacroRow(out.last);
  }
  return out;
}

void holdStress(AxisLoading& axis, double stress, double increment) {
  axis.control = AxisControl::kStress;
  axis.stress_start = stress;
  axis.stress_increment = increment;
  axis.ramp_step = 0;
}

void holdStrainRate(AxisLoading& axis, double rate) {
  axis.control = AxisControl::kStrainRate;
  axis.strain_rate = rate;
  axis.stress_increment = 0.0;
  axis.ramp_step = 0;
}

bool loadsEarlyFaster(const BiaxialConfig& bc) {
  return bc.control == AxisControl::kStress && bc.early_dsigma1 > 0.0;
}

// The loading schedule: once the imposed tau reaches early_until_tau,
// sigma1 rises by dsigma1 from where it stands. The axis's own state says
// which part of the schedule it is in, so a resumed run switches where the
// uninterrupted one did.
void followLoadingSchedule(Simulation& sim, const BiaxialConfig& bc) {
  AxisLoading& axial = sim.cell().axis[1];
  if (axial.stress_increment != bc.early_dsigma1 * kSigma3) return;
  if (axial.targetStress() - kSigma3 < bc.early_until_tau * kSigma3) return;
  holdStress(axial, axial.targetStress(), bc.dsigma1 * kSigma3);
}

}  // namespace

SimulationSettings simulationSettings(const EngineConfig& config, const Grains& grains) {
  SimulationSettings s;
  const double kn = config.contact.kappa * kSigma3;
  s.dt = config.time.step_factor * std::sqrt(grains.minMass() / kn);
  s.skin = config.neighbor.skin * 2.0 * grains.minRadius();
  s.threads = config.run.threads;
  s.max_overlap_ratio = config.numerics.max_overlap;
  s.precision = config.numerics.precision;
  s.pair_kernel = config.numerics.pair_kernel;
  return s;
}

ContactLaw contactLaw(const EngineConfig& config, double mu) {
  const double kn = config.contact.kappa * kSigma3;
  const ContactLaw law = ContactLaw(kn, config.contact.stiffness_ratio * kn, mu, config.contact.damping_ratio,
                                    config.contact.lever_arm, config.contact.tangential_spring)
                             .withNormalForce(config.contact.normal_force);
  if (config.contact.damping_form == DampingForm::kPerMass)
    return law.withPerMassDamping(config.contact.damping_per_mass);
  return law;
}

void applyCellInertia(const EngineConfig& config, const Grains& grains, PeriodicCell& cell) {
  const double kn = config.contact.kappa * kSigma3;
  cell.mass = config.cell.mass_ratio * grains.totalMass();
  cell.damping = 2.0 * config.cell.damping * std::sqrt(cell.mass * kn);
}

void configurePreparation(Simulation& sim, const EngineConfig& config) {
  sim.setContactLaw(contactLaw(config, 0.0));
  sim.setCellMotionInContacts(CellMotionInContacts::kIncluded);  // the contacts settle the gas's cell
  PeriodicCell& cell = sim.cell();
  cell.dynamics = CellDynamics::kInertial;
  holdStress(cell.axis[0], kSigma3, 0.0);
  holdStress(cell.axis[1], kSigma3, 0.0);
  // I = rate sqrt(mbar / sigma3) bounds the compression rate of the gas.
  cell.max_strain_rate = config.prepare.inertial_number / std::sqrt(sim.grains().meanMass() / kSigma3);
  // The steering waits for a packing near balance (mean |F| / mean f_n
  // about z/2 ~ 2 times its tolerance): a packing still rearranging keeps
  // its inertia.
  sim.setFireSteering(FireSteering{config.prepare.fire_alpha, config.prepare.force_tolerance});
}

PhaseOutcome runPreparation(Simulation& sim, const EngineConfig& config, const PhaseReference& ref, StepBudget& budget,
                            RunObserver& observer, const MacroRow* resumed_last) {
  const PrepareConfig& pc = config.prepare;
  const int64_t start = ref.start_step;
  bool gave_up = false;
  EquilibriumMeasures e;
  StopRule stop = [&](const Simulation& s, const MacroRow&, bool) -> std::optional<StopReason> {
    const int64_t done = s.stepCount() - start;
    if (done == 0 || done % pc.check_every != 0) return std::nullopt;
    e = measureEquilibrium(s, rattlerMinContacts(s.law().frictional()), kSigma3);
    if (e.stress_error < pc.stress_tolerance && e.velocity_rms < pc.velocity_tolerance &&
        e.unbalanced_force < pc.force_tolerance && e.cell_rate < pc.velocity_tolerance)
      return StopReason::kEquilibrium;
    if (done >= pc.max_steps) {
      gave_up = true;
      return StopReason::kPrepareMaxSteps;
    }
    return std::nullopt;
  };
  // Each measure over its tolerance: all below 1 means equilibrium.
  DescribeProgress describe = [&](const Simulation&, ProgressState& p) {
    char text[160];
    std::snprintf(text, sizeof text, "/tolerance: stress %.2g vel %.2g force %.2g cell %.2g",
                  e.stress_error / pc.stress_tolerance, e.velocity_rms / pc.velocity_tolerance,
                  e.unbalanced_force / pc.force_tolerance, e.cell_rate / pc.velocity_tolerance);
    p.detail = text;
  };
  PhaseOutcome out = runPhase(sim, ref, config.output.macro_every, budget, observer, stop, describe, resumed_last);
  if (gave_up) {
    std::ostringstream msg;
    msg << "the preparation did not reach equilibrium in prepare.max_steps = " << pc.max_steps
        << " steps (stress error " << e.stress_error << ", rms velocity " << e.velocity_rms << ", unbalanced force "
        << e.unbalanced_force << ", cell rate " << e.cell_rate
        << "); raise prepare.max_steps or loosen the prepare tolerances";
    out.status = StepStatus{StepError::kNoEquilibrium, msg.str()};
  }
  return out;
}

PhaseReference phaseReferenceNow(const Simulation& sim, RunPhase phase) {
  return PhaseReference{phase, sim.cell().h[1], sim.cell().area(), kSigma3, sim.stepCount()};
}

void configureBiaxial(Simulation& sim, const EngineConfig& config) {
  sim.setContactLaw(contactLaw(config, config.contact.mu));
  sim.setCellMotionInContacts(config.contact.cell_motion);
  sim.setFireSteering(FireSteering{});
  const BiaxialConfig& bc = config.biaxial;
  PeriodicCell& cell = sim.cell();
  if (bc.lateral_control == AxisControl::kStress)
    holdStress(cell.axis[0], kSigma3, 0.0);
  else
    holdStrainRate(cell.axis[0], bc.lateral_strain_rate);
  if (bc.control == AxisControl::kStress)
    holdStress(cell.axis[1], kSigma3, (loadsEarlyFaster(bc) ? bc.early_dsigma1 : bc.dsigma1) * kSigma3);
  else
    holdStrainRate(cell.axis[1], -bc.strain_rate);  // eps1 counts compression
  cell.max_strain_rate = PeriodicCell::kNoRateCap;
  cell.dynamics = config.cell.control;
  cell.berendsen = {config.cell.berendsen_time, config.cell.bulk_modulus};
  if (!hasInertia(cell)) {
    // A side without inertia has no rate of its own: the affine field is off.
    cell.hdot = {0.0, 0.0};
    cell.hddot = {0.0, 0.0};
  }
}

PhaseOutcome runBiaxial(Simulation& sim, const EngineConfig& config, const PhaseReference& reference,
                        StepBudget& budget, RunObserver& observer, const MacroRow* resumed_last) {
  const BiaxialConfig& bc = config.biaxial;
  StopRule stop = [&](const Simulation& s, const MacroRow& last, bool sampled) -> std::optional<StopReason> {
    const PeriodicCell& cell = s.cell();
    if (deviator(s) / kSigma3 >= bc.stop_tau) return StopReason::kStopTau;
    if ((reference.h_y0 - cell.h[1]) / reference.h_y0 >= bc.stop_eps1) return StopReason::kStopEps1;
    if (sampled && last.inertial_number >= bc.stop_inertial_number) return StopReason::kStopInertialNumber;
    return std::nullopt;
  };
  DescribeProgress describe = [&](const Simulation& s, ProgressState& p) {
    if (bc.control == AxisControl::kStress) {
      const double early = loadsEarlyFaster(bc) ? std::max(0.0, bc.early_until_tau - p.tau) : 0.0;
      p.steps_left = bc.dsigma1 > 0 ? static_cast<int64_t>((bc.stop_tau - p.tau - early) / bc.dsigma1 +
                                                           (early > 0.0 ? early / bc.early_dsigma1 : 0.0))
                                    : -1;
    } else
      p.steps_left =
          bc.strain_rate > 0 ? static_cast<int64_t>((bc.stop_eps1 - p.eps1) / (bc.strain_rate * s.dt())) : -1;
  };
  BeforeStep schedule;
  if (loadsEarlyFaster(bc)) schedule = [&](Simulation& s) { followLoadingSchedule(s, bc); };
  return runPhase(sim, reference, config.output.macro_every, budget, observer, stop, describe, resumed_last, schedule);
}

}  // namespace grainlog
