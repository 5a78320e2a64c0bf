// The engine's side of the engine-against-LAMMPS tests: a simulation's state
// in a LAMMPS dump's columns (lammps_dump.h), by LAMMPS id.
#pragma once

#include <array>
#include <cstdint>
#include <map>

#include "grainlog/engine/physics/simulation.h"
#include "lammps_dump.h"

namespace lammps_dump {

// Grain ids to storage indices; LAMMPS id = our id + 1.
using GrainIndex = std::map<uint32_t, size_t>;

// x y ix iy vx vy omegaz fx fy tqz of LAMMPS id `id`.
inline std::array<double, 10> engineRow(const grainlog::Simulation& sim, const GrainIndex& index, int id) {
  const size_t k = index.at(static_cast<uint32_t>(id - 1));
  const grainlog::GrainState& s = sim.grains().state;
  const std::array<double, 2> h = sim.cell().h;
  return {s.sx[k] * h[0],
          s.sy[k] * h[1],
          static_cast<double>(s.image_x[k]),
          static_cast<double>(s.image_y[k]),
          s.ux[k],
          s.uy[k],
          s.spin[k],
          s.fx[k],
          s.fy[k],
          s.torque[k]};
}

// The whole state as a dump frame.
inline Frame engineFrame(const grainlog::Simulation& sim, const GrainIndex& index) {
  Frame f;
  f.step = sim.stepCount();
  for (const auto& [id, k] : index) f.atoms[static_cast<int>(id) + 1] = engineRow(sim, index, static_cast<int>(id) + 1);
  return f;
}

}  // namespace lammps_dump
