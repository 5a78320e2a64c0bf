// Initial configurations: polydisperse sizes and a random dilute gas.
#pragma once

#include <cstdint>
#include <vector>

#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/periodic_cell.h"

namespace grainlog {

// N radii whose areas are uniform in [Amin, ratio^2 Amin], scaled so that the
// largest possible diameter is 1 (Dmax = 1, Dmin = 1 / size_ratio).
std::vector<double> polydisperseRadii(int64_t count, double size_ratio, uint64_t seed);

// Places the grains at random without overlap (random sequential addition)
// in a square cell sized for packing fraction phi, at rest, then relabels
// them in strips (relabelAlongStrips). Throws InputError if phi is too
// dense to place them.
PeriodicCell placeRandomGas(Grains& grains, double phi, uint64_t seed);

// Thermal velocities for a gas: each component uniform with rms `speed`,
// then the total momentum removed; with spin_speed > 0 each grain's spin
// is drawn too, uniform in [-spin_speed, spin_speed], after its velocity.
void giveRandomVelocities(Grains& grains, double speed, double spin_speed, uint64_t seed);

// Gives ids (and storage) in strip order (spatial_order.h) through the
// grains' positions: neighbours get close ids, which keeps the log's id
// deltas small and the contact loop's memory accesses local, and the
// threads' shares of the grains meet along a few strips. Grains at rest.
void relabelAlongStrips(Grains& grains);

}  // namespace grainlog
