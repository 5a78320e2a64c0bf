#include "builders.h"

#include <cmath>

#include "grainlog/engine/packings/packing_generation.h"

namespace grainlog::scene {

PeriodicCell strainControlledCell(double hx, double hy, double rate_x, double rate_y) {
  PeriodicCell cell;
  cell.h = {hx, hy};
  cell.axis[0].control = AxisControl::kStrainRate;
  cell.axis[1].control = AxisControl::kStrainRate;
  cell.axis[0].strain_rate = rate_x;
  cell.axis[1].strain_rate = rate_y;
  cell.hdot = {rate_x * hx, rate_y * hy};
  return cell;
}

Grains grainsAt(const std::vector<double>& radii, const std::vector<std::array<double, 2>>& positions,
                const PeriodicCell& cell) {
  Grains g(radii, 1.0);
  for (size_t k = 0; k < radii.size(); ++k) {
    const double sx = positions[k][0] / cell.h[0], sy = positions[k][1] / cell.h[1];
    g.state.image_x[k] = static_cast<int32_t>(std::floor(sx));
    g.state.image_y[k] = static_cast<int32_t>(std::floor(sy));
    g.state.sx[k] = sx - std::floor(sx);
    g.state.sy[k] = sy - std::floor(sy);
  }
  return g;
}

void setVelocity(Grains& grains, size_t k, double ux, double uy, double spin) {
  grains.state.ux[k] = ux;
  grains.state.uy[k] = uy;
  grains.state.spin[k] = spin;
}

std::array<double, 2> unwrappedPosition(const Grains& g, const PeriodicCell& cell, size_t k) {
  return {cell.h[0] * (g.state.sx[k] + g.state.image_x[k]), cell.h[1] * (g.state.sy[k] + g.state.image_y[k])};
}

SimulationSettings settingsWith(double dt, int threads, double skin) {
  SimulationSettings s;
  s.dt = dt;
  s.threads = threads;
  s.skin = skin;
  s.max_overlap_ratio = 1.0;
  return s;
}

Grains randomGas(size_t n, double phi, double speed, uint64_t seed, PeriodicCell& cell) {
  Grains g(polydisperseRadii(static_cast<int64_t>(n), 3.0, seed), 1.0);
  const PeriodicCell placed = placeRandomGas(g, phi, seed);
  cell.h = placed.h;
  giveRandomVelocities(g, speed, speed, seed + 17);
  return g;
}


}  // namespace grainlog::scene
