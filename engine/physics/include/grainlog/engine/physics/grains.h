// Grain storage: hot per-step state in separate arrays (structure of arrays),
// rarely-changing properties apart. A grain's id never changes and is what
// logs and contact keys use; the storage index equals the id today and is
// kept distinct in the API so that storage can later be re-sorted for
// locality.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grainlog/vocabulary/grain_state.h"

namespace grainlog {

struct GrainProperties {
  std::vector<uint32_t> id;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;  // disk: I = m R^2 / 2
};


class Grains {
 public:
  Grains() = default;
  // Disks of 2D mass density `density` (mass per unit area).
  Grains(const std::vector<double>& radii, double density);
  // Disks with given masses (imported packings keep their masses).
  Grains(const std::vector<double>& radii, const std::vector<double>& masses);

  size_t size() const { return props.radius.size(); }
  double totalMass() const;
  double meanMass() const { return totalMass() / static_cast<double>(size()); }
  double minMass() const;
  double maxRadius() const;
  double minRadius() const;
  double solidArea() const;  // sum of pi R^2

  GrainProperties props;
  GrainState state;
};

// Sets the force and torque of grains [begin, end) to zero, for a pass to
// add into.
void clearForces(GrainState& s, size_t begin, size_t end);

}  // namespace grainlog
