#include "grainlog/engine/physics/integrator.h"

#include <experimental/simd>

namespace grainlog {
namespace {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;
constexpr size_t kWidth = Lanes::size();

Lanes load(const double* from) {
  return Lanes(from, stdx::element_aligned);
}
void store(const Lanes& v, double* to) {
  v.copy_to(to, stdx::element_aligned);
}

// The velocities and spins of a block of grains after their kick.
struct KickedLanes {
  Lanes ux, uy, spin;
};

// grain_update::kick of grains [k, k + kWidth), lane by lane.
template <bool kSpins>
[[gnu::always_inline]] inline KickedLanes kickBlock(GrainState& s, const GrainProperties& p, size_t k, double dt_half) {
  const Lanes ux = load(&s.ux[k]) + dt_half * load(&s.fx[k]) * load(&p.inv_mass[k]);
  const Lanes uy = load(&s.uy[k]) + dt_half * load(&s.fy[k]) * load(&p.inv_mass[k]);
  store(ux, &s.ux[k]);
  store(uy, &s.uy[k]);
  Lanes spin = load(&s.spin[k]);
  if constexpr (kSpins) {
    spin += dt_half * load(&s.torque[k]) * load(&p.inv_inertia[k]);
    store(spin, &s.spin[k]);
  }
  return {ux, uy, spin};
}

// grain_update::kick and drift of grains [k, k + kWidth), lane by lane.
template <bool kSpins>
void kickAndDriftBlock(GrainState& s, const GrainProperties& p, size_t k, double dt_half, double scale_x,
                       double scale_y) {
  const KickedLanes u = kickBlock<kSpins>(s, p, k, dt_half);
  const Lanes sx = load(&s.sx[k]) + scale_x * u.ux, sy = load(&s.sy[k]) + scale_y * u.uy;
  store(sx, &s.sx[k]);
  store(sy, &s.sy[k]);
  // A grain leaves the cell a few times per thousand steps: wrapping, with
  // its image counters, is left to grain_update::wrap.
  if (stdx::any_of(sx >= 1.0 || sx < 0.0 || sy >= 1.0 || sy < 0.0)) {
    for (size_t lane = k; lane < k + kWidth; ++lane) {
      grain_update::wrap(s.sx[lane], s.image_x[lane]);
      grain_update::wrap(s.sy[lane], s.image_y[lane]);
    }
  }
}

// BuildPositions::displacementSquared of grains [k, k + kWidth) (k + kWidth <= built.count).
Lanes displacementsSquared(const GrainState& s, const BuildPositions& built, size_t k) {
  Lanes dsx = load(&s.sx[k]) - load(built.sx + k), dsy = load(&s.sy[k]) - load(built.sy + k);
  dsx -= stdx::rint(dsx);
  dsy -= stdx::rint(dsy);
  const Lanes dx = built.h[0] * dsx, dy = built.h[1] * dsy;
  return dx * dx + dy * dy;
}

template <bool kSpins>
double kickDriftAndMeasureRange(Grains& grains, double dt_half, double scale_x, double scale_y,
                                const BuildPositions& built, size_t begin, size_t end) {
  GrainState& s = grains.state;
  Lanes largest_lanes = 0.0;
  double largest = 0.0;
  size_t k = begin;
  for (; k + kWidth <= end; k += kWidth) {
    kickAndDriftBlock<kSpins>(s, grains.props, k, dt_half, scale_x, scale_y);
    if (k + kWidth <= built.count) {
      const Lanes d2 = displacementsSquared(s, built, k);
      where(largest_lanes < d2, largest_lanes) = d2;  // std::max, lane by lane: exact, in any order
    } else {
      for (size_t g = k; g < k + kWidth; ++g) largest = std::max(largest, built.displacementSquared(s, g));
    }
  }
  for (size_t lane = 0; lane < kWidth; ++lane) largest = std::max(largest, static_cast<double>(largest_lanes[lane]));
  for (; k < end; ++k) {
    grain_update::kick<kSpins>(s, grains.props, k, dt_half);
    grain_update::drift(s, k, scale_x, scale_y);
    largest = std::max(largest, built.displacementSquared(s, k));
  }
  return largest;
}

void addKinetic(KineticSums& sums, const GrainState& s, const GrainProperties& p, size_t k) {
  const double m = p.mass[k], ux = s.ux[k], uy = s.uy[k], w = s.spin[k];
  sums.momentum_flux.xx += m * ux * ux;
  sums.momentum_flux.yy += m * uy * uy;
  sums.momentum_flux.xy += m * ux * uy;
  sums.energy += 0.5 * (m * (ux * ux + uy * uy) + w * w / p.inv_inertia[k]);
}

// grain_update::kick of grains [k, k + kWidth) and each one's terms of
// addKinetic, lane by lane; the terms are summed in grain order after.
template <bool kSpins>
void kickBlockAndAddKinetic(GrainState& s, const GrainProperties& p, size_t k, double dt_half, KineticSums& sums) {
  const auto [ux, uy, w] = kickBlock<kSpins>(s, p, k, dt_half);
  const Lanes m = load(&p.mass[k]);
  const Lanes xx = m * ux * ux, yy = m * uy * uy, xy = m * ux * uy;
  const Lanes energy = 0.5 * (m * (ux * ux + uy * uy) + w * w / load(&p.inv_inertia[k]));
  for (size_t lane = 0; lane < kWidth; ++lane) {
    sums.momentum_flux.xx += xx[lane];
    sums.momentum_flux.yy += yy[lane];
    sums.momentum_flux.xy += xy[lane];
    sums.energy += energy[lane];
  }
}

template <bool kSpins>
KineticSums kickAndMeasure(Grains& grains, double dt_half, ParallelPass& pass) {
  return pass.reduce<KineticSums>(grains.size(), [&](size_t begin, size_t end) {
    KineticSums sums;
    size_t k = begin;
    for (; k + kWidth <= end; k += kWidth) kickBlockAndAddKinetic<kSpins>(grains.state, grains.props, k, dt_half, sums);
    for (; k < end; ++k) {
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

double kickDriftAndMeasure(Grains& grains, double dt_half, const CellStepKinematics& cell, double dt,
                           ParallelPass& pass, bool spins, const BuildPositions& built,
                           std::vector<GrainRecord>* records, bool clear_forces) {
  const double scale_x = dt / cell.h_mid[0], scale_y = dt / cell.h_mid[1];
  auto run = [&](auto spins_constant) {
    constexpr bool kSpins = decltype(spins_constant)::value;
    return pass
        .reduce<grain_update::Largest>(grains.size(),
                                       [&](size_t begin, size_t end) {
                                         const double largest = kickDriftAndMeasureRange<kSpins>(
                                             grains, dt_half, scale_x, scale_y, built, begin, end);
                                         if (records) packGrainRecords(grains, begin, end, *records);
                                         if (clear_forces) clearForces(grains.state, begin, end);
                                         return grain_update::Largest{largest};
                                       })
        .value;
  };
  return spins ? run(std::true_type{}) : run(std::false_type{});
}

KineticSums measureKinetic(const Grains& grains, ParallelPass& pass) {
  return pass.reduce<KineticSums>(grains.size(), [&](size_t begin, size_t end) {
    KineticSums sums;
    for (size_t k = begin; k < end; ++k) addKinetic(sums, grains.state, grains.props, k);
    return sums;
  });
}

}  // namespace grainlog
