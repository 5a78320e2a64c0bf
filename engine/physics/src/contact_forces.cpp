#include "grainlog/engine/physics/contact_forces.h"

#include <algorithm>
#include <cmath>

#include "grainlog/vocabulary/assertions.h"
#include "pair_geometry.h"
#include "vector_pairs.h"

namespace grainlog {

PairSums& PairSums::operator+=(const PairSums& o) {
  force_branch += o.force_branch;
  max_overlap_ratio = std::max(max_overlap_ratio, o.max_overlap_ratio);
  touching += o.touching;
  sliding += o.sliding;
  slip_onsets += o.slip_onsets;
  return *this;
}

namespace {

// The slot of shared grain g for the pair whose grain entry is `entry`.
SharedForce& slotOf(const ContactStore& c, ScatterPlan& plan, uint32_t g, uint32_t entry) {
  uint32_t e = c.grain_offset[g];
  while (c.grain_entries[e] != entry) {
    ++e;
    GRAINLOG_ASSERT(e < c.grain_offset[g + 1], "a shared grain's row lists each of its pairs");
  }
  return plan.slots[plan.first_slot[g] + (e - c.grain_offset[g])];
}

void leaveInSlot(SharedForce& slot, double fx, double fy, double torque, uint32_t pass) {
  slot.fx = fx;
  slot.fy = fy;
  slot.torque = torque;
  slot.pass = pass;
}

// Adds touching pair p's force and torques to its two grains: the very
// operations of gatherGrainForces, in the same (pair) order, so the same
// bits (non-touching pairs add zeros there, nothing here). With kSkipShared,
// a grain marked shared in `plan` gets the pair's share in its slot instead.
template <bool kFriction, bool kSkipShared>
void scatterPair(const ContactStore& c, size_t p, double fx, double fy, double torque_i, double torque_j,
                 GrainState& scatter, ScatterPlan* plan) {
  const uint32_t i = c.i[p], j = c.j[p];
  const uint8_t sharing = kSkipShared ? plan->pair_sharing[p] : 0;
  if (!(sharing & ScatterPlan::kGrainJShared)) {
    scatter.fx[j] += fx;
    scatter.fy[j] += fy;
    if constexpr (kFriction) scatter.torque[j] -= torque_j;
  } else {
    leaveInSlot(slotOf(c, *plan, j, 2 * static_cast<uint32_t>(p) + 1), fx, fy, torque_j, plan->pass);
  }
  if (!(sharing & ScatterPlan::kGrainIShared)) {
    scatter.fx[i] -= fx;
    scatter.fy[i] -= fy;
    if constexpr (kFriction) scatter.torque[i] -= torque_i;
  } else {
    leaveInSlot(slotOf(c, *plan, i, 2 * static_cast<uint32_t>(p)), -fx, -fy, torque_i, plan->pass);
  }
}

// One chunk of pairs, one pair at a time (the reference walker; the body of
// a pair is pair_geometry.h's). kFriction selects the tangential path at
// compile time: a frictionless scene keeps no tangential history at all.
// With `scatter`, each touching pair also adds its force and torques to its
// two grains; with kSkipShared, a grain marked shared in `plan` (another
// thread's pairs reach it too) gets the pair's share in its slot instead,
// for the gather. kProject: contact.tangential_spring = project. Real is
// the arithmetic of the contact itself (Precision); positions, the spring,
// the torques and every sum stay double.
template <typename Real, bool kFriction, bool kProject, bool kSkipShared>
PairSums evaluateChunk(const PairPassContext& pass, const Grains& g, ContactStore& c, size_t begin, size_t end,
                       GrainState* scatter, ScatterPlan* plan) {
  const ContactLaw& law = pass.law;
  const GrainState& s = g.state;
  const double* radius = g.props.radius.data();
  auto values = [&](uint32_t k) {
    return GrainValues<double>{s.sx[k], s.sy[k], s.ux[k], s.uy[k], kFriction ? s.spin[k] : 0.0, radius[k]};
  };
  PairSums sums;
  for (size_t p = begin; p < end; ++p) {
    const uint32_t i = c.i[p], j = c.j[p];
    const GrainValues<double> gi = values(i), gj = values(j);
    const PairBranch<double> b = pairBranch(gi, gj, pass.h);
    if (b.dist2 >= b.contact_distance * b.contact_distance) {
      c.flags[p] = 0;  // not touching: the contact, if any, has ended
      c.ft[p] = 0.0;
      c.fn[p] = 0.0;
      c.overlap[p] = 0.0;
      c.force_x[p] = 0.0;
      c.force_y[p] = 0.0;
      continue;
    }
    const PairEvaluation<Real, double> e = evaluateTouchingPair<Real, double, kFriction, kProject>(
        law, gi, gj, b, pass.rate, c.ft[p], static_cast<Real>(c.damping[p]), pass.tangential_dt);
    const double overlap = static_cast<double>(e.overlap);
    uint8_t flags = contact_flag::kTouching;
    if (e.force.sliding) {
      flags |= contact_flag::kSliding;
      ++sums.sliding;
      if (!(c.flags[p] & contact_flag::kSliding)) {
        flags |= contact_flag::kSlipOnset;
        ++sums.slip_onsets;
      }
    }
    const double ft = e.force.ft;
    c.fn[p] = e.force.fn;
    c.ft[p] = ft;
    c.overlap[p] = overlap;
    c.flags[p] = flags;
    c.force_x[p] = e.fx;
    c.force_y[p] = e.fy;
    ++sums.touching;
    sums.force_branch.xx += e.fx * b.lx;
    sums.force_branch.yy += e.fy * b.ly;
    sums.force_branch.xy += 0.5 * (e.fx * b.ly + e.fy * b.lx);
    sums.max_overlap_ratio = std::max(sums.max_overlap_ratio, overlap / std::min(gi.radius, gj.radius));
    if (scatter) {
      // Frictionless, ft = 0: the torques would stay the +0 they were zeroed to.
      const double torque_j = kFriction ? law.leverArm(gj.radius, overlap) * ft : 0.0;
      const double torque_i = kFriction ? law.leverArm(gi.radius, overlap) * ft : 0.0;
      scatterPair<kFriction, kSkipShared>(c, p, e.fx, e.fy, torque_i, torque_j, *scatter, plan);
    }
  }
  return sums;
}

template <typename Real, bool kSkipShared>
PairSums evaluateIn(const PairPassContext& pass, const Grains& grains, ContactStore& contacts, size_t begin, size_t end,
                    GrainState* scatter, ScatterPlan* plan) {
  if (!pass.law.frictional())
    return evaluateChunk<Real, false, false, kSkipShared>(pass, grains, contacts, begin, end, scatter, plan);
  if (pass.law.projectsSpring())
    return evaluateChunk<Real, true, true, kSkipShared>(pass, grains, contacts, begin, end, scatter, plan);
  return evaluateChunk<Real, true, false, kSkipShared>(pass, grains, contacts, begin, end, scatter, plan);
}

// One chunk on the vector kernel (vector_pairs.h), then its touching pairs'
// sums and scatter, in pair order as in evaluateChunk: the same bits.
template <bool kSkipShared>
PairSums evaluateChunkOnVectors(const PairPassContext& pass, const std::vector<GrainRecord>& records, ContactStore& c,
                                size_t begin, size_t end, GrainState* scatter, ScatterPlan* plan) {
  ChunkScatter chunk;
  evaluateChunkVector(pass, records, c, begin, end, chunk);
  PairSums sums;
  sums.touching = static_cast<long>(chunk.touching_count);
  sums.sliding = chunk.sliding;
  sums.slip_onsets = chunk.slip_onsets;
  sums.max_overlap_ratio = chunk.max_overlap_ratio;
  // The force-branch sums in pair order, in whichever loop walks the touching pairs.
  double xx = 0.0, yy = 0.0, xy = 0.0;
  auto add_branch = [&](size_t q) {
    xx += chunk.branch_xx[q];
    yy += chunk.branch_yy[q];
    xy += chunk.branch_xy[q];
  };
  if (!scatter) {
    for (size_t k = 0; k < chunk.touching_count; ++k) add_branch(chunk.touching[k]);
  } else {
    // scatterPair<true, false> with the arrays' addresses in registers; with
    // kSkipShared, a pair that reaches a shared grain (a few in a hundred)
    // takes scatterPair<true, true> instead.
    const uint32_t* pair_i = c.i.data() + begin;
    const uint32_t* pair_j = c.j.data() + begin;
    const double* force_x = c.force_x.data() + begin;
    const double* force_y = c.force_y.data() + begin;
    const uint8_t* sharing = kSkipShared ? plan->pair_sharing.data() + begin : nullptr;
    double* grain_fx = scatter->fx.data();
    double* grain_fy = scatter->fy.data();
    double* grain_torque = scatter->torque.data();
    for (size_t k = 0; k < chunk.touching_count; ++k) {
      const size_t q = chunk.touching[k];
      add_branch(q);
      if (kSkipShared && sharing[q] != 0) {
        scatterPair<true, true>(c, begin + q, force_x[q], force_y[q], chunk.torque_i[q], chunk.torque_j[q], *scatter,
                                plan);
        continue;
      }
      const uint32_t i = pair_i[q], j = pair_j[q];
      const double fx = force_x[q], fy = force_y[q];
      grain_fx[j] += fx;
      grain_fy[j] += fy;
      grain_torque[j] -= chunk.torque_j[q];
      grain_fx[i] -= fx;
      grain_fy[i] -= fy;
      grain_torque[i] -= chunk.torque_i[q];
    }
  }
  sums.force_branch = {xx, yy, xy};
  return sums;
}

// Pairs [begin, end) of one chunk on the pass's kernel: the vector one
// where `records` are given, else the scalar one in the pass's precision.
template <bool kSkipShared>
PairSums evaluateRange(const PairPassContext& pass, const Grains& grains, const std::vector<GrainRecord>* records,
                       ContactStore& contacts, size_t begin, size_t end, GrainState* scatter, ScatterPlan* plan) {
  if (records) return evaluateChunkOnVectors<kSkipShared>(pass, *records, contacts, begin, end, scatter, plan);
  if (pass.precision == Precision::kMixed)
    return evaluateIn<float, kSkipShared>(pass, grains, contacts, begin, end, scatter, plan);
  return evaluateIn<double, kSkipShared>(pass, grains, contacts, begin, end, scatter, plan);
}

// The share of the plan that holds chunk c.
int partOfChunk(const ScatterPlan& plan, size_t c) {
  return static_cast<int>(std::upper_bound(plan.part_begin.begin(), plan.part_begin.end(), c) -
                          plan.part_begin.begin()) -
         1;
}

// Grain g's net force and torque from its pairs' stored forces, in pair order.
void gatherGrain(const ContactLaw& law, const ContactStore& c, const double* radius, GrainState& s, size_t g) {
  double fx = 0.0, fy = 0.0, torque = 0.0;
  for (uint32_t e = c.grain_offset[g]; e < c.grain_offset[g + 1]; ++e) {
    const uint32_t entry = c.grain_entries[e];
    const uint32_t p = entry >> 1;
    const double sign = (entry & 1u) ? 1.0 : -1.0;  // the pair's force acts on j, its opposite on i
    fx += sign * c.force_x[p];
    fy += sign * c.force_y[p];
    // Both grains feel torque -a f_t, a = R - s delta (contact_law.h):
    // (-a_j n) x (f_t t) on j, (a_i n) x (-f_t t) on i.
    torque -= law.leverArm(radius[g], c.overlap[p]) * c.ft[p];
  }
  s.fx[g] = fx;
  s.fy[g] = fy;
  s.torque[g] = torque;
}

// gatherGrain for a shared grain, from its slots: the same terms in the same
// order, less the zeros of the pairs not touching now (a sum that starts at
// +0 never is -0, so adding a zero to it changes no bit).
void gatherSlots(const ContactStore& c, const ScatterPlan& plan, GrainState& s, uint32_t g) {
  double fx = 0.0, fy = 0.0, torque = 0.0;
  const SharedForce* slot = plan.slots.data() + plan.first_slot[g];
  for (uint32_t e = c.grain_offset[g]; e < c.grain_offset[g + 1]; ++e, ++slot) {
    if (slot->pass != plan.pass) continue;
    fx += slot->fx;
    fy += slot->fy;
    torque -= slot->torque;
  }
  s.fx[g] = fx;
  s.fy[g] = fy;
  s.torque[g] = torque;
}

// A new pass number for the slots; when the count wraps, every slot is
// marked old first so that none written 2^32 passes ago looks current.
void startSlotPass(ScatterPlan& plan) {
  if (++plan.pass != 0) return;
  for (SharedForce& slot : plan.slots) slot.pass = 0;
  plan.pass = 1;
}

// The vector kernel's records of the grains [begin, end), packed unless the
// step's drift wrote them.
void packRecordsUnlessCurrent(const PairPassContext& pass, const Grains& grains, GrainRecordSet* records, size_t begin,
                              size_t end) {
  if (records && !records->currentFor(pass.step)) packGrainRecords(grains, begin, end, records->records);
}

PairSums scatterOnOneThread(const PairPassContext& pass, Grains& grains, ContactStore& contacts, ScatterPlan& plan,
                            GrainRecordSet* records) {
  if (!pass.forces_cleared) clearForces(grains.state, 0, grains.size());
  packRecordsUnlessCurrent(pass, grains, records, 0, grains.size());
  const std::vector<GrainRecord>* lanes_from = records ? &records->records : nullptr;
  PairSums total;
  for (size_t c = 0, chunks = chunkCount(contacts.size()); c < chunks; ++c) {
    const auto [begin, end] = chunkBounds(c, contacts.size());
    total += evaluateRange<false>(pass, grains, lanes_from, contacts, begin, end, &grains.state, &plan);
  }
  return total;
}

// One job for the team: unless the step's drift has done it, each member
// zeroes its share of the grains and packs their records, and the members
// meet; then each evaluates its shares of the pairs and scatters to the
// grains only its pairs reach; after a barrier the shared grains are
// gathered. Chunk sums are folded in chunk order, as on one thread.
PairSums scatterOnThreads(const PairPassContext& context, Grains& grains, ContactStore& contacts, ScatterPlan& plan,
                          GrainRecordSet* records, ParallelPass& pass) {
  startSlotPass(plan);
  const std::vector<GrainRecord>* lanes_from = records ? &records->records : nullptr;
  const size_t n = contacts.size();
  const size_t chunks = chunkCount(n);
  const int parts = plan.threads;
  const int members = pass.members();
  std::vector<PairSums> partial(chunks);
  GrainState& s = grains.state;
  // Unless the step's drift has cleared the forces and written the records,
  // the members do so first and meet.
  const bool grains_ready = context.forces_cleared && (!records || records->currentFor(context.step));
  auto member_job = [&](int member) {
    // A team smaller than the plan takes several shares per member: the
    // shares, not the team, fix the bits.
    if (!grains_ready) {
      for (int t = member; t < parts; t += members) {
        const size_t first = evenBegin(grains.size(), parts, t), last = evenBegin(grains.size(), parts, t + 1);
        clearForces(s, first, last);
        packRecordsUnlessCurrent(context, grains, records, first, last);
      }
      pass.barrier();
    }
    for (int t = member; t < parts; t += members) {
      const double start = secondsNow();
      for (size_t c = plan.part_begin[t]; c < plan.part_begin[t + 1]; ++c) {
        const auto [begin, end] = chunkBounds(c, n);
        partial[c] = evaluateRange<true>(context, grains, lanes_from, contacts, begin, end, &s, &plan);
      }
      pass.record(t, plan.part_begin[t + 1] - plan.part_begin[t], secondsNow() - start);
    }
    pass.barrier();
    const size_t shared = plan.shared_grains.size();
    for (size_t k = evenBegin(shared, members, member); k < evenBegin(shared, members, member + 1); ++k)
      gatherSlots(contacts, plan, s, plan.shared_grains[k]);
  };
  pass.run(member_job);
  PairSums total;
  for (const PairSums& p : partial) total += p;
  return total;
}

}  // namespace

ScatterPlan planScatter(const ContactStore& c, size_t grain_count, const ParallelPass& pass) {
  ScatterPlan plan;
  plan.shares_version = pass.sharesVersion();
  if (pass.parts() <= 1 || c.size() <= kParallelMinimum) return plan;
  plan.threads = pass.parts();
  const size_t chunks = chunkCount(c.size());
  for (int t = 0; t <= plan.threads; ++t) plan.part_begin.push_back(pass.partBegin(chunks, t));
  plan.shared.assign(grain_count, 0);
  plan.first_slot.assign(grain_count, 0);
  size_t slots = 0;
  for (size_t g = 0; g < grain_count; ++g) {
    if (c.grain_offset[g] == c.grain_offset[g + 1]) continue;  // no pairs: zeroed, never touched
    const size_t first = c.grain_entries[c.grain_offset[g]] >> 1;
    const size_t last = c.grain_entries[c.grain_offset[g + 1] - 1] >> 1;
    if (partOfChunk(plan, first / kReductionChunk) != partOfChunk(plan, last / kReductionChunk)) {
      plan.shared[g] = 1;
      plan.shared_grains.push_back(static_cast<uint32_t>(g));
      plan.first_slot[g] = static_cast<uint32_t>(slots);
      slots += c.grain_offset[g + 1] - c.grain_offset[g];
    }
  }
  plan.slots.assign(slots, SharedForce{});
  plan.pair_sharing.resize(c.size());
  for (size_t p = 0; p < c.size(); ++p) plan.pair_sharing[p] = plan.sharingOf(c.i[p], c.j[p]);
  return plan;
}

PairSums computePairForces(const PairPassContext& context, const Grains& grains, ContactStore& contacts,
                           ParallelPass& pass) {
  return pass.reduce<PairSums>(contacts.size(), [&](size_t begin, size_t end) {
    return evaluateRange<false>(context, grains, nullptr, contacts, begin, end, nullptr, nullptr);
  });
}

PairSums computePairForcesAndScatter(const PairPassContext& context, Grains& grains, ContactStore& contacts,
                                     ScatterPlan& plan, GrainRecordSet& grain_records, ParallelPass& pass) {
  if (plan.shares_version != pass.sharesVersion()) plan = planScatter(contacts, grains.size(), pass);
  GRAINLOG_ASSERT(plan.threads <= 1 || plan.part_begin.size() == static_cast<size_t>(plan.threads) + 1,
                  "a share's bounds for each of the plan's threads");
  GrainRecordSet* records = context.onVectors() ? &grain_records : nullptr;
  if (records) records->reserveFor(grains.size());
  const PairSums sums = plan.threads <= 1 || pass.members() <= 1
                            ? scatterOnOneThread(context, grains, contacts, plan, records)
                            : scatterOnThreads(context, grains, contacts, plan, records, pass);
  pass.close();
  return sums;
}

void gatherGrainForces(const ContactLaw& law, const ContactStore& c, Grains& grains, ParallelPass& pass) {
  GrainState& s = grains.state;
  const double* radius = grains.props.radius.data();
  pass.forEach(grains.size(), [&](size_t g) { gatherGrain(law, c, radius, s, g); });
}

}  // namespace grainlog
