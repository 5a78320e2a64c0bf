// The contact law as a small value type with precomputed constants and its
// one body, written once over the number type (number_ops.h) so that the
// scalar pair kernel, the vector one and mixed precision all inline the
// same functions (docs/model.md, "Contact law").
//
// Normal:     f_n = k_n delta - gamma_n (V.n), clamped to f_n >= 0 (no
//             cohesion; contact.normal_force = clamped), or left signed, so
//             that the dashpot may pull while overlapping disks separate
//             (signed, LAMMPS's gran/hooke/history without limit_damping).
//             gamma_n of a pair (precomputed per pair, normalDamping):
//             2 zeta sqrt(k_n m_ij) (contact.damping_form = ratio) or
//             m_ij gamma (per_mass, LAMMPS's one damping rate gamma for
//             every pair, so that light pairs are damped less).
// Tangential: f_t <- f_t - k_t (V.t) dt, then Coulomb |f_t| <= mu |f_n|; a
//             contact whose trial force exceeds the cone is set on it and is
//             sliding (|f_n| = f_n when clamped).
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

#include "grainlog/engine/physics/number_ops.h"

namespace grainlog {

// How a pair's normal damping gamma_n is set (contact.damping_form).
enum class DampingForm { kRatio, kPerMass };

// Whether the damped normal force is clamped at zero or may pull
// (contact.normal_force).
enum class NormalForceSign { kClamped, kSigned };

// Where the spin terms' lever arms end (contact.lever_arm): at mid-overlap,
// R - delta/2 from each centre (contact_point: they add up to |l|, so every
// contact conserves angular momentum exactly), or at R (radius: Cundall and
// Strack, LAMMPS's granular pair styles).
enum class LeverArm { kContactPoint, kRadius };

// How the tangential spring follows a turning contact
// (contact.tangential_spring): rotate or project, as above.
enum class TangentialSpring { kRotate, kProject };

// One contact's force in the number type Spring: the spring f_t's (double,
// or the vector lane type), with `sliding` a mask of it.
template <typename Spring>
struct ContactForceOf {
  Spring fn;
  Spring ft;
  typename NumberOps<Spring>::Mask sliding;
};
using ContactForce = ContactForceOf<double>;

class ContactLaw {
 public:
  ContactLaw() = default;
  ContactLaw(double kn, double kt, double mu, double zeta, LeverArm lever_arm = LeverArm::kContactPoint,
             TangentialSpring spring = TangentialSpring::kRotate)
      : kn_(kn),
        kt_(kt),
        mu_(mu),
        zeta_(zeta),
        lever_shrink_(lever_arm == LeverArm::kRadius ? 0.0 : 0.5),
        project_spring_(spring == TangentialSpring::kProject) {}

  // The same law with LAMMPS's damping, gamma_n = m_ij `rate` (zeta unused).
  ContactLaw withPerMassDamping(double rate) const {
    ContactLaw law = *this;
    law.damping_form_ = DampingForm::kPerMass;
    law.damping_per_mass_ = rate;
    return law;
  }
  // The same law with the normal force's sign as given.
  ContactLaw withNormalForce(NormalForceSign sign) const {
    ContactLaw law = *this;
    law.normal_force_ = sign;
    return law;
  }

  double kn() const { return kn_; }
  double kt() const { return kt_; }
  double mu() const { return mu_; }
  double zeta() const { return zeta_; }
  bool frictional() const { return mu_ > 0.0; }
  double leverShrink() const { return lever_shrink_; }
  bool projectsSpring() const { return project_spring_; }
  DampingForm dampingForm() const { return damping_form_; }
  NormalForceSign normalForceSign() const { return normal_force_; }

  // The lever arm of a disk of radius r at a contact of this overlap.
  template <typename Real>
  GRAINLOG_PAIR_INLINE Real leverArm(Real radius, Real overlap) const {
    return radius - static_cast<Real>(lever_shrink_) * overlap;
  }

  // gamma_n of a pair of reduced mass m_ij.
  double normalDamping(double reduced_mass) const {
    if (damping_form_ == DampingForm::kPerMass) return reduced_mass * damping_per_mass_;
    return 2.0 * zeta_ * std::sqrt(kn_ * reduced_mass);
  }

  // The normal force at this overlap > 0 and normal velocity vn = V.n.
  template <typename Real>
  GRAINLOG_PAIR_INLINE Real normalForce(Real overlap, Real vn, Real gamma_n) const {
    const Real fn = static_cast<Real>(kn_) * overlap - gamma_n * vn;
    if (normal_force_ == NormalForceSign::kSigned) return fn;
    return NumberOps<Real>::select(fn > Real(0), fn, Real(0));
  }

  // Normal force, spring increment and Coulomb's cap, with the contact's
  // arithmetic in Real and its spring in Spring (Real = float and Spring =
  // double for numerics.precision = mixed: the spring, a sum over the
  // contact's life, stays double). vt = V.t (spin included).
  template <typename Real, typename Spring>
  GRAINLOG_PAIR_INLINE ContactForceOf<Spring> evaluateIn(Real overlap, Real vn, Real vt, Spring ft_previous,
                                                         Real gamma_n, Real dt) const {
    using Ops = NumberOps<Spring>;
    const Spring fn = static_cast<Spring>(normalForce(overlap, vn, gamma_n));
    Spring ft = ft_previous - static_cast<Spring>(static_cast<Real>(kt_) * vt * dt);
    const Spring limit = mu_ * (normal_force_ == NormalForceSign::kSigned ? Ops::abs(fn) : fn);
    const auto sliding = Ops::abs(ft) > limit;
    ft = Ops::select(sliding, Ops::copysign(limit, ft), ft);
    return {fn, ft, sliding};
  }

  // overlap > 0; vn = V.n, vt = V.t (contact-point velocity, spin included).
  ContactForce evaluate(double overlap, double vn, double vt, double ft_previous, double gamma_n, double dt) const {
    return evaluateIn<double, double>(overlap, vn, vt, ft_previous, gamma_n, dt);
  }
  // Frictionless scenes keep no tangential history: only the normal part.
  double evaluateNormal(double overlap, double vn, double gamma_n) const { return normalForce(overlap, vn, gamma_n); }

 private:
  double kn_ = 1000.0;
  double kt_ = 1000.0;
  double mu_ = 0.0;
  double zeta_ = 0.0;
  double lever_shrink_ = 0.5;  // s of the lever arms R - s delta
  bool project_spring_ = false;
  DampingForm damping_form_ = DampingForm::kRatio;
  double damping_per_mass_ = 0.0;
  NormalForceSign normal_force_ = NormalForceSign::kClamped;
};

}  // namespace grainlog
