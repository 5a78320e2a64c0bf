// The force phase of a step: evaluate every listed pair (in parallel, each
// pair independently) and sum each grain's net force in a fixed (pair)
// order. Deterministic whatever the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/grain_records.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/pair_pass_context.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/engine/physics/stress.h"
#include "grainlog/engine/runtime/parallel_pass.h"

namespace grainlog {

struct PairSums {
  StressTensor force_branch;     // sum over contacts of f (x) l (not yet divided by the area)
  double max_overlap_ratio = 0;  // largest overlap / smaller radius
  long touching = 0;
  long sliding = 0;
  long slip_onsets = 0;

  PairSums& operator+=(const PairSums& o);
};

// Evaluates the contact law for every pair at the current positions, with
// the pass's affine velocity gradient, on the scalar kernel; writes fn, ft,
// flags and the force on j.
PairSums computePairForces(const PairPassContext& context, const Grains& grains, ContactStore& contacts,
                           ParallelPass& pass);

// One pair's force and torque on a shared grain, left by the thread that
// evaluated the pair for the gather. `pass` says which pass wrote it: a slot
// of an older pass belongs to a pair that is not touching now.
struct alignas(32) SharedForce {
  double fx = 0.0, fy = 0.0;
  double torque = 0.0;  // subtracted from the grain's torque, as the scatter does
  uint32_t pass = 0;
};

// How a pass on several threads adds pair forces to grains without races:
// each thread takes a contiguous share of the pairs (whole reduction
// chunks, where the pass's shares put them); a grain whose pairs all lie in one share
// is scattered to by that thread alone, a "shared" grain (pairs in two
// shares: few, since the pairs are in the grains' spatial order) is
// gathered after the pass. Depends on the pair list and the shares only:
// it is planned per rebuild, and again by the pass when the shares moved.
//
// Each shared grain has one slot per pair, in its pair order, so its gather
// reads a few contiguous lines instead of four pair arrays at scattered
// places, half of them just written by the other core (docs/performance.md).
// The shares themselves are the pass's (ParallelPass::partBegin); the plan
// keeps the chunk bounds they gave when it was made.
struct ScatterPlan {
  int threads = 1;                      // 1: the serial pass, nothing shared
  uint64_t shares_version = 0;          // ParallelPass::sharesVersion() of the shares planned for
  std::vector<size_t> part_begin;       // share t is chunks [part_begin[t], part_begin[t + 1])
  std::vector<uint8_t> shared;          // per grain
  // Per pair, in pair order: kGrainIShared | kGrainJShared for the pair's
  // grains that are shared, so that the scatter reads one byte in sequence
  // for each pair and not two flags of scattered grains.
  std::vector<uint8_t> pair_sharing;
  static constexpr uint8_t kGrainIShared = 1, kGrainJShared = 2;
  // pair_sharing's byte for a pair of grains i and j, from `shared`.
  uint8_t sharingOf(uint32_t i, uint32_t j) const {
    return static_cast<uint8_t>((shared[i] ? kGrainIShared : 0) | (shared[j] ? kGrainJShared : 0));
  }
  std::vector<uint32_t> shared_grains;  // ascending
  std::vector<uint32_t> first_slot;     // per grain: where a shared grain's slots begin
  // Written by the passes made with this plan.
  std::vector<SharedForce> slots;
  uint32_t pass = 0;
};
ScatterPlan planScatter(const ContactStore& contacts, size_t grain_count, const ParallelPass& pass);

// computePairForces and, in the same pass, every grain's net force and
// torque, summed in pair order like the gather, so the bits are those of
// computePairForces + gatherGrainForces on any thread count and any shares,
// on the context's kernel. `plan` must be of the current pairs; it is
// planned again here when the pass's shares have moved since. The pass
// writes the plan's slots. The vector kernel reads `records`, packing them
// first unless they are current for the context's step.
PairSums computePairForcesAndScatter(const PairPassContext& context, Grains& grains, ContactStore& contacts,
                                     ScatterPlan& plan, GrainRecordSet& records, ParallelPass& pass);

// Net force and torque of every grain from its pairs' forces, summed in
// pair order: the reference the scatter must match bit for bit.
void gatherGrainForces(const ContactLaw& law, const ContactStore& contacts, Grains& grains, ParallelPass& pass);

}  // namespace grainlog
