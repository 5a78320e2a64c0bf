// The multi-scale analysis on cases with known answers: tessellations of
// lattices, the identities of the periodic mesh and of eq. (1) over the
// whole cell, affine and localised fields, the crossover fit and the
// critical-point detector.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "builders.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "grainlog/reanalysis/fields/coarse_graining.h"
#include "grainlog/reanalysis/fields/crossover.h"
#include "grainlog/reanalysis/fields/element_strain.h"
#include "grainlog/reanalysis/fields/multiscale.h"
#include "grainlog/reanalysis/timeline/run_timeline.h"

namespace gr = grainlog::reanalysis;
using gr::Vec2;

namespace {

double sum(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

// A snapshot record of grains at reduced positions, with no contacts.
grainlog::log::StateRecord pointsState(const std::vector<Vec2>& reduced, Vec2 cell, double radius = 0.5) {
  grainlog::log::StateRecord s;
  s.dt = 1.0;
  s.cell.h = cell;
  s.reference_h_y0 = cell[1];
  for (size_t k = 0; k < reduced.size(); ++k) {
    s.id.push_back(static_cast<uint32_t>(k));
    s.radius.push_back(radius);
    s.mass.push_back(1.0);
    s.sx.push_back(reduced[k][0]);
    s.sy.push_back(reduced[k][1]);
    s.image_x.push_back(0);
    s.image_y.push_back(0);
    for (auto* v : {&s.ux, &s.uy, &s.spin, &s.fx, &s.fy, &s.torque}) v->push_back(0.0);
  }
  return s;
}

std::vector<Vec2> randomReduced(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> p(n);
  for (Vec2& x : p) x = {u(rng), u(rng)};
  return p;
}

std::vector<Vec2> absolute(const std::vector<Vec2>& reduced, Vec2 cell) {
  std::vector<Vec2> p;
  for (const Vec2& s : reduced) p.push_back({s[0] * cell[0], s[1] * cell[1]});
  return p;
}

}  // namespace

TEST(Tessellation, HexagonalPackingGivesEveryDiskItsHexagon) {
  const double a = 1.0;  // spacing = diameter
  const int columns = 8, rows = 6;
  const Vec2 cell{columns * a, rows * a * std::sqrt(3.0) / 2};
  std::vector<Vec2> p;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) p.push_back({(c + 0.5 * (r % 2) + 0.25) * a, (r + 0.5) * a * std::sqrt(3.0) / 2});
  const gr::PowerDiagram d = gr::radicalVoronoi(p, std::vector<double>(p.size(), 0.5 * a), cell, true);
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(d.area[k], std::sqrt(3.0) / 2 * a * a, 1e-12) << k;
    EXPECT_GE(d.polygon[k].size(), 6u);
  }
  EXPECT_NEAR(sum(d.area), cell[0] * cell[1], 1e-10);
}

TEST(Tessellation, RadicalLinesSitWhereThePowerDistanceSays) {
  // Columns of big and small disks alternating along x, spacing d: the
  // boundary between them is the radical line, at (d^2 + R1^2 - R2^2)/(2d)
  // from the big disk's centre, so the big cells are wider than d.
  const double d = 1.0, b = 1.0, R1 = 0.6, R2 = 0.3;
  const int pairs = 3, rows = 4;
  const Vec2 cell{2 * pairs * d, rows * b};
  std::vector<Vec2> p;
  std::vector<double> r;
  for (int row = 0; row < rows; ++row)
    for (int c = 0; c < 2 * pairs; ++c) {
      p.push_back({(c + 0.5) * d, (row + 0.5) * b});
      r.push_back(c % 2 ? R2 : R1);
    }
  const gr::PowerDiagram diagram = gr::radicalVoronoi(p, r, cell);
  const double big_width = (d * d + R1 * R1 - R2 * R2) / d;
  for (size_t k = 0; k < p.size(); ++k)
    EXPECT_NEAR(diagram.area[k], b * (r[k] == R1 ? big_width : 2 * d - big_width), 1e-12) << k;
}

