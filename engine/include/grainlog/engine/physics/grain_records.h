// The pair kernel's copy of the grains: each grain's six values that a
// pair reads (position, velocity, spin, radius) in one cache line, so that
// a pair costs two lines instead of twelve (engine/src/physics/vector_pairs.h).
#pragma once

#include <vector>

#include "grainlog/engine/physics/grains.h"

namespace grainlog {

// What the pair kernel reads of a grain, in one cache line.
struct alignas(64) GrainRecord {
  double sx, sy;  // reduced position
  double ux, uy;  // fluctuating velocity
  double spin;
  double radius;
  double unused[2];
};

// records[g] = grain g's current values for g in [begin, end); `records`
// holds one record per grain.
void packGrainRecords(const Grains& grains, size_t begin, size_t end, std::vector<GrainRecord>& records);

}  // namespace grainlog
