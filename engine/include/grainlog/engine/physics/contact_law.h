// The contact law as a small value type with precomputed constants and one
// pure evaluate function that the force loop inlines (docs/model.md, "Contact law").
//
// Normal:     f_n = k_n delta - gamma_n (V.n), clamped to f_n >= 0 (no cohesion),
//             gamma_n = 2 zeta sqrt(k_n m_ij) (precomputed per pair).
// Tangential: f_t <- f_t - k_t (V.t) dt, then Coulomb |f_t| <= mu f_n; a
//             contact whose trial force exceeds the cone is set on it and is
//             sliding.
// V is the velocity of j's contact point relative to i's, n points from i to
// j, t = (-n_y, n_x); the force on j is f_n n + f_t t. The spin terms use
// lever arms a = R - s delta: s = 1/2 puts the contact point mid-overlap,
// so that every contact conserves angular momentum exactly (the default,
// contact.lever_arm = contact_point); s = 0 uses the radii, as Cundall and
// Strack and LAMMPS do (radius). The two differ by O(delta/R) ~ 1/kappa.
// As the contact turns, its spring f_t turns with it rigidly (rotate: f_t is
// kept along the new tangent, its size unchanged), or is projected on the
// new tangent (project, LAMMPS's gran/hooke/history: f_t times n_old . n_new,
// which shrinks it by the square of the turn).
#pragma once

#include <cmath>

namespace grainlog {

struct ContactForce {
  double fn;
  double ft;
  bool sliding;
};

class ContactLaw {
 public:
  ContactLaw() = default;
  ContactLaw(double kn, double kt, double mu, double zeta) : kn_(kn), kt_(kt), mu_(mu), zeta_(zeta) {}
  // `lever_shrink` s: the lever arms are R - s delta (1/2: mid-overlap, 0: the radii).
  ContactLaw(double kn, double kt, double mu, double zeta, double lever_shrink, bool project_spring = false)
      : kn_(kn), kt_(kt), mu_(mu), zeta_(zeta), lever_shrink_(lever_shrink), project_spring_(project_spring) {}

  static constexpr double kMidOverlap = 0.5;
  static constexpr double kRadii = 0.0;

  double kn() const { return kn_; }
  double kt() const { return kt_; }
  double mu() const { return mu_; }
  double zeta() const { return zeta_; }
  bool frictional() const { return mu_ > 0.0; }
  double leverShrink() const { return lever_shrink_; }
  bool projectsSpring() const { return project_spring_; }
  // The lever arm of a disk of radius r at a contact of this overlap.
  template <typename Real>
  Real leverArm(Real radius, Real overlap) const {
    return radius - static_cast<Real>(lever_shrink_) * overlap;
  }

  // gamma_n of a pair of reduced mass m_ij.
  double normalDamping(double reduced_mass) const { return 2.0 * zeta_ * std::sqrt(kn_ * reduced_mass); }

  // overlap > 0; vn = V.n, vt = V.t (contact-point velocity, spin included).
  ContactForce evaluate(double overlap, double vn, double vt, double ft_previous, double gamma_n, double dt) const {
    return evaluateIn<double>(overlap, vn, vt, ft_previous, gamma_n, dt);
  }
  // The same with the arithmetic in Real (float: numerics.precision =
  // mixed); the spring f_t, a sum over the contact's life, stays double.
  template <typename Real>
  ContactForce evaluateIn(Real overlap, Real vn, Real vt, double ft_previous, Real gamma_n, Real dt) const {
    Real fn = static_cast<Real>(kn_) * overlap - gamma_n * vn;
    fn = fn > Real(0) ? fn : Real(0);
    double ft = ft_previous - static_cast<double>(static_cast<Real>(kt_) * vt * dt);
    const double limit = mu_ * static_cast<double>(fn);
    const bool sliding = std::fabs(ft) > limit;
    if (sliding) ft = std::copysign(limit, ft);
    return {static_cast<double>(fn), ft, sliding};
  }

  // Frictionless scenes keep no tangential history: only the normal part.
  template <typename Real = double>
  Real evaluateNormal(Real overlap, Real vn, Real gamma_n) const {
    const Real fn = static_cast<Real>(kn_) * overlap - gamma_n * vn;
    return fn > Real(0) ? fn : Real(0);
  }

 private:
  double kn_ = 1000.0;
  double kt_ = 1000.0;
  double mu_ = 0.0;
  double zeta_ = 0.0;
  double lever_shrink_ = kMidOverlap;
  bool project_spring_ = false;
};

}  // namespace grainlog