TEST(Tessellation, VoronoiOfAPolydisperseGasPartitionsTheCell) {
  const Vec2 cell{23.0, 17.0};
  const std::vector<Vec2> p = absolute(randomReduced(400, 3), cell);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.2, 0.6);
  std::vector<double> r(p.size());
  for (double& x : r) x = u(rng);
  const gr::PowerDiagram d = gr::radicalVoronoi(p, r, cell);
  EXPECT_NEAR(sum(d.area), cell[0] * cell[1], 1e-9 * cell[0] * cell[1]);
  for (double a : d.area) EXPECT_GE(a, 0.0);
}

TEST(Tessellation, PeriodicDelaunayHasTwiceAsManyTrianglesAsPoints) {
  // On a torus V - E + F = 0 and 3F = 2E, so F = 2V.
  const Vec2 cell{20.0, 13.0};
  const std::vector<Vec2> p = absolute(randomReduced(300, 5), cell);
  std::vector<uint8_t> include(p.size(), 1);
  for (size_t k = 0; k < p.size(); k += 7) include[k] = 0;  // as rattlers
  const size_t used = std::count(include.begin(), include.end(), 1);
  const std::vector<gr::MeshTriangle> mesh = gr::periodicDelaunay(p, include, cell);
  EXPECT_EQ(mesh.size(), 2 * used);
  for (const gr::MeshTriangle& t : mesh)
    for (uint32_t g : t.grain) EXPECT_TRUE(include[g]) << g;
}

namespace {

// Strain field between two synthetic snapshots (all grains in the mesh).
struct StrainCase {
  std::unique_ptr<gr::SnapshotAnalysis> from, to;
  gr::ItemField field;
  std::vector<gr::BoxTiling> ladder;
};

StrainCase strainCase(const grainlog::log::StateRecord& a, const grainlog::log::StateRecord& b) {
  StrainCase c;
  c.from = std::make_unique<gr::SnapshotAnalysis>(a, 0);  // no contacts: keep every grain
  c.to = std::make_unique<gr::SnapshotAnalysis>(b, 0);
  c.field = gr::strainField(*c.from, *c.to);
  c.ladder = gr::boxLadder(a.cell.h, 1.5, std::sqrt(2.0));
  return c;
}

}  // namespace

TEST(StrainField, WholeCellStrainIsTheCellsOwnAcrossImages) {
  const Vec2 cell{30.0, 25.0};
  const std::vector<Vec2> s0 = randomReduced(700, 7);
  grainlog::log::StateRecord a = pointsState(s0, cell), b = a;
  b.cell.h = {cell[0] * 1.0004, cell[1] * (1 - 0.0011)};
  std::mt19937_64 rng(8);
  std::normal_distribution<double> jitter(0.0, 0.01);
  int crossed = 0;
  for (size_t k = 0; k < s0.size(); ++k) {
    double x = b.sx[k] + jitter(rng), y = b.sy[k] + jitter(rng);
    b.image_x[k] = static_cast<int32_t>(std::floor(x));
    b.image_y[k] = static_cast<int32_t>(std::floor(y));
    crossed += b.image_x[k] != 0 || b.image_y[k] != 0;
    b.sx[k] = x - std::floor(x);
    b.sy[k] = y - std::floor(y);
  }
  ASSERT_GT(crossed, 5) << "some grains must cross the boundary";
  StrainCase c = strainCase(a, b);
  const std::vector<gr::ScalePoint> curve = gr::coarseGrain(c.field, c.ladder, {1.0});
  ASSERT_EQ(curve.back().boxes, 1);
  const double d_eps_xx = b.cell.h[0] / a.cell.h[0] - 1, d_eps_yy = b.cell.h[1] / a.cell.h[1] - 1;
  EXPECT_NEAR(curve.back().moment[0], std::fabs(d_eps_yy - d_eps_xx), 1e-12);
  EXPECT_NEAR(curve.back().L, std::sqrt(cell[0] * cell[1]), 1e-9);
  EXPECT_GT(curve.front().moment[0], 2 * curve.back().moment[0]) << "the jitter shows at small scales";
}

