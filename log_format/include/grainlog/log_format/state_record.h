// The full state of a running system, as plain data: enough to restart it
// bit for bit. log_format knows nothing of the engine's types; the grains'
// changing state is the one both step and keep (vocabulary/grain_state.h),
// the rest the engine converts to and from this record. Per-grain arrays
// are in id order.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "grainlog/vocabulary/grain_state.h"

namespace grainlog::log {

struct CellRecord {
  std::array<double, 2> h{1.0, 1.0};
  std::array<double, 2> hdot{0.0, 0.0};
  std::array<double, 2> hddot{0.0, 0.0};
  std::array<int32_t, 2> control{0, 0};  // 0 stress, 1 strain rate
  std::array<double, 2> stress_start{1.0, 1.0};
  std::array<double, 2> stress_increment{0.0, 0.0};
  std::array<int64_t, 2> ramp_step{0, 0};
  std::array<double, 2> strain_rate{0.0, 0.0};
  double mass = 1.0;
  double damping = 0.0;
  double max_strain_rate = 1e300;
};

struct StateRecord : GrainState {
  int64_t step = 0;
  double dt = 0.0;
  std::string phase;             // "prepare", "biaxial" or "packing"
  std::string run_id;            // the run log's (run_id.h), in its snapshots; empty elsewhere
  int64_t phase_start_step = 0;  // the step the phase began at
  double reference_h_y0 = 0.0;   // where the phase's strains count from
  double reference_area0 = 0.0;
  double next_snapshot_eps1 = 0.0;  // the strain-cadence snapshot trigger
  CellRecord cell;

  // The grains' properties; their state is GrainState's arrays.
  std::vector<uint32_t> id;
  std::vector<double> radius, mass;

  std::vector<uint64_t> contact_key;  // (min id << 32) | max id, ascending
  std::vector<double> contact_ft;
  std::vector<uint8_t> contact_flags;
  // Normal force of each contact at this step (for analysis; a restart does
  // not need it). Empty in packings that do not record it.
  std::vector<double> contact_fn;

  // The neighbour list's reference (positions and cell at its last build):
  // a restart rebuilds the very same pair list from it.
  std::vector<double> neighbor_sx, neighbor_sy;
  std::array<double, 2> neighbor_h{0.0, 0.0};

  // false: a reduced-precision record. Its positions, velocities, spins,
  // forces and contact forces are float32 values (written so, or read from
  // such a file), and it holds no neighbour reference: an analysis
  // snapshot, never a point to resume from.
  bool exact = true;

  size_t grainCount() const { return id.size(); }
};

}  // namespace grainlog::log
