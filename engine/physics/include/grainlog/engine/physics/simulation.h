// One DEM system: grains, their contacts and the periodic cell, advanced by
// velocity Verlet. The step is a short list of named phases (Phase, the
// names of its profile):
//   kick_drift   cell: half kick and drift; grains: u, omega += dt/2 *
//                acceleration, s += dt h_mid^-1 u, displacement since the
//                neighbour list's build
//   neighbors    rebuild the Verlet list when a contact could be missed
//   pair_forces  contact law on every listed pair (slip onsets flagged
//                here), each grain's net force and torque summed in pair order
//   kick         grains' second half kick and kinetic sums
//   cell         internal stress, the cell's second half kick (or, for a
//                Berendsen cell, its rescaling)
//   steer        FIRE's steering of the velocities, when it is set
//                (fire_relaxation.h: the fast preparation)
// Damping and tangential increments use the half-step velocities, as is usual
// in DEM. Protocols (protocols/protocols.h) drive it; it knows nothing of
// them, and of the threads it knows only its StepRuntime's passes.
#pragma once

#include <cstdint>
#include <vector>

#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/fire_relaxation.h"
#include "grainlog/engine/physics/grain_records.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/integrator.h"
#include "grainlog/engine/physics/neighbor_list.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/engine/physics/step_status.h"
#include "grainlog/engine/physics/stress.h"
#include "grainlog/engine/runtime/phase_profile.h"
#include "grainlog/engine/runtime/step_runtime.h"

namespace grainlog {

struct SimulationSettings {
  double dt = 1e-4;                              // time step
  double skin = 0.1;                             // Verlet skin (length)
  int threads = 1;                               // results are identical for any value
  double max_overlap_ratio = 0.2;                // error when an overlap exceeds this fraction of the smaller radius
  Precision precision = Precision::kDouble;      // the pair kernel's arithmetic
  PairKernel pair_kernel = PairKernel::kVector;  // and how it walks the pairs
};

class Simulation {
 public:
  Simulation(Grains grains, PeriodicCell cell, ContactLaw law, SimulationSettings settings);

  // Lists neighbours, applies saved contact history (if any) and evaluates
  // forces of the initial state without advancing tangential springs; must
  // precede the first step.
  StepStatus initialize(const ContactHistory& history = {});
  StepStatus step();

  // Instead of initialize(), for a restart: the neighbour list is rebuilt
  // from its saved reference (positions and cell of its last build), then
  // the saved history applied; forces, torques and the cell's acceleration
  // are those of the saved state. The next step is then the step the saved
  // run would have taken, bit for bit. The stress and sums below are
  // evaluated afresh for the saved state (measureRestoredState).
  StepStatus restore(const std::vector<double>& reference_x, const std::vector<double>& reference_y,
                     const std::array<double, 2>& reference_h, const ContactHistory& history);

  // Switches the contact law (the preparation is frictionless, the test is
  // not); contacts keep their state.
  void setContactLaw(const ContactLaw& law);
  // Whether the contacts see the cell's homogeneous motion (default: they do).
  void setCellMotionInContacts(CellMotionInContacts seen) { cell_motion_ = seen; }

  // FIRE's velocity steering at each step's end (fire_relaxation.h; the
  // fast preparation of docs/model.md, "Protocols"); off by default.
  void setFireSteering(const FireSteering& steering) { fire_ = steering; }
  const FireSteering& fireSteering() const { return fire_; }
  // What the steering did at the end of the last step.
  Steered lastSteering() const { return last_steering_; }

  const Grains& grains() const { return grains_; }
  Grains& grains() { return grains_; }
  const PeriodicCell& cell() const { return cell_; }
  PeriodicCell& cell() { return cell_; }
  const ContactStore& contacts() const { return contacts_; }
  ContactStore& contacts() { return contacts_; }
  const ContactLaw& law() const { return law_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const SimulationSettings& settings() const { return settings_; }
  const PhaseProfile& profile() const { return profile_; }
  // The threads and their shares of each pass (which follow the threads'
  // speed: uneven shares say the cores ran at different speeds). Results
  // are the same bits whatever the shares; tests and benchmarks fix them.
  const StepRuntime& runtime() const { return runtime_; }
  StepRuntime& runtime() { return runtime_; }

  int64_t stepCount() const { return step_; }
  void setStepCount(int64_t step) { step_ = step; }
  double time() const { return static_cast<double>(step_) * settings_.dt; }
  double dt() const { return settings_.dt; }

  // Of the last evaluated state (after initialize() or step()).
  const StressTensor& internalStress() const { return internal_stress_; }
  const PairSums& pairSums() const { return pair_sums_; }
  const KineticSums& kinetic() const { return kinetic_; }

  // Pairs that began to slide in the last step, in key order.
  std::vector<uint32_t> slipOnsets() const;

 private:
  // The step's phases (ARCHITECTURE.md, "The step").
  CellStepKinematics kickAndDrift(double& max_displacement_squared);
  StepStatus refreshNeighbors(bool force, double max_displacement_squared = 0.0);
  void computeForces(const std::array<double, 2>& h, const std::array<double, 2>& rate, double tangential_dt);
  void kickSecondHalf();
  void measureRestoredState();
  void evaluateWithSpringsHeld();
  void sumInternalStress();
  void updateCell();
  void steer();
  StepStatus checkHealth() const;
  // The whole-structure checks of validation.h (kValidate builds only).
  void validateStructures();
  void adoptNewPairs();
  void assignPairDamping();

  Grains grains_;
  FireSteering fire_;
  Steered last_steering_ = Steered::kNo;
  PeriodicCell cell_;
  ContactLaw law_;
  CellMotionInContacts cell_motion_ = CellMotionInContacts::kIncluded;
  SimulationSettings settings_;
  NeighborList neighbors_;
  ContactStore contacts_;
  StepRuntime runtime_;
  ScatterPlan scatter_plan_;
  GrainRecordSet grain_records_;  // the vector kernel's copy of the grains, written by the drift
  long validated_builds_ = -1;    // the neighbour builds validateStructures() has seen
  PhaseProfile profile_;
  int64_t step_ = 0;
  // The step whose drift set every grain's force and torque to zero, until
  // the pair pass adds into them.
  static constexpr int64_t kNotCleared = -1;
  int64_t forces_cleared_at_step_ = kNotCleared;
  StressTensor internal_stress_;
  PairSums pair_sums_;
  KineticSums kinetic_;
};

}  // namespace grainlog
