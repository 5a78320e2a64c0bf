// Velocity-Verlet pieces for the grains: m du/dt = F, I domega/dt = Gamma
// (the cell's homogeneous motion does not push grains; only contacts do),
// ds/dt = h^-1 u for reduced positions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "grainlog/engine/physics/grain_records.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/engine/physics/stress.h"
#include "grainlog/engine/runtime/parallel_pass.h"

namespace grainlog {

struct KineticSums {
  StressTensor momentum_flux;  // sum of m u (x) u
  double energy = 0.0;         // sum of m u^2 / 2 + I omega^2 / 2

  KineticSums& operator+=(const KineticSums& o) {
    momentum_flux += o.momentum_flux;
    energy += o.energy;
    return *this;
  }
};

// One grain at a time, for the step's fused pass (kickDriftAndMeasure).
namespace grain_update {

// u += dt_half F / m, and with kSpins omega += dt_half Gamma / I. A scene
// without tangential forces has no torques: its spins never change, and
// they are not touched (kicking them by a zero torque would only turn a
// spin of -0 into +0).
template <bool kSpins>
inline void kick(GrainState& s, const GrainProperties& p, size_t k, double dt_half) {
  s.ux[k] += dt_half * s.fx[k] * p.inv_mass[k];
  s.uy[k] += dt_half * s.fy[k] * p.inv_mass[k];
  if constexpr (kSpins) s.spin[k] += dt_half * s.torque[k] * p.inv_inertia[k];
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

// s += u dt / h_mid (scale = dt / h_mid per axis), wrapped.
inline void drift(GrainState& s, size_t k, double scale_x, double scale_y) {
  s.sx[k] += scale_x * s.ux[k];
  s.sy[k] += scale_y * s.uy[k];
  wrap(s.sx[k], s.image_x[k]);
  wrap(s.sy[k], s.image_y[k]);
}

struct Largest {
  double value = 0.0;
  Largest& operator+=(const Largest& o) {
    value = std::max(value, o.value);
    return *this;
  }
};

}  // namespace grain_update

// Kinetic sums of the current velocities.
KineticSums measureKinetic(const Grains& grains, ParallelPass& pass);

// Where the grains were when the neighbour list was built, for the drift
// pass's displacement test (NeighborList::displacementSquared): reduced
// positions of grains [0, count), count = 0 before the first build, and
// the cell's current h.
struct BuildPositions {
  const double* sx = nullptr;
  const double* sy = nullptr;
  size_t count = 0;
  std::array<double, 2> h{};

  // The squared distance grain k has moved since the build (0 if not built).
  double displacementSquared(const GrainState& s, size_t k) const {
    if (k >= count) return 0.0;
    double dsx = s.sx[k] - sx[k], dsy = s.sy[k] - sy[k];
    dsx -= std::rint(dsx);  // nearest image
    dsy -= std::rint(dsy);
    const double dx = h[0] * dsx, dy = h[1] * dsy;
    return dx * dx + dy * dy;
  }
};

// The first half kick and the drift of every grain in one pass over memory
// (s advances with h_mid of `cell`); returns the largest squared
// displacement since the neighbour list's build, taken after each grain's
// drift. `spins`: whether the scene has torques (grain_update::kick). A
// vector register's width of grains at a time, each lane the operations of
// grain_update::kick and drift: the same bits as one grain at a time. With
// `records` (one per grain), each grain's record for the pair pass is
// written while its values are in the cache (grain_records.h). With
// `clear_forces`, each grain's force and torque are set to zero once its
// kick has read them, for the pair pass to add into (one pass over the
// grains fewer, and on several threads one meeting point fewer).
double kickDriftAndMeasure(Grains& grains, double dt_half, const CellStepKinematics& cell, double dt,
                           ParallelPass& pass, bool spins, const BuildPositions& built,
                           std::vector<GrainRecord>* records = nullptr, bool clear_forces = false);

// The second half kick, with the kinetic sums of the kicked velocities;
// spins are kicked only if `spins`.
KineticSums kickGrainsAndMeasure(Grains& grains, double dt_half, ParallelPass& pass, bool spins = true);

}  // namespace grainlog