TEST(StrainField, AffineDisplacementGivesTheSameStrainAtEveryScale) {
  const Vec2 cell{30.0, 25.0};
  grainlog::log::StateRecord a = pointsState(randomReduced(700, 9), cell), b = a;
  b.cell.h = {cell[0] * 1.002, cell[1] * 0.997};  // same reduced positions: affine
  StrainCase c = strainCase(a, b);
  const std::vector<gr::ScalePoint> curve = gr::coarseGrain(c.field, c.ladder, {1.0, 2.0});
  ASSERT_GT(curve.size(), 5u);
  for (const gr::ScalePoint& p : curve) {
    EXPECT_NEAR(p.moment[0], 0.005, 1e-12) << "W " << p.tiling.width;
    EXPECT_NEAR(p.moment[1], 0.005 * 0.005, 1e-14);
  }
}

namespace {

// Mixed image counters at the window's start, as in any real run: grains
// crossed the boundary before the window, some of them several times.
void scatterImages(grainlog::log::StateRecord& s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int32_t> image(-3, 3);
  for (size_t k = 0; k < s.sx.size(); ++k) {
    s.image_x[k] = image(rng);
    s.image_y[k] = image(rng);
  }
}

// Every grain moved by `shift` (reduced), crossing the boundary where it
// must: the image counters count the crossings on top of the start's.
void translateReduced(grainlog::log::StateRecord& s, Vec2 shift) {
  for (size_t k = 0; k < s.sx.size(); ++k) {
    const double x = s.sx[k] + shift[0], y = s.sy[k] + shift[1];
    s.image_x[k] += static_cast<int32_t>(std::floor(x));
    s.image_y[k] += static_cast<int32_t>(std::floor(y));
    s.sx[k] = x - std::floor(x);
    s.sy[k] = y - std::floor(y);
  }
}

size_t trianglesWithMixedImages(const std::vector<gr::MeshTriangle>& mesh, const grainlog::log::StateRecord& s) {
  size_t mixed = 0;
  for (const gr::MeshTriangle& t : mesh) {
    bool same = true;
    for (int v = 1; v < 3; ++v)
      same = same && s.image_x[t.grain[v]] == s.image_x[t.grain[0]] && s.image_y[t.grain[v]] == s.image_y[t.grain[0]];
    mixed += !same;
  }
  return mixed;
}

}  // namespace

TEST(StrainField, AffineFieldWithMixedImageCountersGivesEveryTriangleTheCellsGradient) {
  const Vec2 cell{30.0, 25.0};
  grainlog::log::StateRecord a = pointsState(randomReduced(700, 21), cell);
  scatterImages(a, 22);
  grainlog::log::StateRecord b = a;
  b.cell.h = {cell[0] * 1.002, cell[1] * 0.997};
  translateReduced(b, {0.013, -0.021});  // an affine field plus a drift through the boundary
  size_t crossed = 0;
  for (size_t k = 0; k < a.sx.size(); ++k) crossed += a.image_x[k] != b.image_x[k] || a.image_y[k] != b.image_y[k];
  ASSERT_GT(crossed, 20u) << "grains must cross the boundary during the window";
  StrainCase c = strainCase(a, b);
  ASSERT_GT(trianglesWithMixedImages(c.from->mesh(), a), c.from->mesh().size() / 2);
  const std::vector<gr::ElementStrain> e = gr::elementStrains(c.from->mesh(), c.from->view(), c.to->view());
  for (size_t k = 0; k < e.size(); ++k) {
    EXPECT_NEAR(e[k].gradient(0, 0), 0.002, 1e-12) << "triangle " << k;
    EXPECT_NEAR(e[k].gradient(1, 1), -0.003, 1e-12) << "triangle " << k;
    EXPECT_NEAR(e[k].gradient(0, 1), 0.0, 1e-12) << "triangle " << k;
    EXPECT_NEAR(e[k].gradient(1, 0), 0.0, 1e-12) << "triangle " << k;
  }
  for (const gr::ScalePoint& p : gr::coarseGrain(c.field, c.ladder, {1.0, 2.0})) {
    EXPECT_NEAR(p.moment[0], 0.005, 1e-12) << "W " << p.tiling.width;
    EXPECT_NEAR(p.moment[1], 0.005 * 0.005, 1e-14) << "W " << p.tiling.width;
  }
}

