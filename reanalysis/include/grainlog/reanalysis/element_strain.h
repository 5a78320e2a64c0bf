// Strain of the mesh elements over a window: per Delaunay triangle, the
// displacement gradient of the linear interpolant of its vertices'
// displacements between two snapshots (grad u = [du1 du2] [dx1 dx2]^-1 over
// two edges, which is Green's theorem over the triangle's edges).
// Displacements are unwrapped through the cell: a vertex that is an image
// shifted by m cells moves by u + (h_end - h_start) m, so the elements of the
// periodic mesh average exactly to the cell's own deformation.
#pragma once

#include <vector>

#include "grainlog/reanalysis/grain_stress.h"
#include "grainlog/reanalysis/tessellation.h"

namespace grainlog::reanalysis {

struct ElementStrain {
  double area = 0.0;         // at the window's start
  Vec2 centroid{0, 0};       // at the window's start, in the cell
  Tensor2 gradient;          // d u_i / d x_j over the window
};

// `from`, `to`: the snapshots bracketing the window (same grains, same order).
std::vector<ElementStrain> elementStrains(const std::vector<MeshTriangle>& mesh, const SnapshotView& from,
                                          const SnapshotView& to);

}  // namespace grainlog::reanalysis
