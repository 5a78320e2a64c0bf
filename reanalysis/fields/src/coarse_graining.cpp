#include "grainlog/reanalysis/fields/coarse_graining.h"

#include "grainlog/reanalysis/common/text_values.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace grainlog::reanalysis {

namespace {

struct BoxSums {
  std::vector<double> area_start, area_end;
  std::vector<Tensor2> value_start, value_end;
  explicit BoxSums(size_t boxes)
      : area_start(boxes, 0.0),
        area_end(boxes, 0.0),
        value_start(boxes, Tensor2::Zero()),
        value_end(boxes, Tensor2::Zero()) {}
};

int boxIndex(double coordinate, double side, int count) {
  double s = coordinate / side;
  s -= std::floor(s);  // wrapped into the cell
  return std::min(count - 1, static_cast<int>(s * count));
}

BoxSums sumOverBoxes(const ItemField& field, const BoxTiling& tiling, const std::vector<uint32_t>* permutation) {
  BoxSums sums(static_cast<size_t>(tiling.nx) * tiling.ny);
  const bool has_start = !field.value_start.empty();
  for (size_t i = 0; i < field.size(); ++i) {
    const size_t box = static_cast<size_t>(boxIndex(field.location[i][1], field.cell[1], tiling.ny)) * tiling.nx +
                       boxIndex(field.location[i][0], field.cell[0], tiling.nx);
    const size_t source = permutation ? (*permutation)[i] : i;
    sums.area_end[box] += field.area_end[i];
    sums.value_end[box] += field.value_end[source];
    if (has_start) {
      sums.area_start[box] += field.area_start[i];
      sums.value_start[box] += field.value_start[source];
    }
  }
  return sums;
}

bool occupied(const BoxSums& s, size_t box) {
  return s.area_end[box] > 0.0;
}

// L_k^2: the box's area where its membership is fixed, at the window's start
// (a field with no start term has its areas there already).
double scaleArea(const ItemField& field, const BoxSums& s, size_t box) {
  return field.area_start.empty() ? s.area_end[box] : s.area_start[box];
}

Tensor2 boxTensor(const ItemField& field, const BoxSums& s, size_t box) {
  Tensor2 x = s.value_end[box] / s.area_end[box];
  if (!field.value_start.empty() && s.area_start[box] > 0.0) x -= s.value_start[box] / s.area_start[box];
  return x / field.duration;
}

}  // namespace

std::vector<BoxTiling> boxLadder(Vec2 cell, double smallest, double ratio) {
  if (!(smallest > 0.0) || !(ratio > 1.0))
    throw std::invalid_argument("box ladder: smallest box " + showNumber(smallest) + " and ratio " + showNumber(ratio) +
                                " (need > 0 and > 1)");
  const double widest_count = std::floor(cell[0] / smallest);
  if (!(widest_count < 1e5))
    throw std::invalid_argument("box ladder: " + showNumber(widest_count) + " boxes across the cell (smallest box " +
                                showNumber(smallest) + ")");
  const int most = std::max(1, static_cast<int>(widest_count));
  std::vector<BoxTiling> ladder;
  for (double n = most;; n /= ratio) {
    const int nx = std::max(1, static_cast<int>(std::lround(n)));
    if (!ladder.empty() && ladder.back().nx == nx) {
      if (nx == 1) break;
      continue;
    }
    BoxTiling t;
    t.nx = nx;
    t.width = cell[0] / nx;
    t.ny = std::max(1, static_cast<int>(std::lround(cell[1] / t.width)));
    if (nx == 1) t.ny = 1;  // the last rung: the whole cell as one box
    ladder.push_back(t);
    if (nx == 1) break;
  }
  return ladder;
}

std::vector<ScalePoint> coarseGrain(const ItemField& field, const std::vector<BoxTiling>& ladder,
                                    const std::vector<double>& q, const std::vector<uint32_t>* permutation) {
  std::vector<ScalePoint> curve;
  for (const BoxTiling& tiling : ladder) {
    const BoxSums sums = sumOverBoxes(field, tiling, permutation);
    ScalePoint p;
    p.tiling = tiling;
    p.moment.assign(q.size(), 0.0);
    for (size_t box = 0; box < sums.area_end.size(); ++box) {
      if (!occupied(sums, box)) continue;
      ++p.boxes;
      p.L += std::sqrt(scaleArea(field, sums, box));
      const double x = shearInvariant(boxTensor(field, sums, box));
      for (size_t k = 0; k < q.size(); ++k) p.moment[k] += std::pow(x, q[k]);
    }
    if (p.boxes > 0) {
      p.L /= static_cast<double>(p.boxes);
      for (double& m : p.moment) m /= static_cast<double>(p.boxes);
    }
    curve.push_back(p);
  }
  return curve;
}

std::vector<double> boxInvariants(const ItemField& field, const BoxTiling& tiling,
                                  const std::vector<uint32_t>* permutation) {
  const BoxSums sums = sumOverBoxes(field, tiling, permutation);
  std::vector<double> x(sums.area_end.size(), std::numeric_limits<double>::quiet_NaN());
  for (size_t box = 0; box < x.size(); ++box)
    if (occupied(sums, box)) x[box] = shearInvariant(boxTensor(field, sums, box));
  return x;
}

ItemField withoutCellMean(ItemField field) {
  const auto remove = [](std::vector<Tensor2>& value, const std::vector<double>& area) {
    if (value.empty()) return;
    Tensor2 total = Tensor2::Zero();
    double total_area = 0.0;
    for (size_t i = 0; i < value.size(); ++i) {
      total += value[i];
      total_area += area[i];
    }
    const Tensor2 mean = total / total_area;
    for (size_t i = 0; i < value.size(); ++i) value[i] -= area[i] * mean;
  };
  remove(field.value_end, field.area_end);
  remove(field.value_start, field.area_start);
  return field;
}

std::vector<uint32_t> randomPermutation(size_t n, uint64_t seed) {
  std::vector<uint32_t> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = static_cast<uint32_t>(i);
  std::mt19937_64 rng(seed);
  for (size_t i = n; i > 1; --i) {
    // Uniform in [0, i) by rejection: the standard library's distributions
    // are implementation-defined, this is the same on every platform.
    const uint64_t limit = std::numeric_limits<uint64_t>::max() - std::numeric_limits<uint64_t>::max() % i;
    uint64_t r;
    do r = rng();
    while (r >= limit);
    std::swap(p[i - 1], p[r % i]);
  }
  return p;
}

}  // namespace grainlog::reanalysis
