// The multi-scale fields of a real run log against a second, deliberately
// naive computation written here from the definitions alone:
//
// - strain: each grain's displacement as the minimum image of its wrapped
//   positions' difference, each triangle edge by minimum image at the
//   window's start (valid while displacements stay below half a cell), the
//   gradient from the two edges; no image counters anywhere;
// - stress: each grain's moment of eq. (1) summed grain by grain over every
//   contact record, and its radical Voronoi area by clipping a square with
//   the power bisector of every other disk and its periodic copies.
//
// The fast paths share none of this code (the mesh's copies, the unwrapped
// positions, the per-contact loop, CGAL's regular triangulation).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <string>
#include <vector>

#include "fixture_logs.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/fields/coarse_graining.h"
#include "grainlog/reanalysis/fields/element_strain.h"
#include "grainlog/reanalysis/fields/multiscale.h"

namespace gr = grainlog::reanalysis;
using gr::Tensor2;
using gr::Vec2;

namespace {

double nearestImage(double d, double side) {
  return d - side * std::nearbyint(d / side);
}

Vec2 wrapped(const grainlog::log::StateRecord& s, size_t k) {
  return {s.sx[k] * s.cell.h[0], s.sy[k] * s.cell.h[1]};
}

// One triangle, the naive way.
struct NaiveTriangle {
  double area = 0.0;
  Vec2 centroid{0, 0};
  Tensor2 gradient;
};

NaiveTriangle naiveTriangle(const gr::MeshTriangle& t, const grainlog::log::StateRecord& a,
                            const grainlog::log::StateRecord& b) {
  Vec2 displacement[3];
  for (int v = 0; v < 3; ++v) {
    const Vec2 p0 = wrapped(a, t.grain[v]), p1 = wrapped(b, t.grain[v]);
    for (int d = 0; d < 2; ++d) displacement[v][d] = nearestImage(p1[d] - p0[d], b.cell.h[d]);
  }
  const Vec2 origin = wrapped(a, t.grain[0]);
  Eigen::Matrix2d edges, edge_displacements;
  Vec2 centroid = origin;
  for (int v = 1; v < 3; ++v) {
    const Vec2 p = wrapped(a, t.grain[v]);
    for (int d = 0; d < 2; ++d) {
      const double raw = p[d] - origin[d];
      const double edge = nearestImage(raw, a.cell.h[d]);
      const double cells = std::nearbyint((edge - raw) / a.cell.h[d]);  // the copy the edge reaches
      edges(d, v - 1) = edge;
      edge_displacements(d, v - 1) = displacement[v][d] - displacement[0][d] + cells * (b.cell.h[d] - a.cell.h[d]);
      centroid[d] += edge / 3.0;
    }
  }
  NaiveTriangle n;
  n.area = 0.5 * std::fabs(edges.determinant());
  n.centroid = centroid;
  n.gradient = edge_displacements * edges.inverse();
  return n;
}

// Eq. (1) grain by grain: for grain g, every contact record it is part of.
std::vector<Tensor2> naiveMoments(const grainlog::log::StateRecord& s) {
  std::vector<Tensor2> moment(s.grainCount(), Tensor2::Zero());
  for (size_t g = 0; g < s.grainCount(); ++g)
    for (size_t c = 0; c < s.contact_key.size(); ++c) {
      const uint32_t lo = static_cast<uint32_t>(s.contact_key[c] >> 32);
      const uint32_t hi = static_cast<uint32_t>(s.contact_key[c] & 0xffffffffu);
      if (s.id[g] != lo && s.id[g] != hi) continue;
      const uint32_t other_id = s.id[g] == lo ? hi : lo;
      size_t o = 0;
      while (s.id[o] != other_id) ++o;
      const Vec2 pg = wrapped(s, g), po = wrapped(s, o);
      const Eigen::Vector2d towards(nearestImage(po[0] - pg[0], s.cell.h[0]), nearestImage(po[1] - pg[1], s.cell.h[1]));
      const Eigen::Vector2d n = towards.normalized(), t(-n.y(), n.x());
      const double overlap = s.radius[g] + s.radius[o] - towards.norm();
      // The force g exerts on the other grain: the normal one pushes it away
      // along n, the tangential one is ft along g's own tangent.
      const Eigen::Vector2d force = s.contact_fn[c] * n + s.contact_ft[c] * t;
      moment[g] += ((s.radius[g] - 0.5 * overlap) * n) * force.transpose();
    }
  return moment;
}

// The part of `polygon` where a.x <= b (Sutherland-Hodgman, one edge).
std::vector<Eigen::Vector2d> clip(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& a, double b) {
  std::vector<Eigen::Vector2d> out;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& p = polygon[k];
    const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
    const double fp = a.dot(p) - b, fq = a.dot(q) - b;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) out.push_back(p + (q - p) * (fp / (fp - fq)));
  }
  return out;
}