TEST(StrainField, AGrainThatStaysPutMovesOnlyWithTheCellWhateverItsImageCounter) {
  const Vec2 cell{12.0, 10.0};
  grainlog::log::StateRecord a = pointsState({{0.25, 0.6}, {0.7, 0.1}}, cell);
  a.image_x = {3, -5};
  a.image_y = {-2, 7};
  grainlog::log::StateRecord b = a;
  const gr::SnapshotView from(a), same_cell(b);
  for (uint32_t g = 0; g < 2; ++g)
    for (const std::array<int32_t, 2>& copy : {std::array<int32_t, 2>{0, 0}, std::array<int32_t, 2>{1, -1}}) {
      const Vec2 u = gr::copyDisplacement(from, same_cell, g, copy);
      EXPECT_EQ(u[0], 0.0) << "grain " << g << " copy " << copy[0];
      EXPECT_EQ(u[1], 0.0) << "grain " << g << " copy " << copy[0];
    }
  b.cell.h = {cell[0] * 1.01, cell[1] * 0.98};
  const gr::SnapshotView moved_cell(b);
  for (uint32_t g = 0; g < 2; ++g)
    for (const std::array<int32_t, 2>& copy : {std::array<int32_t, 2>{0, 0}, std::array<int32_t, 2>{-1, 2}}) {
      // The cell's affine motion at the copy's place, h_start (s + copy).
      const Vec2 u = gr::copyDisplacement(from, moved_cell, g, copy);
      EXPECT_NEAR(u[0], 0.01 * cell[0] * (a.sx[g] + copy[0]), 1e-12);
      EXPECT_NEAR(u[1], -0.02 * cell[1] * (a.sy[g] + copy[1]), 1e-12);
    }
  // A grain that crossed the boundary during the window moved by its step, not by a cell.
  b = a;
  b.sx[0] = 0.999;
  b.image_x[0] = a.image_x[0] - 1;  // from s = 0.25 leftwards through x = 0
  const Vec2 u = gr::copyDisplacement(from, gr::SnapshotView(b), 0, {0, 0});
  EXPECT_NEAR(u[0], (0.999 - 1.0 - 0.25) * cell[0], 1e-12);
  EXPECT_EQ(u[1], 0.0);
}

TEST(CoarseGraining, AFieldInOneBoxIsDilutedByTheBoxesMerged) {
  // Items of equal area on a fine grid; only those in one fine box carry a value.
  const Vec2 cell{16.0, 16.0};
  const int grid = 64;
  gr::ItemField f;
  f.cell = cell;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      f.location.push_back({(i + 0.5) * cell[0] / grid, (j + 0.5) * cell[1] / grid});
      f.area_end.push_back(cell[0] * cell[1] / (grid * grid));
      gr::Tensor2 v = gr::Tensor2::Zero();
      if (i < 4 && j < 4) v(0, 0) = f.area_end.back();  // the box [0, 1)^2 of the 16 x 16 tiling
      f.value_end.push_back(v);
    }
  for (int n : {16, 8, 4, 2, 1}) {
    const gr::BoxTiling t{n, n, cell[0] / n};
    const std::vector<double> x = gr::boxInvariants(f, t);
    const double merged = (16.0 / n) * (16.0 / n);
    EXPECT_NEAR(x[0], 1.0 / merged, 1e-12) << n;
    EXPECT_NEAR(sum(x), 1.0 / merged, 1e-12) << "the other boxes are empty of it";
    const std::vector<gr::ScalePoint> p = gr::coarseGrain(f, {t}, {1.0});
    EXPECT_NEAR(p[0].moment[0], 1.0 / (merged * n * n), 1e-12);
  }
}

