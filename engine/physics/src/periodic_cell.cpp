#include "grainlog/engine/physics/periodic_cell.h"

#include <algorithm>
#include <cmath>

namespace grainlog {
namespace {

void capStrainRate(PeriodicCell& cell, int a) {
  const double cap = cell.max_strain_rate * cell.h[a];
  cell.hdot[a] = std::clamp(cell.hdot[a], -cap, cap);
}

}  // namespace

// Both half kicks treat the damping implicitly, hdot' = hdot + dt/2 (F/M -
// c hdot' / M): an explicit damping term in either half overshoots once
// c dt / 2M exceeds 1 and makes a heavily damped cell flip its rate every
// step. Without damping the division is by exactly 1.
void kickCellFirstHalf(PeriodicCell& cell, double dt) {
  const double half_damping = 0.5 * dt * cell.damping / cell.mass;
  for (int a = 0; a < 2; ++a) {
    if (cell.axis[a].control != AxisControl::kStress) continue;
    cell.hdot[a] = (cell.hdot[a] + 0.5 * dt * cell.hddot[a]) / (1.0 + half_damping);
    capStrainRate(cell, a);
  }
}

CellStepKinematics driftCell(PeriodicCell& cell, double dt) {
  CellStepKinematics k{};
  for (int a = 0; a < 2; ++a) {
    const double h_old = cell.h[a];
    if (cell.axis[a].control == AxisControl::kStrainRate) {
      cell.h[a] = h_old * std::exp(cell.axis[a].strain_rate * dt);
      cell.hdot[a] = (cell.h[a] - h_old) / dt;
      cell.hddot[a] = 0.0;
    } else {
      cell.h[a] = h_old + dt * cell.hdot[a];
    }
    k.h_mid[a] = 0.5 * (h_old + cell.h[a]);
    k.h_new[a] = cell.h[a];
    k.rate[a] = cell.hdot[a] / k.h_mid[a];
  }
  return k;
}

void kickCellSecondHalf(PeriodicCell& cell, double dt, const StressTensor& internal_stress) {
  const double area = cell.area();
  for (int a = 0; a < 2; ++a) {
    AxisLoading& axis = cell.axis[a];
    ++axis.ramp_step;
    if (axis.control != AxisControl::kStress) continue;
    const double drive = area / cell.h[a] * (internal_stress.component(a) - axis.targetStress());
    // hdot_{n+1} = hdot_{n+1/2} + dt/2 (drive - c hdot_{n+1}) / M, solved for hdot_{n+1}:
    // stable for any damping.
    const double half = 0.5 * dt / cell.mass;
    cell.hdot[a] = (cell.hdot[a] + half * drive) / (1.0 + half * cell.damping);
    capStrainRate(cell, a);
    cell.hddot[a] = drive / cell.mass;
  }
}

// LAMMPS's FixPressBerendsen::end_of_step: the target of this step's end,
// the dilation with pow(., 1/3) (in two dimensions too), the side scaled.
void rescaleCellBerendsen(PeriodicCell& cell, double dt, const StressTensor& internal_stress) {
  for (int a = 0; a < 2; ++a) {
    AxisLoading& axis = cell.axis[a];
    ++axis.ramp_step;
    if (axis.control != AxisControl::kStress) continue;
    const double imbalance = (axis.targetStress() - internal_stress.component(a)) / cell.berendsen.bulk_modulus;
    const double dilation = std::pow(1.0 - dt / cell.berendsen.time * imbalance, 1.0 / 3.0);
    cell.h[a] *= dilation;
    cell.hdot[a] = 0.0;
    cell.hddot[a] = 0.0;
  }
}

}  // namespace grainlog
