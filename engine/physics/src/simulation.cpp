#include "grainlog/engine/physics/simulation.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "validation.h"
#include "grainlog/vocabulary/assertions.h"

namespace grainlog {

Simulation::Simulation(Grains grains, PeriodicCell cell, ContactLaw law, SimulationSettings settings)
    : grains_(std::move(grains)),
      cell_(cell),
      law_(law),
      settings_(settings),
      neighbors_(settings.skin),
      runtime_(settings.threads) {}

StepStatus Simulation::initialize(const ContactHistory& history) {
  grain_records_.written_at_step = GrainRecordSet::kNever;  // the grains may have moved since any drift
  forces_cleared_at_step_ = kNotCleared;
  if (StepStatus status = refreshNeighbors(true); !status.ok()) return status;
  contacts_.carryHistory(history.key, history.ft, history.flags);
  evaluateWithSpringsHeld();
  // Cell acceleration of the initial state, without advancing its ramps
  // (the stress imbalance's part: the half kicks add the damping).
  for (int a = 0; a < 2 && hasInertia(cell_); ++a) {
    if (cell_.axis[a].control != AxisControl::kStress) continue;
    const double drive = cell_.area() / cell_.h[a] * (internal_stress_.component(a) - cell_.axis[a].targetStress());
    cell_.hddot[a] = drive / cell_.mass;
  }
  return checkHealth();
}

StepStatus Simulation::restore(const std::vector<double>& reference_x, const std::vector<double>& reference_y,
                               const std::array<double, 2>& reference_h, const ContactHistory& history) {
  forces_cleared_at_step_ = kNotCleared;
  if (reference_x.size() != grains_.size() || reference_y.size() != grains_.size())
    return {StepError::kNotFinite, "the saved state has no neighbour-list reference for every grain"};
  Grains at_build = grains_;
  at_build.state.sx = reference_x;
  at_build.state.sy = reference_y;
  PeriodicCell cell_at_build = cell_;
  cell_at_build.h = reference_h;
  if (std::string problem = neighbors_.checkCellSize(at_build, cell_at_build); !problem.empty())
    return {StepError::kCellTooSmall, problem};
  neighbors_.build(at_build, cell_at_build, contacts_);
  adoptNewPairs();
  contacts_.carryHistory(history.key, history.ft, history.flags);
  measureRestoredState();
  return checkHealth();
}

// A restored state's stress and sums come from a pass over its pairs at the
// saved velocities with the springs held (as initialize() evaluates them),
// not from the saved run's last step, whose velocities were half a step
// behind: they can differ from that step's in the last digits. The forces,
// torques and contact flags the next step starts from stay the saved ones.
void Simulation::measureRestoredState() {
  const GrainState saved_grains = grains_.state;
  const ContactStore saved_contacts = contacts_;
  evaluateWithSpringsHeld();
  grains_.state = saved_grains;
  contacts_ = saved_contacts;
}

// The forces of the state as it stands, the springs not advanced, and the
// kinetic sums and stress that go with them.
void Simulation::evaluateWithSpringsHeld() {
  const std::array<double, 2> rate{cell_.hdot[0] / cell_.h[0], cell_.hdot[1] / cell_.h[1]};
  computeForces(cell_.h, rate, 0.0);
  kinetic_ = measureKinetic(grains_, runtime_.outsideStep());
  sumInternalStress();
}

// The contacts' force-branch sums and the kinetic momentum flux over the
// cell's area.
void Simulation::sumInternalStress() {
  internal_stress_ = pair_sums_.force_branch;
  internal_stress_ += kinetic_.momentum_flux;
  internal_stress_ = internal_stress_.scaled(1.0 / cell_.area());
}

StepStatus Simulation::step() {
  double max_displacement_squared = 0.0;
  const CellStepKinematics kinematics = kickAndDrift(max_displacement_squared);
  if (StepStatus status = refreshNeighbors(false, max_displacement_squared); !status.ok()) return status;
  computeForces(kinematics.h_new, kinematics.rate, settings_.dt);
  kickSecondHalf();
  updateCell();
  steer();
  ++step_;
  if constexpr (kValidate) validateStructures();
  return checkHealth();
}

// Every step the pair structures; the grains' ids (which no step changes)
// whenever the pairs are replaced.
void Simulation::validateStructures() {
  const bool rebuilt = neighbors_.buildCount() != validated_builds_;
  validated_builds_ = neighbors_.buildCount();
  for (const std::string& problem :
       {rebuilt ? grainProblem(grains_) : std::string(), contactStoreProblem(contacts_, grains_),
        scatterPlanProblem(scatter_plan_, contacts_, grains_.size())})
    GRAINLOG_ASSERT(problem.empty(), problem.c_str());
}

void Simulation::setContactLaw(const ContactLaw& law) {
  law_ = law;
  assignPairDamping();
  if (!law_.frictional()) {
    for (size_t p = 0; p < contacts_.size(); ++p) {
      contacts_.ft[p] = 0.0;
      contacts_.flags[p] &= contact_flag::kTouching;
    }
  }
}

// Onsets are a few pairs in ten thousand: the flags are read eight at a
// time, and only a word holding one is looked at pair by pair.
std::vector<uint32_t> Simulation::slipOnsets() const {
  std::vector<uint32_t> onsets;
  if (pair_sums_.slip_onsets == 0) return onsets;
  onsets.reserve(static_cast<size_t>(pair_sums_.slip_onsets));
  constexpr uint64_t kOnsetInEveryByte = 0x0101010101010101ull * contact_flag::kSlipOnset;
  const uint8_t* flags = contacts_.flags.data();
  const size_t n = contacts_.size();
  size_t p = 0;
  for (; p + 8 <= n; p += 8) {
    uint64_t word;
    std::memcpy(&word, flags + p, sizeof word);
    if (!(word & kOnsetInEveryByte)) continue;
    for (size_t q = p; q < p + 8; ++q)
      if (flags[q] & contact_flag::kSlipOnset) onsets.push_back(static_cast<uint32_t>(q));
  }
  for (; p < n; ++p)
    if (flags[p] & contact_flag::kSlipOnset) onsets.push_back(static_cast<uint32_t>(p));
  return onsets;
}

// The cell's half kick and drift first (they need nothing of the grains'),
// then one pass over the grains: kick, drift, the displacement since the
// neighbour list's build, for the vector pair kernel the grains' records,
// and the forces cleared for the pair pass to add into. Each pass over the
// grains is a job for the threads and a trip through memory; the step
// makes three.
CellStepKinematics Simulation::kickAndDrift(double& max_displacement_squared) {
  ScopedPhase timer(profile_, Phase::kKickDrift);
  kickCellFirstHalf(cell_, settings_.dt);
  const CellStepKinematics kinematics = driftCell(cell_, settings_.dt);
  std::vector<GrainRecord>* records = nullptr;
  if (usesVectorKernel(settings_.pair_kernel, settings_.precision, law_)) {
    grain_records_.reserveFor(grains_.size());
    records = &grain_records_.records;
  }
  max_displacement_squared =
      kickDriftAndMeasure(grains_, 0.5 * settings_.dt, kinematics, settings_.dt, runtime_.kickDrift(),
                          law_.frictional(), neighbors_.buildPositions(cell_), records, true);
  if (records) grain_records_.written_at_step = step_;
  forces_cleared_at_step_ = step_;
  return kinematics;
}

StepStatus Simulation::refreshNeighbors(bool force, double max_displacement_squared) {
  ScopedPhase timer(profile_, Phase::kNeighbors);
  if (!force && !neighbors_.needsRebuild(max_displacement_squared, cell_)) return StepStatus::success();
  if (std::string problem = neighbors_.checkCellSize(grains_, cell_); !problem.empty())
    return {StepError::kCellTooSmall, problem};
  neighbors_.build(grains_, cell_, contacts_);
  adoptNewPairs();
  return StepStatus::success();
}

// Pair forces and every grain's net force and torque, in one pass.
void Simulation::computeForces(const std::array<double, 2>& h, const std::array<double, 2>& rate,
                               double tangential_dt) {
  ScopedPhase timer(profile_, Phase::kPairForces);
  const std::array<double, 2> seen_rate =
      cell_motion_ == CellMotionInContacts::kIncluded ? rate : std::array<double, 2>{0.0, 0.0};
  const PairPassContext context{law_,
                                h,
                                seen_rate,
                                tangential_dt,
                                settings_.precision,
                                settings_.pair_kernel,
                                step_,
                                forces_cleared_at_step_ == step_};
  pair_sums_ =
      computePairForcesAndScatter(context, grains_, contacts_, scatter_plan_, grain_records_, runtime_.pairs());
  forces_cleared_at_step_ = kNotCleared;  // they hold this pass's sums now
}

// The second half kick, with the kinetic sums of the new velocities.
void Simulation::kickSecondHalf() {
  ScopedPhase timer(profile_, Phase::kKick);
  kinetic_ = kickGrainsAndMeasure(grains_, 0.5 * settings_.dt, runtime_.kick(), law_.frictional());
}

void Simulation::updateCell() {
  ScopedPhase timer(profile_, Phase::kCell);
  sumInternalStress();
  if (hasInertia(cell_))
    kickCellSecondHalf(cell_, settings_.dt, internal_stress_);
  else
    rescaleCellBerendsen(cell_, settings_.dt, internal_stress_);
}

void Simulation::steer() {
  if (!fire_.on()) return;
  ScopedPhase timer(profile_, Phase::kSteer);
  last_steering_ = steerByFire(fire_, grains_, cell_, contacts_, runtime_.kick());
}

StepStatus Simulation::checkHealth() const {
  const bool finite = std::isfinite(internal_stress_.xx) && std::isfinite(internal_stress_.yy) &&
                      std::isfinite(cell_.h[0]) && std::isfinite(cell_.h[1]) && std::isfinite(kinetic_.energy);
  if (!finite) {
    std::ostringstream msg;
    msg << "the state is no longer finite at step " << step_
        << " (NaN or infinity); a smaller time.step_factor or a larger cell.mass_ratio usually cures it";
    return {StepError::kNotFinite, msg.str()};
  }
  if (pair_sums_.max_overlap_ratio > settings_.max_overlap_ratio) {
    std::ostringstream msg;
    msg << "an overlap reached " << pair_sums_.max_overlap_ratio << " of a grain radius at step " << step_
        << " (numerics.max_overlap = " << settings_.max_overlap_ratio
        << "); the grains are too soft for the load (raise contact.kappa) or the step too large";
    return {StepError::kOverlapTooLarge, msg.str()};
  }
  return StepStatus::success();
}

// What depends on the pair list alone: damping and the threads' scatter plan.
void Simulation::adoptNewPairs() {
  assignPairDamping();
  scatter_plan_ = planScatter(contacts_, grains_.size(), runtime_.pairs());
}

void Simulation::assignPairDamping() {
  const auto& mass = grains_.props.mass;
  for (size_t p = 0; p < contacts_.size(); ++p) {
    const double mi = mass[contacts_.i[p]], mj = mass[contacts_.j[p]];
    contacts_.damping[p] = law_.normalDamping(mi * mj / (mi + mj));
  }
}

}  // namespace grainlog
