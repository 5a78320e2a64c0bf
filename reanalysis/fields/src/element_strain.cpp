#include "grainlog/reanalysis/fields/element_strain.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace grainlog::reanalysis {

namespace {

void requireSameGrains(const SnapshotView& from, const SnapshotView& to) {
  if (from.state().id != to.state().id)
    throw std::invalid_argument("snapshots at steps " + std::to_string(from.state().step) + " and " +
                                std::to_string(to.state().step) + " do not hold the same grains");
}

}  // namespace

Vec2 copyDisplacement(const SnapshotView& from, const SnapshotView& to, uint32_t grain,
                      const std::array<int32_t, 2>& copy) {
  const Vec2 h0 = from.cellSize(), h1 = to.cellSize();
  const Vec2 start = from.unwrapped(grain), end = to.unwrapped(grain);
  // The unwrapped positions already hold the image counters; the copy's
  // offset is counted from the grain's image at the window's start.
  const double shift[2] = {static_cast<double>(copy[0]) - from.state().image_x[grain],
                           static_cast<double>(copy[1]) - from.state().image_y[grain]};
  return {end[0] - start[0] + shift[0] * (h1[0] - h0[0]), end[1] - start[1] + shift[1] * (h1[1] - h0[1])};
}

std::vector<ElementStrain> elementStrains(const std::vector<MeshTriangle>& mesh, const SnapshotView& from,
                                          const SnapshotView& to) {
  requireSameGrains(from, to);
  const Vec2 h0 = from.cellSize();
  std::vector<ElementStrain> out;
  out.reserve(mesh.size());
  for (const MeshTriangle& t : mesh) {
    Eigen::Vector2d x[3], u[3];
    for (int v = 0; v < 3; ++v) {
      const uint32_t g = t.grain[v];
      const Vec2 p = from.position(g), d = copyDisplacement(from, to, g, t.image[v]);
      for (int k = 0; k < 2; ++k) {
        x[v][k] = p[k] + t.image[v][k] * h0[k];
        u[v][k] = d[k];
      }
    }
    Tensor2 edges, edge_displacements;
    edges << x[1] - x[0], x[2] - x[0];
    edge_displacements << u[1] - u[0], u[2] - u[0];
    ElementStrain e;
    e.area = 0.5 * std::fabs(edges.determinant());
    const Eigen::Vector2d c = (x[0] + x[1] + x[2]) / 3.0;
    e.centroid = {c.x(), c.y()};
    e.gradient = edge_displacements * edges.inverse();
    out.push_back(e);
  }
  return out;
}

}  // namespace grainlog::reanalysis
