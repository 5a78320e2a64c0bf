// Both tessellations from CGAL's plane triangulations of the grains and
// their periodic images in a band of width `margin` around the cell.
#include "grainlog/reanalysis/fields/tessellation.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace grainlog::reanalysis {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Where the copy with index e of the extended point set comes from.
struct ImageOf {
  uint32_t grain;
  std::array<int32_t, 2> image;
};

// The grains (primaries first, so that copy e < count is grain e) and their
// images within `margin` of the cell.
std::vector<ImageOf> imagesInBand(const std::vector<Vec2>& position, const std::vector<uint32_t>& grains, Vec2 cell,
                                  double margin) {
  std::vector<ImageOf> copies;
  for (uint32_t g : grains) copies.push_back({g, {0, 0}});
  for (uint32_t g : grains)
    for (int32_t mx = -1; mx <= 1; ++mx)
      for (int32_t my = -1; my <= 1; ++my) {
        if (mx == 0 && my == 0) continue;
        const double x = position[g][0] + mx * cell[0], y = position[g][1] + my * cell[1];
        if (x >= -margin && x < cell[0] + margin && y >= -margin && y < cell[1] + margin)
          copies.push_back({g, {mx, my}});
      }
  return copies;
}

Vec2 copyPosition(const std::vector<Vec2>& position, const ImageOf& c, Vec2 cell) {
  return {position[c.grain][0] + c.image[0] * cell[0], position[c.grain][1] + c.image[1] * cell[1]};
}

double polygonArea(const std::vector<Vec2>& p) {
  double twice = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * twice;
}

bool tilesCell(double area_sum, Vec2 cell) {
  return std::fabs(area_sum - cell[0] * cell[1]) <= 1e-9 * cell[0] * cell[1];
}

// Runs `attempt(margin)` with a band doubled until it tiles the cell; a
// band as wide as the cell is the last try (images reach one cell only).
template <typename Result, typename Attempt>
Result widenUntilTiled(double margin, Vec2 cell, const char* what, Attempt attempt) {
  const double widest = std::min(cell[0], cell[1]);
  for (margin = std::min(margin, widest);; margin = std::min(2.0 * margin, widest)) {
    Result result;
    if (attempt(margin, result)) return result;
    if (margin >= widest)
      throw std::runtime_error(std::string(what) + ": the elements do not tile the periodic cell (too few points?)");
  }
}

// ---- power diagram ----

using RegularVertex =
    CGAL::Triangulation_vertex_base_with_info_2<uint32_t, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using RegularFace = CGAL::Regular_triangulation_face_base_2<Kernel>;
using Regular = CGAL::Regular_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<RegularVertex, RegularFace>>;

bool powerDiagramInBand(const std::vector<Vec2>& position, const std::vector<double>& radius, Vec2 cell, double margin,
                        bool keep_polygons, PowerDiagram& out) {
  std::vector<uint32_t> all(position.size());
  for (uint32_t g = 0; g < all.size(); ++g) all[g] = g;
  const std::vector<ImageOf> copies = imagesInBand(position, all, cell, margin);
  std::vector<std::pair<Regular::Weighted_point, uint32_t>> points;
  points.reserve(copies.size());
  for (uint32_t e = 0; e < copies.size(); ++e) {
    const Vec2 p = copyPosition(position, copies[e], cell);
    const double r = radius[copies[e].grain];
    points.emplace_back(Regular::Weighted_point(Regular::Bare_point(p[0], p[1]), r * r), e);
  }
  Regular triangulation(points.begin(), points.end());

  out.area.assign(position.size(), 0.0);
  if (keep_polygons) out.polygon.assign(position.size(), {});
  double area_sum = 0.0;
  std::vector<Vec2> corners;
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) {
    if (v->info() >= position.size()) continue;  // an image: its primary has the cell
    corners.clear();
    auto face = triangulation.incident_faces(v), done = face;
    do {
      if (triangulation.is_infinite(face)) return false;  // unbounded: the band is too thin
      const auto c = triangulation.weighted_circumcenter(face);
      corners.push_back({c.x(), c.y()});
    } while (++face != done);
    const double a = polygonArea(corners);
    out.area[v->info()] = a;
    area_sum += a;
    if (keep_polygons) out.polygon[v->info()] = corners;
  }
  return tilesCell(area_sum, cell);
}

// ---- Delaunay mesh ----

using DelaunayVertex = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, Kernel>;
using Delaunay = CGAL::Delaunay_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<DelaunayVertex, CGAL::Triangulation_face_base_2<Kernel>>>;

bool delaunayInBand(const std::vector<Vec2>& position, const std::vector<uint32_t>& grains, Vec2 cell, double margin,
                    std::vector<MeshTriangle>& out) {
  const std::vector<ImageOf> copies = imagesInBand(position, grains, cell, margin);
  std::vector<std::pair<Delaunay::Point, uint32_t>> points;
  points.reserve(copies.size());
  for (uint32_t e = 0; e < copies.size(); ++e) {
    const Vec2 p = copyPosition(position, copies[e], cell);
    points.emplace_back(Delaunay::Point(p[0], p[1]), e);
  }
  Delaunay triangulation(points.begin(), points.end());

  out.clear();
  double area_sum = 0.0;
  for (auto f = triangulation.finite_faces_begin(); f != triangulation.finite_faces_end(); ++f) {
    MeshTriangle t;
    std::array<Vec2, 3> p;
    int lowest = 0;  // the vertex of the smallest grain index
    for (int v = 0; v < 3; ++v) {
      const ImageOf& c = copies[f->vertex(v)->info()];
      t.grain[v] = c.grain;
      t.image[v] = c.image;
      p[v] = copyPosition(position, c, cell);
      if (c.grain < t.grain[lowest]) lowest = v;
    }
    // Each periodic triangle once: the copy in which its lowest grain is
    // the primary (an exact, integer rule, unlike a test on the centroid).
    if (t.image[lowest][0] != 0 || t.image[lowest][1] != 0) continue;
    area_sum += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
    out.push_back(t);
  }
  return tilesCell(area_sum, cell);
}

}  // namespace

PowerDiagram radicalVoronoi(const std::vector<Vec2>& position, const std::vector<double>& radius, Vec2 cell,
                            bool keep_polygons) {
  if (position.size() != radius.size() || position.empty())
    throw std::invalid_argument("radicalVoronoi: " + std::to_string(position.size()) + " positions and " +
                                std::to_string(radius.size()) + " radii");
  const double largest = *std::max_element(radius.begin(), radius.end());
  return widenUntilTiled<PowerDiagram>(4.0 * largest, cell, "radical Voronoi tessellation",
                                       [&](double margin, PowerDiagram& out) {
                                         return powerDiagramInBand(position, radius, cell, margin, keep_polygons, out);
                                       });
}

std::vector<MeshTriangle> periodicDelaunay(const std::vector<Vec2>& position, const std::vector<uint8_t>& include,
                                           Vec2 cell) {
  std::vector<uint32_t> grains;
  for (uint32_t g = 0; g < position.size(); ++g)
    if (include[g]) grains.push_back(g);
  if (grains.size() < 3) throw std::invalid_argument("periodicDelaunay: fewer than 3 points");
  const double spacing = std::sqrt(cell[0] * cell[1] / static_cast<double>(grains.size()));
  return widenUntilTiled<std::vector<MeshTriangle>>(4.0 * spacing, cell, "periodic Delaunay triangulation",
                                                    [&](double margin, std::vector<MeshTriangle>& out) {
                                                      return delaunayInBand(position, grains, cell, margin, out);
                                                    });
}

}  // namespace grainlog::reanalysis
