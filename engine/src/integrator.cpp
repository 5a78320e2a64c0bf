#include "grainlog/engine/integrator.h"

#include "grainlog/engine/parallel.h"

namespace grainlog {
namespace {

inline void kickOne(GrainState& s, const GrainProperties& p, size_t k, double dt_half) {
  s.ux[k] += dt_half * s.fx[k] * p.inv_mass[k];
  s.uy[k] += dt_half * s.fy[k] * p.inv_mass[k];
  s.spin[k] += dt_half * s.torque[k] * p.inv_inertia[k];
}

inline void addKinetic(KineticSums& sums, const GrainState& s, const GrainProperties& p, size_t k) {
  const double m = p.mass[k], ux = s.ux[k], uy = s.uy[k], w = s.spin[k];
  sums.momentum_flux.xx += m * ux * ux;
  sums.momentum_flux.yy += m * uy * uy;
  sums.momentum_flux.xy += m * ux * uy;
  sums.energy += 0.5 * (m * (ux * ux + uy * uy) + w * w / p.inv_inertia[k]);
}

// Keeps s in [0, 1); s + image is continuous.
inline void wrap(double& s, int32_t& image) {
  if (s >= 1.0) {
    s -= 1.0;
    ++image;
  } else if (s < 0.0) {
    s += 1.0;
    --image;
    if (s >= 1.0) {  // s was a tiny negative number and rounded to 1
      s = 0.0;
      ++image;
    }
  }
}

}  // namespace

void kickGrains(Grains& grains, double dt_half, int threads) {
  parallelFor(grains.size(), threads, [&](size_t k) { kickOne(grains.state, grains.props, k, dt_half); });
}

KineticSums kickGrainsAndMeasure(Grains& grains, double dt_half, int threads) {
  return chunkedReduce<KineticSums>(grains.size(), threads, [&](size_t begin, size_t end) {
    KineticSums sums;
    for (size_t k = begin; k < end; ++k) {
      kickOne(grains.state, grains.props, k, dt_half);
      addKinetic(sums, grains.state, grains.props, k);
    }
    return sums;
  });
}

KineticSums measureKinetic(const Grains& grains, int threads) {
  return chunkedReduce<KineticSums>(grains.size(), threads, [&](size_t begin, size_t end) {
    KineticSums sums;
    for (size_t k = begin; k < end; ++k) addKinetic(sums, grains.state, grains.props, k);
    return sums;
  });
}

void driftGrains(Grains& grains, const CellStepKinematics& cell, double dt, int threads) {
  GrainState& s = grains.state;
  const double scale_x = dt / cell.h_mid[0], scale_y = dt / cell.h_mid[1];
  parallelFor(grains.size(), threads, [&](size_t k) {
    s.sx[k] += scale_x * s.ux[k];
    s.sy[k] += scale_y * s.uy[k];
    wrap(s.sx[k], s.image_x[k]);
    wrap(s.sy[k], s.image_y[k]);
  });
}

}  // namespace grainlog