double polygonArea(const std::vector<Eigen::Vector2d>& p) {
  double twice = 0.0;
  for (size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d& a = p[k];
    const Eigen::Vector2d& b = p[(k + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::fabs(twice);
}

// Each grain's power cell: a square around it cut by the power bisector
// of every other disk within reach, and of every periodic copy.
std::vector<double> naivePowerAreas(const grainlog::log::StateRecord& s) {
  const double reach = 4.0;  // Dmax = 1: power cells of a dense packing are far smaller
  std::vector<double> area(s.grainCount());
  for (size_t g = 0; g < s.grainCount(); ++g) {
    std::vector<Eigen::Vector2d> cell = {{-reach, -reach}, {reach, -reach}, {reach, reach}, {-reach, reach}};
    const Vec2 pg = wrapped(s, g);
    for (size_t o = 0; o < s.grainCount(); ++o)
      for (int ix = -1; ix <= 1; ++ix)
        for (int iy = -1; iy <= 1; ++iy) {
          if (o == g && ix == 0 && iy == 0) continue;
          const Vec2 po = wrapped(s, o);
          const Eigen::Vector2d d(po[0] + ix * s.cell.h[0] - pg[0], po[1] + iy * s.cell.h[1] - pg[1]);
          if (d.norm() > 2 * reach) continue;
          // |x|^2 - r_g^2 <= |x - d|^2 - r_o^2  <=>  2 d.x <= |d|^2 + r_g^2 - r_o^2
          cell = clip(cell, 2.0 * d, d.squaredNorm() + s.radius[g] * s.radius[g] - s.radius[o] * s.radius[o]);
          if (cell.empty()) break;
        }
    area[g] = cell.empty() ? 0.0 : polygonArea(cell);
  }
  return area;
}

double largestEntry(const std::vector<Tensor2>& v) {
  double m = 0.0;
  for (const Tensor2& t : v) m = std::max(m, t.cwiseAbs().maxCoeff());
  return m;
}

void expectSameCurves(const std::vector<gr::ScalePoint>& fast, const std::vector<gr::ScalePoint>& naive,
                      double tolerance) {
  ASSERT_EQ(fast.size(), naive.size());
  for (size_t k = 0; k < fast.size(); ++k) {
    EXPECT_EQ(fast[k].boxes, naive[k].boxes) << "rung " << k;
    EXPECT_NEAR(fast[k].L, naive[k].L, 1e-9 * naive[k].L) << "rung " << k;
    for (size_t q = 0; q < fast[k].moment.size(); ++q)
      EXPECT_NEAR(fast[k].moment[q], naive[k].moment[q], tolerance * std::fabs(naive[k].moment[q]))
          << "rung " << k << " moment " << q;
  }
}

// On the fixture set `fields` (tests/fixtures/make_logs.sh, made once per
// ctest run, by the Release engine where the suite is the sanitizers'):
// `short`, a biaxial test of 200 grains to tau = 1.5 from a packing that the
// preparation stirred, so grains have crossed the boundary before any window
// starts.
class ReferenceFields : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(grainlog::testing::fixtureSetIsWhole("fields")); }

  // Windows from the first snapshot, a later one, to some snapshots after.
  static std::vector<std::pair<grainlog::log::StateRecord, grainlog::log::StateRecord>> windows() {
    const grainlog::log::RunLogReader reader((grainlog::testing::fixtureSet("fields") / "short").string());
    const auto& s = reader.snapshots();
    EXPECT_GE(s.size(), 6u);
    std::vector<std::pair<grainlog::log::StateRecord, grainlog::log::StateRecord>> w;
    if (s.size() < 6) return w;
    w.emplace_back(reader.readSnapshot(s[0]), reader.readSnapshot(s[2]));
    w.emplace_back(reader.readSnapshot(s[s.size() / 2]), reader.readSnapshot(s[s.size() - 1]));
    return w;
  }
};

}  // namespace

