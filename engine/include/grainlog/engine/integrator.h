// Velocity-Verlet pieces for the grains: m du/dt = F, I domega/dt = Gamma
// (the cell's homogeneous motion does not push grains; only contacts do),
// ds/dt = h^-1 u for reduced positions.
#pragma once

#include "grainlog/engine/grains.h"
#include "grainlog/engine/periodic_cell.h"
#include "grainlog/engine/stress.h"

namespace grainlog {

struct KineticSums {
  StressTensor momentum_flux;  // sum of m u (x) u
  double energy = 0.0;         // sum of m u^2 / 2 + I omega^2 / 2

  KineticSums& operator+=(const KineticSums& o) {
    momentum_flux += o.momentum_flux;
    energy += o.energy;
    return *this;
  }
};

// u += dt_half F / m, omega += dt_half Gamma / I.
void kickGrains(Grains& grains, double dt_half, int threads);

// The same kick, also returning the kinetic sums of the kicked velocities.
KineticSums kickGrainsAndMeasure(Grains& grains, double dt_half, int threads);

// Kinetic sums of the current velocities.
KineticSums measureKinetic(const Grains& grains, int threads);

// s += dt u / h_mid, wrapped into [0, 1) with image counters.
void driftGrains(Grains& grains, const CellStepKinematics& cell, double dt, int threads);

}  // namespace grainlog
