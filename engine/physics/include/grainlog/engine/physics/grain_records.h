// The pair kernel's copy of the grains: each grain's six values that a
// pair reads (position, velocity, spin, radius) in one cache line, so that
// a pair costs two lines instead of twelve (engine/physics/src/vector_pairs.h).
#pragma once

#include <cstddef>
#include <cstdint>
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

static_assert(sizeof(GrainRecord) == 64 && alignof(GrainRecord) == 64, "a record is one cache line");
// The vector kernel's loads read sx sy ux uy as one 256-bit word and spin
// radius as the 128-bit word after it (vector_pairs.cpp, grain_records.cpp).
static_assert(offsetof(GrainRecord, sy) == 8 && offsetof(GrainRecord, ux) == 16 && offsetof(GrainRecord, uy) == 24 &&
                  offsetof(GrainRecord, spin) == 32 && offsetof(GrainRecord, radius) == 40,
              "the record's fields in the order of the kernel's loads");

// Every grain's record and the step whose drift wrote them: a pair pass of
// that step reads them as they are, any other packs them first.
struct GrainRecordSet {
  static constexpr int64_t kNever = -1;
  std::vector<GrainRecord> records;
  int64_t written_at_step = kNever;

  bool currentFor(int64_t step) const { return written_at_step == step; }
  // One record per grain; a resize makes them current for no step.
  void reserveFor(size_t grain_count) {
    if (records.size() == grain_count) return;
    records.resize(grain_count);
    written_at_step = kNever;
  }
};

// records[g] = grain g's current values for g in [begin, end); `records`
// holds one record per grain.
void packGrainRecords(const Grains& grains, size_t begin, size_t end, std::vector<GrainRecord>& records);

}  // namespace grainlog
