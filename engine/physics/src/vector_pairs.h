// The pair kernel on the vector units: a reduction chunk's pairs evaluated
// a register's width at a time (std::experimental::simd: 8 doubles with
// AVX-512, 4 with AVX2, 2 with SSE2), each lane the very IEEE operations of
// the scalar kernel in contact_forces.cpp, so that the bits do not depend
// on the width.
//
// A pair needs six values of each of its grains; from the grains' six
// arrays that is twelve scattered cache lines, which cost a vector kernel
// more than its arithmetic saves. Here each grain's six values are one
// record, one cache line, written once per step by the drift pass, or by
// the pair pass where the drift did not (grain_records.h).
//
// The kernel writes the pairs' results to the store and leaves for the
// scatter, which stays scalar and in pair order (the sums' bits depend on
// their order), the touching pairs of the chunk with their torques and
// force-branch terms.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/grain_records.h"
#include "grainlog/engine/physics/pair_pass_context.h"
#include "grainlog/engine/runtime/reduction_chunks.h"

namespace grainlog {

// A chunk's results that the scatter needs beyond the store's arrays, for
// its touching pairs in pair order: touching[k] is the pair's offset in
// the chunk.
struct ChunkScatter {
  size_t touching_count = 0;
  std::array<uint16_t, kReductionChunk + 8> touching;                   // room for a block's lanes past the last
  std::array<double, kReductionChunk> torque_i, torque_j;               // a_i f_t, a_j f_t
  std::array<double, kReductionChunk> branch_xx, branch_yy, branch_xy;  // f (x) l terms
  long sliding = 0;
  long slip_onsets = 0;
  double max_overlap_ratio = 0.0;
};

// Whether the vector kernel evaluates this law (frictional; either spring
// rule, either lever arm). Frictionless scenes use the scalar kernel.
bool vectorKernelCovers(const ContactLaw& law);

// Evaluates pairs [begin, end) of one chunk (end - begin <= kReductionChunk),
// writing fn, ft, overlap, flags and the force on j to `contacts`.
void evaluateChunkVector(const PairPassContext& pass, const std::vector<GrainRecord>& records, ContactStore& contacts,
                         size_t begin, size_t end, ChunkScatter& out);

}  // namespace grainlog
