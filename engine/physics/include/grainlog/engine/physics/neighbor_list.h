// Verlet neighbour list with a skin, built from cell lists (bins) in reduced
// coordinates of the periodic cell. A pair (i, j) is listed when its
// nearest-image distance is below R_i + R_j + skin. The list stays valid as
// long as no unlisted pair can have come into contact, which accounts for
// both grain displacements and the cell's own deformation since the build:
// a listed-out pair was at least R_i + R_j + skin apart; after the cell
// scales each axis by at least c = min_a h_a / h_a_build and the grains move
// by d_i, d_j, it is at least c (R_i + R_j + skin) - d_i - d_j apart.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/integrator.h"
#include "grainlog/engine/physics/periodic_cell.h"

namespace grainlog {

class NeighborList {
 public:
  explicit NeighborList(double skin = 0.1) : skin_(skin) {}

  double skin() const { return skin_; }
  long buildCount() const { return builds_; }

  // True when some pair could be in contact without being listed.
  bool needsRebuild(const Grains& grains, const PeriodicCell& cell) const;
  // The same test from the largest squared displacement since the build,
  // which the step measures in its drift pass (displacementSquared).
  bool needsRebuild(double max_displacement_squared, const PeriodicCell& cell) const;
  double displacementSquared(const Grains& g, const PeriodicCell& cell, size_t k) const {
    return buildPositions(cell).displacementSquared(g.state, k);  // 0 if never built: needsRebuild says so
  }
  BuildPositions buildPositions(const PeriodicCell& cell) const {
    return {sx_build_.data(), sy_build_.data(), sx_build_.size(), cell.h};
  }

  // The cell must exceed twice the listing range on each axis, so that the
  // nearest image is the only one in reach; otherwise an error message.
  std::string checkCellSize(const Grains& grains, const PeriodicCell& cell) const;

  // Lists the pairs in reach and hands them to the contact store, which
  // carries their history.
  void build(const Grains& grains, const PeriodicCell& cell, ContactStore& contacts);

  // The positions and cell of the last build: a restart rebuilds from them
  // and gets the very same list.
  const std::vector<double>& referenceX() const { return sx_build_; }
  const std::vector<double>& referenceY() const { return sy_build_; }
  const std::array<double, 2>& referenceH() const { return h_build_; }

 private:
  void recordReference(const Grains& grains, const PeriodicCell& cell);

  double skin_;
  long builds_ = 0;
  std::vector<double> sx_build_, sy_build_;
  std::array<double, 2> h_build_{0.0, 0.0};
  double max_radius_ = 0.0;
};

// Slow, obviously correct oracle: all pairs by brute force, same criterion.
std::vector<uint64_t> bruteForcePairKeys(const Grains& grains, const PeriodicCell& cell, double skin);

}  // namespace grainlog
