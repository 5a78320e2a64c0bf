// Grain storage: hot per-step state in separate arrays (structure of arrays),
// rarely-changing properties apart. A grain's id never changes and is what
// logs and contact keys use; the storage index equals the id today and is
// kept distinct in the API so that storage can later be re-sorted for
// locality.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace grainlog {

struct GrainProperties {
  std::vector<uint32_t> id;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;  // disk: I = m R^2 / 2
};

struct GrainState {
  // Reduced positions s in [0, 1): r = h s. Image counters record how many
  // times a grain wrapped, so h (s + image) is continuous in time.
  std::vector<double> sx, sy;
  std::vector<int32_t> image_x, image_y;
  // Fluctuating velocity u (v = hdot h^-1 r + u) and spin.
  std::vector<double> ux, uy, spin;
  // Net contact force and torque of the current step.
  std::vector<double> fx, fy, torque;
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