TEST_F(ReferenceFields, EveryTriangleOfARealWindowHasTheNaiveGradient) {
  const auto w = windows();
  ASSERT_FALSE(w.empty());
  for (const auto& [a, b] : w) {
    gr::SnapshotAnalysis from(a, 2), to(b, 2);
    const std::vector<gr::MeshTriangle>& mesh = from.mesh();
    ASSERT_GT(mesh.size(), 200u);
    size_t mixed = 0, crossed = 0;
    for (const gr::MeshTriangle& t : mesh)
      mixed += a.image_x[t.grain[0]] != a.image_x[t.grain[1]] || a.image_x[t.grain[0]] != a.image_x[t.grain[2]] ||
               a.image_y[t.grain[0]] != a.image_y[t.grain[1]] || a.image_y[t.grain[0]] != a.image_y[t.grain[2]];
    for (size_t k = 0; k < a.grainCount(); ++k) crossed += a.image_x[k] != b.image_x[k] || a.image_y[k] != b.image_y[k];
    ASSERT_GT(mixed, 10u) << "the window must start with triangles whose vertices' image counters differ";

    const std::vector<gr::ElementStrain> fast = gr::elementStrains(mesh, from.view(), to.view());
    std::vector<NaiveTriangle> naive;
    double largest = 0.0;
    for (const gr::MeshTriangle& t : mesh) {
      naive.push_back(naiveTriangle(t, a, b));
      largest = std::max(largest, naive.back().gradient.cwiseAbs().maxCoeff());
    }
    ASSERT_GT(largest, 1e-6) << "the window must strain the packing";
    for (size_t k = 0; k < mesh.size(); ++k) {
      EXPECT_NEAR(fast[k].area, naive[k].area, 1e-12 * naive[k].area) << "triangle " << k;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          EXPECT_NEAR(fast[k].gradient(i, j), naive[k].gradient(i, j), 1e-9 * largest)
              << "triangle " << k << " (" << i << "," << j << "), window " << a.step << " - " << b.step
              << ", grains crossing in it: " << crossed;
    }

    // The whole strain curve, coarse-grained from the naive elements.
    gr::ItemField reference;
    reference.cell = from.view().cellSize();
    for (const NaiveTriangle& n : naive) {
      reference.location.push_back(n.centroid);
      reference.area_end.push_back(n.area);
      reference.value_end.push_back(n.area * n.gradient);
    }
    const std::vector<gr::BoxTiling> ladder = gr::boxLadder(reference.cell, from.largestDiameter(), std::sqrt(2.0));
    expectSameCurves(gr::coarseGrain(gr::strainField(from, to), ladder, {1.0, 2.0}),
                     gr::coarseGrain(reference, ladder, {1.0, 2.0}), 1e-9);
  }
}

TEST_F(ReferenceFields, GrainMomentsAndPowerAreasOfARealSnapshotAreTheNaiveOnes) {
  const auto w = windows();
  ASSERT_FALSE(w.empty());
  const auto& [a, b] = w.back();
  ASSERT_EQ(a.contact_fn.size(), a.contact_key.size()) << "snapshots record normal forces";
  gr::SnapshotAnalysis from(a, 2), to(b, 2);

  const std::vector<Tensor2> moments = naiveMoments(a);
  const double scale = largestEntry(moments);
  ASSERT_GT(scale, 0.0);
  for (size_t g = 0; g < moments.size(); ++g)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(from.stressMoments()[g](i, j), moments[g](i, j), 1e-12 * scale) << "grain " << g;

  const std::vector<double> areas = naivePowerAreas(a);
  double total = 0.0;
  for (size_t g = 0; g < areas.size(); ++g) {
    EXPECT_NEAR(from.voronoi().area[g], areas[g], 1e-9) << "grain " << g;
    total += areas[g];
  }
  EXPECT_NEAR(total, a.cell.h[0] * a.cell.h[1], 1e-9 * total) << "the naive cells tile the cell too";

  // The stress-rate curve from the naive moments and areas at both ends.
  gr::ItemField reference;
  reference.cell = from.view().cellSize();
  reference.location = from.positions();
  reference.area_start = areas;
  reference.area_end = naivePowerAreas(b);
  reference.value_start = moments;
  reference.value_end = naiveMoments(b);
  reference.duration = static_cast<double>(b.step - a.step) * a.dt;
  const std::vector<gr::BoxTiling> ladder = gr::boxLadder(reference.cell, from.largestDiameter(), std::sqrt(2.0));
  expectSameCurves(gr::coarseGrain(gr::stressRateField(from, to), ladder, {1.0, 2.0}),
                   gr::coarseGrain(reference, ladder, {1.0, 2.0}), 1e-7);
}
