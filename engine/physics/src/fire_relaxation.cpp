#include "grainlog/engine/physics/fire_relaxation.h"

#include <cmath>

namespace grainlog {
namespace {

struct PowerSums {
  double power = 0.0;          // sum of F . u
  double speed_squared = 0.0;  // sum of |u|^2
  double force_squared = 0.0;  // sum of |F|^2
  double force = 0.0;          // sum of |F|

  PowerSums& operator+=(const PowerSums& o) {
    power += o.power;
    speed_squared += o.speed_squared;
    force_squared += o.force_squared;
    force += o.force;
    return *this;
  }
};

PowerSums sumPower(const GrainState& s, size_t n, ParallelPass& pass) {
  return pass.reduce<PowerSums>(n, [&](size_t begin, size_t end) {
    PowerSums sums;
    for (size_t k = begin; k < end; ++k) {
      const double f2 = s.fx[k] * s.fx[k] + s.fy[k] * s.fy[k];
      sums.power += s.fx[k] * s.ux[k] + s.fy[k] * s.uy[k];
      sums.speed_squared += s.ux[k] * s.ux[k] + s.uy[k] * s.uy[k];
      sums.force_squared += f2;
      sums.force += std::sqrt(f2);
    }
    return sums;
  });
}

struct Sum {
  double value = 0.0;

  Sum& operator+=(const Sum& o) {
    value += o.value;
    return *this;
  }
};

// Over the touching pairs that push (as the preparation's equilibrium
// measure counts them, protocols/observables.h). A pair that does not
// count adds +0, which leaves a sum of pushes unchanged bit for bit: no
// branch to mispredict.
double sumNormalForces(const ContactStore& contacts, ParallelPass& pass) {
  return pass
      .reduce<Sum>(contacts.size(),
                   [&](size_t begin, size_t end) {
                     Sum sum;
                     for (size_t p = begin; p < end; ++p) {
                       const bool pushes = (contacts.flags[p] & contact_flag::kTouching) && contacts.fn[p] > 0.0;
                       sum.value += pushes ? contacts.fn[p] : 0.0;
                     }
                     return sum;
                   })
      .value;
}

// Whether sum |F| certainly exceeds `limit`, read from as few grains as
// show it: the terms are never negative, so a partial sum above twice the
// limit puts the whole sum, in any order of addition, above it (rounding
// moves a sum of n terms by n ulps, not by half). While the packing
// compresses and rearranges, the first grains show it and the power sums
// are skipped; the decision stays the full sums' own.
bool certainlyAbove(const GrainState& s, size_t n, double limit) {
  const double twice = 2.0 * limit;
  double force = 0.0;
  for (size_t k = 0; k < n; ++k) {
    force += std::sqrt(s.fx[k] * s.fx[k] + s.fy[k] * s.fy[k]);
    if (force > twice) return true;
  }
  return false;
}

// The power of the stress imbalance on the cell's sides that follow it
// (hddot holds drive / M from the step's last kick).
double cellPower(const PeriodicCell& cell) {
  double power = 0.0;
  for (int a = 0; a < 2; ++a)
    if (cell.axis[a].control == AxisControl::kStress) power += cell.mass * cell.hddot[a] * cell.hdot[a];
  return power;
}

}  // namespace

Steered steerByFire(const FireSteering& steering, Grains& grains, PeriodicCell& cell, const ContactStore& contacts,
                    ParallelPass& pass) {
  if (!steering.on() || !hasInertia(cell)) return Steered::kNo;
  GrainState& s = grains.state;
  const size_t n = grains.size();
  // Near balance when the net forces are a small part of the pairs' pushes;
  // in a gas every collision is unbalanced (the ratio is 2).
  const double normal = sumNormalForces(contacts, pass);
  if (normal <= 0.0) return Steered::kNo;
  if (certainlyAbove(s, n, steering.max_force_ratio * normal)) return Steered::kNo;
  const PowerSums sums = sumPower(s, n, pass);
  if (sums.force / normal > steering.max_force_ratio) return Steered::kNo;
  if (sums.power + cellPower(cell) <= 0.0) {
    pass.forEach(n, [&](size_t k) {
      s.ux[k] = 0.0;
      s.uy[k] = 0.0;
    });
    for (int a = 0; a < 2; ++a)
      if (cell.axis[a].control == AxisControl::kStress) cell.hdot[a] = 0.0;
    return Steered::kFrozen;
  }
  const double keep = 1.0 - steering.alpha;
  const double toward_force = steering.alpha * std::sqrt(sums.speed_squared / sums.force_squared);
  pass.forEach(n, [&](size_t k) {
    s.ux[k] = keep * s.ux[k] + toward_force * s.fx[k];
    s.uy[k] = keep * s.uy[k] + toward_force * s.fy[k];
  });
  return Steered::kTurned;
}

}  // namespace grainlog
