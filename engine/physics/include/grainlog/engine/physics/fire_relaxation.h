// FIRE's velocity steering (Bitzek et al., PRL 97, 170201, 2006) for a
// relaxation at a held stress: after each step, with P the power of the
// forces on the grains and the cell's stress-controlled sides,
//   P > 0:  u <- (1 - alpha) u + alpha |u| F / |F|   (the grains)
//   P <= 0: u <- 0, hdot <- 0                        (grains and cell)
// so that no motion carries the state uphill: the slow modes that contact
// damping barely touches stop at the first turn instead of ringing for
// hundreds of periods. It steers only a packing near force balance (the
// sum of |net force| over the grains at most max_force_ratio times the sum
// of the touching pairs' normal forces; about z/2 times the mean |F| over
// the mean f_n): a packing still rearranging keeps its own dynamics. The
// time step and alpha stay fixed, so the rule holds no state of its own and
// a run resumed from a snapshot steers as the uninterrupted one
// (docs/model.md, "Protocols").
#pragma once

#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/engine/runtime/parallel_pass.h"

namespace grainlog {

struct FireSteering {
  double alpha = 0.0;            // 0: off
  double max_force_ratio = 0.0;  // steers while sum |F| / sum f_n is at most this

  bool on() const { return alpha > 0.0; }
};

enum class Steered { kNo, kTurned, kFrozen };

// Steers the grains' velocities and the cell's rates as above, if
// `steering` is on and the packing is near force balance. The sums are
// reductions in chunk order: the same bits on any thread count.
Steered steerByFire(const FireSteering& steering, Grains& grains, PeriodicCell& cell, const ContactStore& contacts,
                    ParallelPass& pass);

}  // namespace grainlog
