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

// Net force and torque of grain g from its pairs' forces, summed in pair order.
inline void gatherGrainForce(const ContactStore& c, Grains& grains, size_t g) {
  GrainState& s = grains.state;
  const double radius = grains.props.radius[g];
  double fx = 0.0, fy = 0.0, torque = 0.0;
  for (uint32_t e = c.grain_offset[g]; e < c.grain_offset[g + 1]; ++e) {
    const uint32_t entry = c.grain_entries[e];
    const uint32_t p = entry >> 1;
    const double sign = (entry & 1u) ? 1.0 : -1.0;  // the pair's force acts on j, its opposite on i
    fx += sign * c.force_x[p];
    fy += sign * c.force_y[p];
    // Both grains feel torque -a f_t, a = R - delta/2:
    // (-a_j n) x (f_t t) on j, (a_i n) x (-f_t t) on i.
    torque -= (radius - 0.5 * c.overlap[p]) * c.ft[p];
  }
  s.fx[g] = fx;
  s.fy[g] = fy;
  s.torque[g] = torque;
}

// Net force and torque of every grain (the step fuses this with its kick).
void gatherGrainForces(const ContactStore& contacts, Grains& grains, int threads);

}  // namespace grainlog
