// The two force phases of a step: evaluate every listed pair (in parallel,
// each pair independently), then gather per grain in a fixed order. Both are
// deterministic whatever the thread count.
#pragma once

#include "grainlog/engine/contact_law.h"
#include "grainlog/engine/contact_store.h"
#include "grainlog/engine/grains.h"
#include "grainlog/engine/periodic_cell.h"
#include "grainlog/engine/stress.h"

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
// the step's affine velocity gradient; writes fn, ft, flags and the force on
// j. `tangential_dt` is the time over which the tangential spring is
// incremented: dt in a step, 0 when forces are only being primed.
PairSums computePairForces(const ContactLaw& law, const Grains& grains, const std::array<double, 2>& h,
                           const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts,
                           int threads);

// One thread's shortcut: computePairForces and, in the same pass, every
// grain's net force and torque, summed in pair order like the gather, so
// the bits are those of computePairForces + gatherGrainForces.
PairSums computePairForcesAndScatter(const ContactLaw& law, Grains& grains, const std::array<double, 2>& h,
                                     const std::array<double, 2>& rate, double tangential_dt,
                                     ContactStore& contacts);

// Net force and torque of every grain from its pairs' forces, summed in
// pair order (the step on several threads).
void gatherGrainForces(const ContactStore& contacts, Grains& grains, int threads);

}  // namespace grainlog
