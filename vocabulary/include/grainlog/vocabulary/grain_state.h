// The grains' changing state, declared once: the engine steps it
// (engine/physics/grains.h) and a snapshot keeps it as it is
// (log_format/state_record.h, whose StateRecord is one, and
// log_format/src/state_file.cpp's datasets of it). Structure of arrays, in
// storage order (the grains' ids, log_format's records in id order).
#pragma once

#include <cstdint>
#include <vector>

namespace grainlog {

struct GrainState {
  // Reduced positions s in [0, 1): r = h s. Image counters record how many
  // times a grain wrapped, so h (s + image) is continuous in time.
  std::vector<double> sx, sy;
  std::vector<int32_t> image_x, image_y;
  // Fluctuating velocity u (v = hdot h^-1 r + u) and spin.
  std::vector<double> ux, uy, spin;
  // Net contact force and torque of the current step.
  std::vector<double> fx, fy, torque;
};

}  // namespace grainlog
