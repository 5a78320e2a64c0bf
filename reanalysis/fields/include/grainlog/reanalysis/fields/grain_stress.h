// Per-grain stress moments, the summands of the paper's eq. (1):
//   M^g = sum over g's contacts c of (r^c - r^g) (x) f^{gc},
// with f^{gc} the force grain g exerts on its partner at c, so that
// compression is positive as in the engine's stress, and the contact point
// r^c mid-overlap, where the engine applies the force. The stress of a set
// of grains is sum M^g / (sum of their Voronoi areas); over the whole cell it
// is the contact part of the sample stress.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "grainlog/reanalysis/fields/snapshot_view.h"

namespace grainlog::reanalysis {

using Tensor2 = Eigen::Matrix2d;  // T(i, j): component along e_i (x) e_j

std::vector<Tensor2> grainStressMoments(const SnapshotView& view);

// The shear invariant x_I - x_II: the difference of the principal values
// of the tensor's symmetric part (never a single component).
double shearInvariant(const Tensor2& t);

}  // namespace grainlog::reanalysis
