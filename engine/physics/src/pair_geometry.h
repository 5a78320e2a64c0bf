// A pair's geometry and motion and the law applied to them: the one body of
// a pair's evaluation, written over the number types as the law is
// (contact_law.h, number_ops.h). The scalar walker (contact_forces.cpp,
// Wide = double, Real = double or float) and the vector walker
// (vector_pairs.cpp, Wide = Real = the lane type) call these functions and
// differ only in how they load the grains, mask the pairs not touching and
// store the results.
//
// Wide is the type of positions and velocities (always double precision),
// Real the contact's own arithmetic (numerics.precision), Spring the
// tangential spring's (double precision). Whatever Real, the branch vector
// comes from double positions, the overlap from a double gap (for float:
// (a^2 - d^2) / (a + d), so that a small overlap between two large radii
// keeps its digits), and the spring stays in Spring. With Real = double
// each expression is the plain one.
#pragma once

#include <array>
#include <type_traits>

#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/number_ops.h"

namespace grainlog {

// What a pair reads of one of its grains.
template <typename Wide>
struct GrainValues {
  Wide sx, sy;  // reduced position
  Wide ux, uy;  // fluctuating velocity
  Wide spin;
  Wide radius;
};

// The branch vector from i to j (nearest image) and the touching test's terms.
template <typename Wide>
struct PairBranch {
  Wide lx, ly;
  Wide dist2;             // |l|^2
  Wide contact_distance;  // R_i + R_j: touching while dist2 < contact_distance^2
};

template <typename Wide>
GRAINLOG_PAIR_INLINE PairBranch<Wide> pairBranch(const GrainValues<Wide>& i, const GrainValues<Wide>& j,
                                                 const std::array<double, 2>& h) {
  Wide dsx = j.sx - i.sx;
  Wide dsy = j.sy - i.sy;
  dsx -= NumberOps<Wide>::rint(dsx);
  dsy -= NumberOps<Wide>::rint(dsy);
  const Wide lx = h[0] * dsx, ly = h[1] * dsy;
  return {lx, ly, lx * lx + ly * ly, i.radius + j.radius};
}

// A touching pair's evaluation: its frame, the law's force and the force on j.
template <typename Real, typename Spring>
struct PairEvaluation {
  Real nx, ny;  // unit normal, i to j
  Real overlap;
  ContactForceOf<Spring> force;
  Spring fx, fy;  // the force on j (the opposite acts on i)
};

// The law's force on a touching pair of this frame and relative velocity.
template <typename Real, typename Spring, bool kFriction, bool kProject, typename Wide>
GRAINLOG_PAIR_INLINE ContactForceOf<Spring> contactForce(const ContactLaw& law, const GrainValues<Wide>& gi,
                                                         const GrainValues<Wide>& gj, const PairBranch<Wide>& b,
                                                         Real nx, Real ny, Real overlap, Real vx, Real vy,
                                                         Spring ft_previous, Real gamma_n, double tangential_dt) {
  using R = NumberOps<Real>;
  const Real vn = vx * nx + vy * ny;
  if constexpr (!kFriction) {
    return {static_cast<Spring>(law.normalForce(overlap, vn, gamma_n)), Spring(0.0), {}};
  } else {
    // t = (-n_y, n_x); spins move i's contact point by +omega_i a_i t and
    // j's by -omega_j a_j t.
    const Real vt = -vx * ny + vy * nx -
                    (static_cast<Real>(gi.spin) * law.leverArm(static_cast<Real>(gi.radius), overlap) +
                     static_cast<Real>(gj.spin) * law.leverArm(static_cast<Real>(gj.radius), overlap));
    const Real dt = static_cast<Real>(tangential_dt);
    if constexpr (kProject) {
      // The spring lay along the previous tangent: keep its projection on
      // the new one, a factor n_old . n_new, with the previous branch
      // vector l - dt V (V: the centres' relative velocity of this step).
      if (tangential_dt > 0.0) {
        const Real ox = static_cast<Real>(b.lx) - dt * vx, oy = static_cast<Real>(b.ly) - dt * vy;
        ft_previous *= static_cast<Spring>((ox * nx + oy * ny) / R::sqrt(ox * ox + oy * oy));
      }
    }
    return law.evaluateIn<Real, Spring>(overlap, vn, vt, ft_previous, gamma_n, dt);
  }
}

// Evaluates a touching pair: its normal and overlap, the contact points'
// relative velocity (fluctuating + affine, hdot h^-1 l, + the spins' part
// through the lever arms), the spring carried along the turning contact
// (kProject), and the law. kFriction false: the normal part alone, ft = 0
// (frictionless scenes keep no tangential history). `ft_previous` is the
// pair's spring before this step; `tangential_dt` the time over which it is
// incremented (dt in a step, 0 when forces are only being primed).
template <typename Real, typename Spring, bool kFriction, bool kProject, typename Wide>
GRAINLOG_PAIR_INLINE PairEvaluation<Real, Spring> evaluateTouchingPair(
    const ContactLaw& law, const GrainValues<Wide>& gi, const GrainValues<Wide>& gj, const PairBranch<Wide>& b,
    const std::array<double, 2>& rate, Spring ft_previous, Real gamma_n, double tangential_dt) {
  using R = NumberOps<Real>;
  const Real dist = R::sqrt(static_cast<Real>(b.dist2));
  const Real nx = static_cast<Real>(b.lx) / dist, ny = static_cast<Real>(b.ly) / dist;
  Real overlap;
  if constexpr (std::is_same_v<Real, float>)
    overlap = static_cast<Real>(b.contact_distance * b.contact_distance - b.dist2) /
              (static_cast<Real>(b.contact_distance) + dist);
  else
    overlap = b.contact_distance - dist;
  const Real vx = static_cast<Real>((gj.ux - gi.ux) + rate[0] * b.lx);
  const Real vy = static_cast<Real>((gj.uy - gi.uy) + rate[1] * b.ly);
  // The law's force is built in place (a copy of it would move the vector
  // kernel's sliding mask through the stack, padding and all).
  PairEvaluation<Real, Spring> e{nx,
                                 ny,
                                 overlap,
                                 contactForce<Real, Spring, kFriction, kProject>(
                                     law, gi, gj, b, nx, ny, overlap, vx, vy, ft_previous, gamma_n, tangential_dt),
                                 Spring(0.0),
                                 Spring(0.0)};
  const Real fn = static_cast<Real>(e.force.fn), ft = static_cast<Real>(e.force.ft);
  e.fx = static_cast<Spring>(fn * nx - ft * ny);
  e.fy = static_cast<Spring>(fn * ny + ft * nx);
  return e;
}

}  // namespace grainlog
