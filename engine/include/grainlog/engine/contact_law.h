// The contact law as a small value type with precomputed constants and one
// pure evaluate function that the force loop inlines (SPEC.md, "Contact").
//
// Normal:     f_n = k_n delta - gamma_n (V.n), clamped to f_n >= 0 (no cohesion),
//             gamma_n = 2 zeta sqrt(k_n m_ij) (precomputed per pair).
// Tangential: f_t <- f_t - k_t (V.t) dt, then Coulomb |f_t| <= mu f_n; a
//             contact whose trial force exceeds the cone is set on it and is
//             sliding.
// V is the velocity of j's contact point relative to i's, n points from i to
// j, t = (-n_y, n_x); the force on j is f_n n + f_t t. The contact point is
// taken mid-overlap (lever arms R - delta/2), which makes every contact
// conserve angular momentum exactly (SPEC.md writes R; the difference is
// O(delta/R) ~ 1/kappa).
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

  double kn() const { return kn_; }
  double kt() const { return kt_; }
  double mu() const { return mu_; }
  double zeta() const { return zeta_; }
  bool frictional() const { return mu_ > 0.0; }

  // gamma_n of a pair of reduced mass m_ij.
  double normalDamping(double reduced_mass) const { return 2.0 * zeta_ * std::sqrt(kn_ * reduced_mass); }

  // overlap > 0; vn = V.n, vt = V.t (contact-point velocity, spin included).
  ContactForce evaluate(double overlap, double vn, double vt, double ft_previous, double gamma_n,
                        double dt) const {
    double fn = kn_ * overlap - gamma_n * vn;
    fn = fn > 0.0 ? fn : 0.0;
    double ft = ft_previous - kt_ * vt * dt;
    const double limit = mu_ * fn;
    const bool sliding = std::fabs(ft) > limit;
    if (sliding) ft = std::copysign(limit, ft);
    return {fn, ft, sliding};
  }

  // Frictionless scenes keep no tangential history: only the normal part.
  double evaluateNormal(double overlap, double vn, double gamma_n) const {
    const double fn = kn_ * overlap - gamma_n * vn;
    return fn > 0.0 ? fn : 0.0;
  }

 private:
  double kn_ = 1000.0;
  double kt_ = 1000.0;
  double mu_ = 0.0;
  double zeta_ = 0.0;
};

}  // namespace grainlog
