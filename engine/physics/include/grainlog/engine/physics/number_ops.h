// What the contact law and the pair geometry need of a number type beyond
// + - * /: the law is written once over a type V (double, float, or a
// vector register of doubles) and reads these through NumberOps<V>, as
// HOOMD's evaluators are written over their scalar types. A comparison of
// two V is a NumberOps<V>::Mask (bool for a scalar, a lane mask for a
// register); select(mask, a, b) is a where the mask holds, else b.
//
// The scalar types are here; the vector kernel adds its lane type's
// specialisation beside its loads (engine/physics/src/vector_pairs.cpp).
// Each operation is one IEEE operation on every type, so a lane computes
// the very bits of the scalar law.
#pragma once

#include <cmath>

// The law's functions are small and called in the pair kernels' inner
// loops, on register-sized values: inlined always, or the lanes of a
// vector pass through memory at every call.
#define GRAINLOG_PAIR_INLINE [[gnu::always_inline]] inline

namespace grainlog {

template <typename V>
struct NumberOps;

template <typename Real>
struct ScalarOps {
  using Mask = bool;
  GRAINLOG_PAIR_INLINE static Real select(bool mask, Real a, Real b) { return mask ? a : b; }
  GRAINLOG_PAIR_INLINE static Real sqrt(Real x) { return std::sqrt(x); }
  GRAINLOG_PAIR_INLINE static Real rint(Real x) { return std::rint(x); }
  GRAINLOG_PAIR_INLINE static Real abs(Real x) { return std::fabs(x); }
  GRAINLOG_PAIR_INLINE static Real copysign(Real magnitude, Real sign) { return std::copysign(magnitude, sign); }
};

template <>
struct NumberOps<double> : ScalarOps<double> {};
template <>
struct NumberOps<float> : ScalarOps<float> {};

}  // namespace grainlog