TEST(CoarseGraining, TheScaleOfABoxIsItsAreaAtTheWindowsStart) {
  // Items whose areas grow by 21% over the window: box membership, and so
  // L_k, are those of the start.
  const Vec2 cell{8.0, 8.0};
  gr::ItemField f;
  f.cell = cell;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      f.location.push_back({i + 0.5, j + 0.5});
      f.area_start.push_back(1.0);
      f.area_end.push_back(1.21);
      f.value_start.push_back(gr::Tensor2::Identity());
      f.value_end.push_back(gr::Tensor2::Identity());
    }
  for (const gr::ScalePoint& p : gr::coarseGrain(f, gr::boxLadder(cell, 1.0, 2.0), {1.0}))
    EXPECT_NEAR(p.L, p.tiling.width, 1e-12) << "boxes of side W hold W^2 of start area";
}

TEST(CoarseGraining, NullModelPermutesValuesNotAreas) {
  const std::vector<uint32_t> p = gr::randomPermutation(1000, 42);
  std::vector<uint32_t> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  for (uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  EXPECT_EQ(p, gr::randomPermutation(1000, 42));
  EXPECT_NE(p, gr::randomPermutation(1000, 43));
  size_t fixed = 0;
  for (uint32_t k = 0; k < p.size(); ++k) fixed += p[k] == k;
  EXPECT_LT(fixed, 10u);
}

TEST(CoarseGraining, LadderRunsFromTheSmallestBoxToTheWholeCell) {
  const std::vector<gr::BoxTiling> ladder = gr::boxLadder({50.0, 48.0}, 1.0, std::sqrt(2.0));
  EXPECT_EQ(ladder.front().nx, 50);
  EXPECT_EQ(ladder.back().nx, 1);
  EXPECT_EQ(ladder.back().ny, 1);
  for (size_t k = 1; k < ladder.size(); ++k) {
    EXPECT_LT(ladder[k].nx, ladder[k - 1].nx);
    EXPECT_NEAR(ladder[k].width / (48.0 / ladder[k].ny), 1.0, 0.5) << "boxes about square";
  }
}

TEST(StressField, WholeCellReproducesTheEnginesContactStress) {
  // A gas squeezed at a fixed rate into a jammed, stressed packing.
  grainlog::PeriodicCell cell = grainlog::scene::strainControlledCell(1, 1, -1.0, -1.0);
  grainlog::Grains grains = grainlog::scene::randomGas(300, 0.5, 0.0, 11, cell);
  // Friction on, so that tangential forces enter eq. (1) too.
  grainlog::Simulation sim(std::move(grains), cell, grainlog::ContactLaw(1000.0, 1000.0, 0.5, 0.5),
                           grainlog::scene::settingsWith(3e-4));
  for (int k = 0; k < 900; ++k) {  // from phi = 0.5 to a stressed packing near 0.85
    const grainlog::StepStatus status = sim.step();
    ASSERT_TRUE(status.ok()) << status.message;
  }
  grainlog::PhaseReference reference;
  reference.phase = grainlog::RunPhase::kBiaxial;
  gr::SnapshotAnalysis snapshot(grainlog::captureState(sim, reference), 2);
  ASSERT_GT(snapshot.view().contacts().size(), 300u);
  const std::vector<double>& area = snapshot.voronoi().area;
  const double cell_area = snapshot.view().cellSize()[0] * snapshot.view().cellSize()[1];
  EXPECT_NEAR(sum(area), cell_area, 1e-9 * cell_area);
  gr::Tensor2 total = gr::Tensor2::Zero();
  for (const gr::Tensor2& m : snapshot.stressMoments()) total += m;
  total /= sum(area);
  const grainlog::StressTensor expected = sim.pairSums().force_branch.scaled(1.0 / cell_area);
  const double scale = std::fabs(expected.xx) + std::fabs(expected.yy);
  ASSERT_GT(scale, 0.0);
  EXPECT_NEAR(total(0, 0), expected.xx, 1e-9 * scale);
  EXPECT_NEAR(total(1, 1), expected.yy, 1e-9 * scale);
  EXPECT_NEAR(0.5 * (total(0, 1) + total(1, 0)), expected.xy, 1e-9 * scale);
}

TEST(Crossover, FindsTheKinkOfADecayMeetingAPlateau) {
  std::vector<double> L, x;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (double l = 1.0; l <= 60.0; l *= 1.25) {
    L.push_back(l);
    x.push_back(std::pow(std::min(l, 6.0), -0.8) * std::exp(noise(rng)));
  }
  const gr::Crossover c = gr::fitCrossover(L, x);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.l_star, 6.0, 1.0);
  EXPECT_GT(c.l_star_err, 0.0);
  EXPECT_LT(std::fabs(c.l_star - 6.0), 3 * c.l_star_err + 0.3);
  EXPECT_NEAR(c.decay_exponent, 0.8, 0.1);
  const gr::Crossover flat = gr::fitCrossover(L, std::vector<double>(L.size(), 2.0));
  EXPECT_EQ(flat.bound, gr::CrossoverBound::kUpper) << "no decay: at most the second rung";
  EXPECT_FALSE(gr::fitCrossover({1, 2, 3}, {3, 2, 1}).valid);
}

