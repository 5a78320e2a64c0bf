#include "grainlog/reanalysis/element_strain.h"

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

std::vector<ElementStrain> elementStrains(const std::vector<MeshTriangle>& mesh, const SnapshotView& from,
                                          const SnapshotView& to) {
  requireSameGrains(from, to);
  const Vec2 h0 = from.cellSize(), h1 = to.cellSize();
  std::vector<ElementStrain> out;
  out.reserve(mesh.size());
  for (const MeshTriangle& t : mesh) {
    Eigen::Vector2d x[3], u[3];
    for (int v = 0; v < 3; ++v) {
      const uint32_t g = t.grain[v];
      const Vec2 p = from.position(g), start = from.unwrapped(g), end = to.unwrapped(g);
      for (int d = 0; d < 2; ++d) {
        const double m = t.image[v][d];
        x[v][d] = p[d] + m * h0[d];
        u[v][d] = end[d] - start[d] + m * (h1[d] - h0[d]);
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
