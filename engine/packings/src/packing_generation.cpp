#include "grainlog/engine/packings/packing_generation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "spatial_order.h"
#include "grainlog/engine/physics/random.h"
#include "grainlog/vocabulary/input_error.h"

namespace grainlog {

std::vector<double> polydisperseRadii(int64_t count, double size_ratio, uint64_t seed) {
  Random random(seed);
  const double r_max = 0.5, r_min = 0.5 / size_ratio;
  std::vector<double> radii(static_cast<size_t>(count));
  for (double& r : radii) {
    const double area_fraction = random.uniform();  // area uniform between pi r_min^2 and pi r_max^2
    r = std::sqrt(r_min * r_min + area_fraction * (r_max * r_max - r_min * r_min));
  }
  return radii;
}

void giveRandomVelocities(Grains& grains, double speed, double spin_speed, uint64_t seed) {
  constexpr double kUnitRms = 1.7320508;  // uniform in [-sqrt 3, sqrt 3] has rms 1
  GrainState& s = grains.state;
  const std::vector<double>& mass = grains.props.mass;
  Random random(seed);
  double px = 0, py = 0, m = 0;
  for (size_t k = 0; k < grains.size(); ++k) {
    s.ux[k] = speed * random.uniform(-kUnitRms, kUnitRms);
    s.uy[k] = speed * random.uniform(-kUnitRms, kUnitRms);
    if (spin_speed > 0.0) s.spin[k] = spin_speed * random.uniform(-1.0, 1.0);
    px += mass[k] * s.ux[k];
    py += mass[k] * s.uy[k];
    m += mass[k];
  }
  for (size_t k = 0; k < grains.size(); ++k) {
    s.ux[k] -= px / m;
    s.uy[k] -= py / m;
  }
}

namespace {

// A coarse grid of already placed grains, for overlap checks in O(1).
class PlacementGrid {
 public:
  PlacementGrid(double side, double cell_size) : side_(side) {
    n_ = static_cast<int>(side / cell_size);
    if (n_ < 3) n_ = 1;  // too small for a 3x3 stencil: one bucket holds everything
    buckets_.resize(static_cast<size_t>(n_) * n_);
  }
  bool overlapsAny(const Grains& g, double x, double y, double r) const {
    const int bx = bucket(x), by = bucket(y);
    const int reach = n_ >= 3 ? 1 : 0;
    for (int oy = -reach; oy <= reach; ++oy)
      for (int ox = -reach; ox <= reach; ++ox) {
        const auto& list = buckets_[index((bx + ox + n_) % n_, (by + oy + n_) % n_)];
        for (uint32_t k : list) {
          double dx = g.state.sx[k] * side_ - x, dy = g.state.sy[k] * side_ - y;
          dx -= side_ * std::rint(dx / side_);
          dy -= side_ * std::rint(dy / side_);
          const double d = r + g.props.radius[k];
          if (dx * dx + dy * dy < d * d) return true;
        }
      }
    return false;
  }
  void insert(uint32_t k, double x, double y) { buckets_[index(bucket(x), bucket(y))].push_back(k); }

 private:
  int bucket(double x) const { return std::min(n_ - 1, static_cast<int>(x / side_ * n_)); }
  size_t index(int bx, int by) const { return static_cast<size_t>(bx) + static_cast<size_t>(n_) * by; }
  double side_;
  int n_;
  std::vector<std::vector<uint32_t>> buckets_;
};

}  // namespace

PeriodicCell placeRandomGas(Grains& grains, double phi, uint64_t seed) {
  const double side = std::sqrt(grains.solidArea() / phi);
  PeriodicCell cell;
  cell.h = {side, side};
  Random random(seed ^ 0x9e3779b97f4a7c15ull);  // a stream apart from the size draw
  PlacementGrid grid(side, 2.0 * grains.maxRadius());
  constexpr int kAttemptsPerGrain = 100000;
  // Largest first: small grains fit in the gaps the large ones leave, which
  // lets random addition reach denser gases. Ids keep their random sizes.
  std::vector<uint32_t> order(grains.size());
  for (uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return grains.props.radius[a] > grains.props.radius[b]; });
  for (uint32_t k : order) {
    const double r = grains.props.radius[k];
    bool placed = false;
    for (int attempt = 0; attempt < kAttemptsPerGrain && !placed; ++attempt) {
      const double x = random.uniform() * side, y = random.uniform() * side;
      if (grid.overlapsAny(grains, x, y, r)) continue;
      grains.state.sx[k] = x / side;
      grains.state.sy[k] = y / side;
      grid.insert(k, x, y);
      placed = true;
    }
    if (!placed) {
      std::ostringstream why;
      why << "random placement found no free spot for grain " << k << " of " << grains.size()
          << "; lower it (random placement jams near 0.55)";
      throw InputError(invalidValue("prepare.phi_initial", formatNumber(phi), why.str()));
    }
  }
  relabelAlongStrips(grains);
  return cell;
}

void relabelAlongStrips(Grains& grains) {
  // Strips about two mean diameters high in the jammed packing the gas is
  // compressed to (phi near 0.84): low enough that a grain's contacts lie in
  // its own strip or the next (small id deltas, a short reach of the
  // contact loop), high enough that the compression's rearrangements
  // leave most grains in their strip.
  constexpr double kJammedFraction = 0.84, kStripDiameters = 2.0;
  double mean_diameter = 0.0;
  for (double r : grains.props.radius) mean_diameter += 2.0 * r;
  mean_diameter /= static_cast<double>(grains.size());
  const double jammed_side = std::sqrt(grains.solidArea() / kJammedFraction);
  const int strips = static_cast<int>(jammed_side / (kStripDiameters * mean_diameter));  // stripOrder takes at least 1
  const std::vector<uint32_t> order = stripOrder(grains.state.sx, grains.state.sy, strips);
  std::vector<double> radius(order.size()), mass(order.size()), sx(order.size()), sy(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    radius[k] = grains.props.radius[order[k]];
    mass[k] = grains.props.mass[order[k]];
    sx[k] = grains.state.sx[order[k]];
    sy[k] = grains.state.sy[order[k]];
  }
  Grains relabelled(radius, mass);
  relabelled.state.sx = std::move(sx);
  relabelled.state.sy = std::move(sy);
  grains = std::move(relabelled);
}

}  // namespace grainlog
