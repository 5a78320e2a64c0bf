// The two tessellations of the paper's multi-scale analysis, periodic in a
// rectangular cell [0, hx) x [0, hy):
//
// - the modified (radical, power) Voronoi diagram of the disks: each grain's
//   cell, whose areas partition the cell; used to weigh stresses;
// - the Delaunay triangulation of a subset of the grain centres (the
//   non-rattlers): the mesh whose elements carry the strain.
//
// CGAL has no periodic regular triangulation, and its periodic Delaunay
// triangulation needs a square domain (docs/reanalysis.md, "Tessellations"),
// so both are built as ordinary triangulations of the grains plus their
// periodic images in a band around the cell, and each periodic element is
// kept once. Both check that their elements tile the cell exactly and widen
// the band until they do. CGAL stays inside tessellation.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "grainlog/reanalysis/fields/snapshot_view.h"

namespace grainlog::reanalysis {

struct PowerDiagram {
  std::vector<double> area;                // per grain; 0 for a disk whose power cell is empty
  std::vector<std::vector<Vec2>> polygon;  // per grain, counterclockwise (only when asked for)
};

// `position` in the cell, `radius` per grain.
PowerDiagram radicalVoronoi(const std::vector<Vec2>& position, const std::vector<double>& radius, Vec2 cell,
                            bool keep_polygons = false);

// A triangle of the periodic mesh: vertex v is grain `grain[v]` shifted by
// `image[v]` cells (its position is position[grain] + image * h). Each
// periodic triangle appears once, as the copy whose centroid is in the cell.
struct MeshTriangle {
  std::array<uint32_t, 3> grain{};
  std::array<std::array<int32_t, 2>, 3> image{};
};

// The Delaunay triangulation of the grains with `include[k]` set.
std::vector<MeshTriangle> periodicDelaunay(const std::vector<Vec2>& position, const std::vector<uint8_t>& include,
                                           Vec2 cell);

}  // namespace grainlog::reanalysis
