// Macro observables of a running system (a MacroRow, vocabulary/macro_row.h:
// one row of macro.csv and of the log) and the preparation's equilibrium
// measures. Stresses are in units of sigma3 = 1.
#pragma once

#include <cstdint>
#include <string>

#include "grainlog/engine/physics/simulation.h"
#include "grainlog/vocabulary/macro_row.h"
#include "grainlog/vocabulary/rattlers.h"
#include "grainlog/vocabulary/run_phase.h"
#include "grainlog/vocabulary/words.h"

namespace grainlog {

// Where strains count from: the start of the current phase.
struct PhaseReference {
  RunPhase phase = RunPhase::kPrepare;
  double h_y0 = 1.0;       // axial period at the start
  double area0 = 1.0;      // cell area at the start
  double sigma3 = 1.0;     // the confining stress
  int64_t start_step = 0;  // the step the phase began at
};


// Rattler analysis of the current contact network.
Backbone currentBackbone(const Simulation& sim, int min_contacts);

// tau = sigma_yy - sigma_xx of the loading: the imposed stress of a
// stress-controlled axis (the paper's tau, exact on the ramp), the packing's
// internal stress of a strain-controlled one.
double deviator(const Simulation& sim);

// The normal springs' energy: k_n delta^2 / 2 summed over the touching pairs.
double elasticEnergy(const Simulation& sim);

// Samples the macro observables; `previous` gives the last sample of this
// phase for the inertial number (nullptr at the phase's first sample).
MacroRow measureMacro(const Simulation& sim, const PhaseReference& ref, const MacroRow* previous);

struct EquilibriumMeasures {
  double stress_error = 0.0;      // max_a |sigma_aa - sigma_ext_aa| / sigma3
  double velocity_rms = 0.0;      // rms fluctuating velocity of backbone grains / sqrt(sigma3 / rho)
  double unbalanced_force = 0.0;  // mean |F| over backbone grains / mean f_n
  double cell_rate = 0.0;         // max_a |hdot_a / h_a| sqrt(mbar / sigma3)
};

EquilibriumMeasures measureEquilibrium(const Simulation& sim, int min_contacts, double sigma3);

}  // namespace grainlog
