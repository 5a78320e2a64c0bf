// Rectangular periodic cell h = diag(hx, hy) with its own equation of motion
// (docs/model.md, "Periodic cell"). Per stress-controlled axis a:
//   M hddot_a = (S / h_a) (sigma_int_aa - sigma_ext_aa) - c_h hdot_a,
// S = hx hy: the force on a side is the stress times the other side's length.
// Compression is positive, so a packing pushing harder than the imposed
// stress makes the cell grow. A strain-rate-controlled axis follows
// h_a(t) = h_a(0) exp(rate t) exactly (rate 0 holds it fixed).
//
// Or (CellDynamics::kBerendsen, LAMMPS's fix press/berendsen) the stress-
// controlled sides have no inertia: at the end of each step, with the
// stress of the step's new configuration, each is scaled by
//   d_a = [1 - (dt / tau_p) (sigma_ext_aa - sigma_int_aa) / K]^(1/3),
// the grains with it (their reduced positions kept: LAMMPS's dilate all),
// their velocities untouched; hdot stays 0, so no affine velocity enters
// the contacts.
#pragma once

#include <array>
#include <cstdint>

#include "grainlog/engine/physics/stress.h"

namespace grainlog {

enum class AxisControl : int32_t { kStress = 0, kStrainRate = 1 };

enum class CellDynamics : int32_t { kInertial = 0, kBerendsen = 1 };

// Berendsen's coupling: tau_p (LAMMPS's Pdamp, time units) and K (its
// modulus, units of sigma3).
struct BerendsenCoupling {
  double time = 1.0;
  double bulk_modulus = 200.0;
};

struct AxisLoading {
  AxisControl control = AxisControl::kStress;
  double stress_start = 1.0;      // sigma_ext at ramp_step 0 (units of sigma3)
  double stress_increment = 0.0;  // added to sigma_ext at every step
  int64_t ramp_step = 0;          // steps since the ramp began
  double strain_rate = 0.0;       // hdot/h of a strain-rate-controlled axis

  // Computed from an integer count so that 1e7 increments lose nothing.
  double targetStress() const { return stress_start + static_cast<double>(ramp_step) * stress_increment; }
};

struct PeriodicCell {
  std::array<double, 2> h{1.0, 1.0};
  std::array<double, 2> hdot{0.0, 0.0};
  std::array<double, 2> hddot{0.0, 0.0};  // F_a / M, the stress imbalance's part (the kicks add the damping)
  std::array<AxisLoading, 2> axis;
  double mass = 1.0;     // M, per axis
  double damping = 0.0;  // c_h
  CellDynamics dynamics = CellDynamics::kInertial;
  BerendsenCoupling berendsen;  // used by CellDynamics::kBerendsen
  // Cap on |hdot_a / h_a| (the preparation compresses at a bounded rate).
  double max_strain_rate = kNoRateCap;

  static constexpr double kNoRateCap = 1e300;

  double area() const { return h[0] * h[1]; }
};

// What the grains need from the cell during one step.
struct CellStepKinematics {
  std::array<double, 2> h_mid;  // (h_n + h_{n+1}) / 2, maps grain velocities to reduced ones
  std::array<double, 2> h_new;  // h_{n+1}, maps reduced separations to branch vectors
  std::array<double, 2> rate;   // hdot h^-1 over the step: affine velocity gradient
};

// Velocity-Verlet pieces of the cell's motion, interleaved with the grains'.
void kickCellFirstHalf(PeriodicCell& cell, double dt);
CellStepKinematics driftCell(PeriodicCell& cell, double dt);
// Advances the loading ramps by one step, then completes hdot with the
// internal stress of the new configuration (damping treated implicitly).
void kickCellSecondHalf(PeriodicCell& cell, double dt, const StressTensor& internal_stress);
// CellDynamics::kBerendsen's end of step, in place of kickCellSecondHalf:
// advances the loading ramps, then scales each stress-controlled side.
void rescaleCellBerendsen(PeriodicCell& cell, double dt, const StressTensor& internal_stress);
// Whether the cell's stress-controlled sides follow an equation of motion.
inline bool hasInertia(const PeriodicCell& cell) {
  return cell.dynamics == CellDynamics::kInertial;
}

}  // namespace grainlog