TEST(Crossover, ACurveThatReachesAnEndOfItsRangeGivesABoundNotAValue) {
  std::vector<double> L;
  for (double l = 1.0; l <= 60.0; l *= 1.25) L.push_back(l);
  const auto curve = [&](double kink) {
    std::vector<double> x;
    for (double l : L) x.push_back(std::pow(std::min(l, kink), -0.8));
    return x;
  };
  const gr::Crossover inside = gr::fitCrossover(L, curve(6.0));
  EXPECT_EQ(inside.bound, gr::CrossoverBound::kValue);
  EXPECT_STREQ(gr::boundName(inside.bound), "value");

  const gr::Crossover to_the_cell = gr::fitCrossover(L, curve(1e3));  // still decaying at the last rung
  EXPECT_EQ(to_the_cell.bound, gr::CrossoverBound::kLower);
  EXPECT_STREQ(gr::boundName(to_the_cell.bound), "lower");
  EXPECT_DOUBLE_EQ(to_the_cell.l_star, L[L.size() - 2]) << "at least the last rung below the whole cell";
  EXPECT_EQ(to_the_cell.l_star_err, 0.0);

  const gr::Crossover flat = gr::fitCrossover(L, std::vector<double>(L.size(), 2.0));
  EXPECT_EQ(flat.bound, gr::CrossoverBound::kUpper);
  EXPECT_STREQ(gr::boundName(flat.bound), "upper");
  EXPECT_DOUBLE_EQ(flat.l_star, L[1]) << "at most the second rung";
}

TEST(CriticalPoint, IsWhereTheInertialNumberLeavesTheQuasiStaticRangeForGood) {
  std::vector<grainlog::MacroRow> macro;
  const double I[] = {1e-3, 2e-5, 3e-5, 2e-4, 4e-5, 5e-5, 3e-4, 2e-3, 5e-3, 1e-2};
  for (int k = 0; k < 10; ++k) {
    grainlog::MacroRow m;
    m.phase = k == 0 ? grainlog::RunPhase::kPrepare : grainlog::RunPhase::kBiaxial;
    m.step = k;
    m.tau = 0.2 * k;
    m.inertial_number = I[k];
    macro.push_back(m);
  }
  EXPECT_DOUBLE_EQ(gr::detectCriticalTau(macro), 0.2 * 6) << "the spike at 3 is not the critical point";
  for (auto& m : macro) m.inertial_number = 1e-5;
  EXPECT_THROW(gr::detectCriticalTau(macro), std::runtime_error);
  for (auto& m : macro) m.inertial_number = 1e-2;
  EXPECT_THROW(gr::detectCriticalTau(macro), std::runtime_error);
}
