#include "grainlog/engine/physics/integrator.h"

namespace grainlog {
namespace {

void addKinetic(KineticSums& sums, const GrainState& s, const GrainProperties& p, size_t k) {
  const double m = p.mass[k], ux = s.ux[k], uy = s.uy[k], w = s.spin[k];
  sums.momentum_flux.xx += m * ux * ux;
  sums.momentum_flux.yy += m * uy * uy;
  sums.momentum_flux.xy += m * ux * uy;
  sums.energy += 0.5 * (m * (ux * ux + uy * uy) + w * w / p.inv_inertia[k]);
}

template <bool kSpins>
KineticSums kickAndMeasure(Grains& grains, double dt_half, ParallelPass& pass) {
  return pass.reduce<KineticSums>(grains.size(), [&](size_t begin, size_t end) {
    KineticSums sums;
    for (size_t k = begin; k < end; ++k) {
      grain_update::kick<kSpins>(grains.state, grains.props, k, dt_half);
      addKinetic(sums, grains.state, grains.props, k);
    }
    return sums;
  });
}

}  // namespace

KineticSums kickGrainsAndMeasure(Grains& grains, double dt_half, ParallelPass& pass, bool spins) {
  return spins ? kickAndMeasure<true>(grains, dt_half, pass) : kickAndMeasure<false>(grains, dt_half, pass);
}

KineticSums measureKinetic(const Grains& grains, ParallelPass& pass) {
  return pass.reduce<KineticSums>(grains.size(), [&](size_t begin, size_t end) {
    KineticSums sums;
    for (size_t k = begin; k < end; ++k) addKinetic(sums, grains.state, grains.props, k);
    return sums;
  });
}

}  // namespace grainlog
