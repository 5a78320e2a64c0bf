#include "grainlog/reanalysis/fields/grain_stress.h"

#include <cmath>

namespace grainlog::reanalysis {

std::vector<Tensor2> grainStressMoments(const SnapshotView& view) {
  std::vector<Tensor2> moment(view.grainCount(), Tensor2::Zero());
  const std::vector<double>& radius = view.state().radius;
  for (const ContactView& c : view.contacts()) {
    const Eigen::Vector2d branch(c.branch[0], c.branch[1]);  // from a to b
    const double distance = branch.norm();
    if (distance <= 0.0) continue;
    const Eigen::Vector2d n = branch / distance, t(-n.y(), n.x());
    const double overlap = radius[c.a] + radius[c.b] - distance;
    // The force on b (the engine's convention) is what a exerts at c.
    const Eigen::Vector2d force_by_a = c.fn * n + c.ft * t;
    const Eigen::Vector2d lever_a = (radius[c.a] - 0.5 * overlap) * n;  // r^c - r^a
    const Eigen::Vector2d lever_b = lever_a - branch;                   // r^c - r^b
    moment[c.a] += lever_a * force_by_a.transpose();
    moment[c.b] -= lever_b * force_by_a.transpose();
  }
  return moment;
}

double shearInvariant(const Tensor2& t) {
  const double half_difference = 0.5 * (t(0, 0) - t(1, 1));
  const double shear = 0.5 * (t(0, 1) + t(1, 0));
  return 2.0 * std::sqrt(half_difference * half_difference + shear * shear);
}

}  // namespace grainlog::reanalysis
