#include "grainlog/engine/physics/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace grainlog {
namespace {

// Nearest-image reduced separation along one axis.
inline double nearestImage(double ds) {
  return ds - std::rint(ds);
}

inline bool withinReach(const Grains& g, const PeriodicCell& cell, size_t a, size_t b, double skin) {
  const double lx = cell.h[0] * nearestImage(g.state.sx[b] - g.state.sx[a]);
  const double ly = cell.h[1] * nearestImage(g.state.sy[b] - g.state.sy[a]);
  const double reach = g.props.radius[a] + g.props.radius[b] + skin;
  return lx * lx + ly * ly < reach * reach;
}

struct Bins {
  int nx = 0, ny = 0;
  std::vector<uint32_t> start;   // nx * ny + 1
  std::vector<uint32_t> grains;  // grain indices, ascending within a bin

  int binOf(double s, int n) const {
    const int b = static_cast<int>(s * n);
    return b < 0 ? 0 : (b >= n ? n - 1 : b);
  }
};

Bins binGrains(const Grains& g, int nx, int ny) {
  Bins bins;
  bins.nx = nx;
  bins.ny = ny;
  const size_t n = g.size();
  std::vector<uint32_t> bin_of(n);
  bins.start.assign(static_cast<size_t>(nx) * ny + 1, 0);
  for (size_t k = 0; k < n; ++k) {
    bin_of[k] = bins.binOf(g.state.sx[k], nx) + nx * bins.binOf(g.state.sy[k], ny);
    ++bins.start[bin_of[k] + 1];
  }
  for (size_t b = 0; b + 1 < bins.start.size(); ++b) bins.start[b + 1] += bins.start[b];
  bins.grains.resize(n);
  std::vector<uint32_t> cursor(bins.start.begin(), bins.start.end() - 1);
  for (size_t k = 0; k < n; ++k) bins.grains[cursor[bin_of[k]]++] = static_cast<uint32_t>(k);
  return bins;
}

}  // namespace

std::string NeighborList::checkCellSize(const Grains& grains, const PeriodicCell& cell) const {
  const double reach = 2.0 * grains.maxRadius() + skin_;
  for (int a = 0; a < 2; ++a) {
    if (!(cell.h[a] > 2.0 * reach)) {
      std::ostringstream msg;
      msg << "the periodic cell is too small: h_" << (a == 0 ? 'x' : 'y') << " = " << cell.h[a]
          << " must exceed twice the interaction reach 2*(Dmax + skin) = " << 2.0 * reach
          << " (use more grains or a more dilute start)";
      return msg.str();
    }
  }
  return {};
}

bool NeighborList::needsRebuild(const Grains& g, const PeriodicCell& cell) const {
  if (builds_ == 0 || sx_build_.size() != g.size()) return true;
  double max_d2 = 0.0;
  for (size_t k = 0; k < g.size(); ++k) max_d2 = std::max(max_d2, displacementSquared(g, cell, k));
  return needsRebuild(max_d2, cell);
}

bool NeighborList::needsRebuild(double max_d2, const PeriodicCell& cell) const {
  if (builds_ == 0) return true;
  const double shrink = std::min({1.0, cell.h[0] / h_build_[0], cell.h[1] / h_build_[1]});
  const double reach = 2.0 * max_radius_ + skin_;
  // Closest approach of an unlisted pair: shrink * (R_i + R_j + skin) - 2 d_max > R_i + R_j.
  return 2.0 * std::sqrt(max_d2) + (1.0 - shrink) * reach >= skin_;
}

void NeighborList::build(const Grains& g, const PeriodicCell& cell, ContactStore& contacts) {
  const size_t n = g.size();
  const double bin_size = 2.0 * g.maxRadius() + skin_;
  const int nx = static_cast<int>(cell.h[0] / bin_size);
  const int ny = static_cast<int>(cell.h[1] / bin_size);
  std::vector<uint64_t> keys;
  std::vector<uint32_t> pi, pj;
  keys.reserve(4 * n);
  pi.reserve(4 * n);
  pj.reserve(4 * n);
  auto add = [&](uint32_t a, uint32_t b) {
    keys.push_back(contactKey(g.props.id[a], g.props.id[b]));
    pi.push_back(a);
    pj.push_back(b);
  };

  if (nx < 3 || ny < 3) {
    // Too few bins for a 3x3 stencil of distinct bins: all pairs.
    for (uint32_t a = 0; a < n; ++a)
      for (uint32_t b = a + 1; b < n; ++b)
        if (withinReach(g, cell, a, b, skin_)) add(a, b);
  } else {
    const Bins bins = binGrains(g, nx, ny);
    std::vector<uint32_t> found;
    for (uint32_t a = 0; a < n; ++a) {
      found.clear();
      const int bx = bins.binOf(g.state.sx[a], nx);
      const int by = bins.binOf(g.state.sy[a], ny);
      for (int oy = -1; oy <= 1; ++oy) {
        const int cy = (by + oy + ny) % ny;
        for (int ox = -1; ox <= 1; ++ox) {
          const int cx = (bx + ox + nx) % nx;
          const size_t bin = static_cast<size_t>(cx) + static_cast<size_t>(nx) * cy;
          for (uint32_t s = bins.start[bin]; s < bins.start[bin + 1]; ++s) {
            const uint32_t b = bins.grains[s];
            if (b > a && withinReach(g, cell, a, b, skin_)) found.push_back(b);
          }
        }
      }
      std::sort(found.begin(), found.end());
      for (uint32_t b : found) add(a, b);
    }
  }

  // Keys come out sorted when storage order is id order; sort otherwise.
  if (!std::is_sorted(keys.begin(), keys.end())) {
    std::vector<size_t> order(keys.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return keys[x] < keys[y]; });
    std::vector<uint64_t> k2(keys.size());
    std::vector<uint32_t> i2(keys.size()), j2(keys.size());
    for (size_t k = 0; k < order.size(); ++k) {
      k2[k] = keys[order[k]];
      i2[k] = pi[order[k]];
      j2[k] = pj[order[k]];
    }
    keys.swap(k2);
    pi.swap(i2);
    pj.swap(j2);
  }
  contacts.replacePairs(keys, pi, pj, n);
  recordReference(g, cell);
  ++builds_;
}

void NeighborList::recordReference(const Grains& g, const PeriodicCell& cell) {
  sx_build_ = g.state.sx;
  sy_build_ = g.state.sy;
  h_build_ = cell.h;
  max_radius_ = g.maxRadius();
}

std::vector<uint64_t> bruteForcePairKeys(const Grains& g, const PeriodicCell& cell, double skin) {
  std::vector<uint64_t> keys;
  for (size_t a = 0; a < g.size(); ++a)
    for (size_t b = a + 1; b < g.size(); ++b)
      if (withinReach(g, cell, a, b, skin)) keys.push_back(contactKey(g.props.id[a], g.props.id[b]));
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace grainlog
