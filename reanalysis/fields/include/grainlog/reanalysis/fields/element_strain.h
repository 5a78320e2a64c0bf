// Strain of the mesh elements over a window: per Delaunay triangle, the
// displacement gradient of the linear interpolant of its vertices'
// displacements between two snapshots (grad u = [du1 du2] [dx1 dx2]^-1 over
// two edges, which is Green's theorem over the triangle's edges).
//
// A vertex is a grain's periodic copy m cells away from the grain's place in
// the cell at the window's start: it sits at h_start (s_start + m). The
// grain's unwrapped position U = h (s + image) counts the cell crossings
// since the run began, so the copy moves by
//   U_end - U_start + (m - image_start) (h_end - h_start),
// which for m = 0 is the grain's own incremental displacement: a grain that
// stays put in the cell moves by (h_end - h_start) s_start, the cell's
// affine motion at its place, whatever its image counter. The elements of
// the periodic mesh then average exactly to the cell's own deformation.
#pragma once

#include <array>
#include <vector>

#include "grainlog/reanalysis/fields/grain_stress.h"
#include "grainlog/reanalysis/fields/tessellation.h"

namespace grainlog::reanalysis {

struct ElementStrain {
  double area = 0.0;    // at the window's start
  Vec2 centroid{0, 0};  // at the window's start, in the cell
  Tensor2 gradient;     // d u_i / d x_j over the window
};

// The displacement over the window of grain `grain`'s copy `copy` cells away
// from its place in the cell at the window's start (storage index; the
// snapshots hold the same grains in the same order).
Vec2 copyDisplacement(const SnapshotView& from, const SnapshotView& to, uint32_t grain,
                      const std::array<int32_t, 2>& copy);

// `from`, `to`: the snapshots bracketing the window (same grains, same order).
std::vector<ElementStrain> elementStrains(const std::vector<MeshTriangle>& mesh, const SnapshotView& from,
                                          const SnapshotView& to);

}  // namespace grainlog::reanalysis
