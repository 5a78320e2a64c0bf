// Hand-made scenes for tests: grains at chosen positions in a chosen cell.
#pragma once

#include <array>
#include <vector>

#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/engine/physics/simulation.h"

namespace grainlog::scene {

// A cell whose axes are strain-rate controlled at the given rates (0: fixed).
PeriodicCell strainControlledCell(double hx, double hy, double rate_x = 0.0, double rate_y = 0.0);

// Disks of density 1 at real positions (x, y) inside the cell.
Grains grainsAt(const std::vector<double>& radii, const std::vector<std::array<double, 2>>& positions,
                const PeriodicCell& cell);

void setVelocity(Grains& grains, size_t k, double ux, double uy, double spin = 0.0);

// Real position of grain k, unwrapped: h (s + image).
std::array<double, 2> unwrappedPosition(const Grains& grains, const PeriodicCell& cell, size_t k);

SimulationSettings settingsWith(double dt, int threads = 1, double skin = 0.1);

// A random gas of n polydisperse grains at packing fraction phi with random
// velocities of rms `speed` (zero total momentum).
Grains randomGas(size_t n, double phi, double speed, uint64_t seed, PeriodicCell& cell);


}  // namespace grainlog::scene
