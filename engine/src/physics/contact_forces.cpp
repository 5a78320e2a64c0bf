#include "grainlog/engine/physics/contact_forces.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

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
  while (c.grain_entries[e] != entry) ++e;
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
  if (!kSkipShared || !plan->shared[j]) {
    scatter.fx[j] += fx;
    scatter.fy[j] += fy;
    if constexpr (kFriction) scatter.torque[j] -= torque_j;
  } else {
    leaveInSlot(slotOf(c, *plan, j, 2 * static_cast<uint32_t>(p) + 1), fx, fy, torque_j, plan->pass);
  }
  if (!kSkipShared || !plan->shared[i]) {
    scatter.fx[i] -= fx;
    scatter.fy[i] -= fy;
    if constexpr (kFriction) scatter.torque[i] -= torque_i;
  } else {
    leaveInSlot(slotOf(c, *plan, i, 2 * static_cast<uint32_t>(p)), -fx, -fy, torque_i, plan->pass);
  }
}

// One chunk of pairs. kFriction selects the tangential path at compile time:
// a frictionless scene keeps no tangential history at all. With `scatter`,
// each touching pair also adds its force and torques to its two grains;
// with kSkipShared, a grain marked shared in `plan` (another thread's pairs
// reach it too) gets the pair's share in its slot instead, for the gather.
// kProject: contact.tangential_spring = project (contact_law.h).
//
// Real is the arithmetic of the contact itself (Precision). Whatever Real,
// the branch vector comes from double positions, the overlap from a double
// gap (for float: (a^2 - d^2) / (a + d), so that a small overlap between
// two large radii keeps its digits), and the spring, the torques and every
// sum stay double. With Real = double each expression is the plain one.
template <typename Real, bool kFriction, bool kProject, bool kSkipShared>
PairSums evaluateChunk(const ContactLaw& law, const Grains& g, const std::array<double, 2>& h,
                       const std::array<double, 2>& rate, double tangential_dt, ContactStore& c, size_t begin,
                       size_t end, GrainState* scatter, ScatterPlan* plan) {
  constexpr bool kMixed = !std::is_same_v<Real, double>;
  const GrainState& s = g.state;
  const double* radius = g.props.radius.data();
  const Real dt = static_cast<Real>(tangential_dt);
  PairSums sums;
  for (size_t p = begin; p < end; ++p) {
    const uint32_t i = c.i[p], j = c.j[p];
    double dsx = s.sx[j] - s.sx[i];
    double dsy = s.sy[j] - s.sy[i];
    dsx -= std::rint(dsx);
    dsy -= std::rint(dsy);
    const double lx = h[0] * dsx, ly = h[1] * dsy;  // branch vector, i to j (nearest image)
    const double dist2 = lx * lx + ly * ly;
    const double ri = radius[i], rj = radius[j];
    const double contact_distance = ri + rj;
    if (dist2 >= contact_distance * contact_distance) {
      c.flags[p] = 0;  // not touching: the contact, if any, has ended
      c.ft[p] = 0.0;
      c.fn[p] = 0.0;
      c.overlap[p] = 0.0;
      c.force_x[p] = 0.0;
      c.force_y[p] = 0.0;
      continue;
    }
    const Real dist = std::sqrt(static_cast<Real>(dist2));
    const Real nx = static_cast<Real>(lx) / dist, ny = static_cast<Real>(ly) / dist;
    Real overlap_real;
    if constexpr (kMixed)
      overlap_real = static_cast<Real>(contact_distance * contact_distance - dist2) /
                     (static_cast<Real>(contact_distance) + dist);
    else
      overlap_real = contact_distance - dist;
    const double overlap = static_cast<double>(overlap_real);
    // Relative velocity of the contact points: fluctuating + affine (hdot h^-1 l).
    const Real vx = static_cast<Real>(s.ux[j] - s.ux[i] + rate[0] * lx);
    const Real vy = static_cast<Real>(s.uy[j] - s.uy[i] + rate[1] * ly);
    const Real vn = vx * nx + vy * ny;
    const Real damping = static_cast<Real>(c.damping[p]);
    double fn, ft = 0.0;
    uint8_t flags = contact_flag::kTouching;
    if constexpr (kFriction) {
      // Lever arms a = R - s delta (contact_law.h). t = (-n_y, n_x); spins
      // move i's contact point by +omega_i a_i t and j's by -omega_j a_j t.
      const Real vt = -vx * ny + vy * nx -
                      (static_cast<Real>(s.spin[i]) * law.leverArm(static_cast<Real>(ri), overlap_real) +
                       static_cast<Real>(s.spin[j]) * law.leverArm(static_cast<Real>(rj), overlap_real));
      double ft_previous = c.ft[p];
      if constexpr (kProject) {
        // The spring lay along the previous tangent: keep its projection on
        // the new one, a factor n_old . n_new, with the previous branch
        // vector l - dt V (V: the centres' relative velocity of this step).
        if (tangential_dt > 0.0) {
          const Real ox = static_cast<Real>(lx) - dt * vx, oy = static_cast<Real>(ly) - dt * vy;
          ft_previous *= static_cast<double>((ox * nx + oy * ny) / std::sqrt(ox * ox + oy * oy));
        }
      }
      const ContactForce f = law.evaluateIn<Real>(overlap_real, vn, vt, ft_previous, damping, dt);
      fn = f.fn;
      ft = f.ft;
      if (f.sliding) {
        flags |= contact_flag::kSliding;
        ++sums.sliding;
        if (!(c.flags[p] & contact_flag::kSliding)) {
          flags |= contact_flag::kSlipOnset;
          ++sums.slip_onsets;
        }
      }
    } else {
      fn = static_cast<double>(law.evaluateNormal<Real>(overlap_real, vn, damping));
    }
    const double fx = static_cast<double>(static_cast<Real>(fn) * nx - static_cast<Real>(ft) * ny);
    const double fy = static_cast<double>(static_cast<Real>(fn) * ny + static_cast<Real>(ft) * nx);
    c.fn[p] = fn;
    c.ft[p] = ft;
    c.overlap[p] = overlap;
    c.flags[p] = flags;
    c.force_x[p] = fx;
    c.force_y[p] = fy;
    ++sums.touching;
    sums.force_branch.xx += fx * lx;
    sums.force_branch.yy += fy * ly;
    sums.force_branch.xy += 0.5 * (fx * ly + fy * lx);
    sums.max_overlap_ratio = std::max(sums.max_overlap_ratio, overlap / std::min(ri, rj));
    if (scatter) {
      // Frictionless, ft = 0: the torques would stay the +0 they were zeroed to.
      const double torque_j = kFriction ? law.leverArm(rj, overlap) * ft : 0.0;
      const double torque_i = kFriction ? law.leverArm(ri, overlap) * ft : 0.0;
      scatterPair<kFriction, kSkipShared>(c, p, fx, fy, torque_i, torque_j, *scatter, plan);
    }
  }
  return sums;
}

template <typename Real, bool kSkipShared>
PairSums evaluateIn(const ContactLaw& law, const Grains& grains, const std::array<double, 2>& h,
                    const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts, size_t begin,
                    size_t end, GrainState* scatter, ScatterPlan* plan) {
  if (!law.frictional())
    return evaluateChunk<Real, false, false, kSkipShared>(law, grains, h, rate, tangential_dt, contacts, begin, end,
                                                          scatter, plan);
  if (law.projectsSpring())
    return evaluateChunk<Real, true, true, kSkipShared>(law, grains, h, rate, tangential_dt, contacts, begin, end,
                                                        scatter, plan);
  return evaluateChunk<Real, true, false, kSkipShared>(law, grains, h, rate, tangential_dt, contacts, begin, end,
                                                       scatter, plan);
}

// One chunk on the vector kernel (vector_pairs.h), then its touching pairs'
// sums and scatter, in pair order as in evaluateChunk: the same bits.
template <bool kSkipShared>
PairSums evaluateChunkOnVectors(const ContactLaw& law, const std::array<double, 2>& h,
                                const std::array<double, 2>& rate, double tangential_dt, ContactStore& c, size_t begin,
                                size_t end, GrainState* scatter, ScatterPlan& plan) {
  ChunkScatter chunk;
  evaluateChunkVector(law, plan.records, h, rate, tangential_dt, c, begin, end, chunk);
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
  } else if constexpr (kSkipShared) {
    for (size_t k = 0; k < chunk.touching_count; ++k) {
      const size_t q = chunk.touching[k], p = begin + q;
      add_branch(q);
      scatterPair<true, true>(c, p, c.force_x[p], c.force_y[p], chunk.torque_i[q], chunk.torque_j[q], *scatter, &plan);
    }
  } else {
    // scatterPair<true, false> with the arrays' addresses in registers.
    const uint32_t* pair_i = c.i.data() + begin;
    const uint32_t* pair_j = c.j.data() + begin;
    const double* force_x = c.force_x.data() + begin;
    const double* force_y = c.force_y.data() + begin;
    double* grain_fx = scatter->fx.data();
    double* grain_fy = scatter->fy.data();
    double* grain_torque = scatter->torque.data();
    for (size_t k = 0; k < chunk.touching_count; ++k) {
      const size_t q = chunk.touching[k];
      add_branch(q);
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

template <bool kSkipShared>
PairSums evaluateRange(Precision precision, const ContactLaw& law, const Grains& grains, const std::array<double, 2>& h,
                       const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts, size_t begin,
                       size_t end, GrainState* scatter, ScatterPlan* plan, bool on_vectors = false) {
  if (on_vectors)
    return evaluateChunkOnVectors<kSkipShared>(law, h, rate, tangential_dt, contacts, begin, end, scatter, *plan);
  if (precision == Precision::kMixed)
    return evaluateIn<float, kSkipShared>(law, grains, h, rate, tangential_dt, contacts, begin, end, scatter, plan);
  return evaluateIn<double, kSkipShared>(law, grains, h, rate, tangential_dt, contacts, begin, end, scatter, plan);
}

// The share of the plan that holds chunk c.
int partOfChunk(const ScatterPlan& plan, size_t c) {
  return static_cast<int>(std::upper_bound(plan.part_begin.begin(), plan.part_begin.end(), c) -
                          plan.part_begin.begin()) -
         1;
}

void zeroGrainForces(GrainState& s, size_t begin, size_t end) {
  std::fill(s.fx.begin() + begin, s.fx.begin() + end, 0.0);
  std::fill(s.fy.begin() + begin, s.fy.begin() + end, 0.0);
  std::fill(s.torque.begin() + begin, s.torque.begin() + end, 0.0);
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

PairSums scatterOnOneThread(const ContactLaw& law, Grains& grains, const std::array<double, 2>& h,
                            const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts,
                            ScatterPlan& plan, Precision precision, bool on_vectors) {
  zeroGrainForces(grains.state, 0, grains.size());
  if (on_vectors && !plan.records_current) packGrainRecords(grains, 0, grains.size(), plan.records);
  PairSums total;
  for (size_t c = 0, chunks = chunkCount(contacts.size()); c < chunks; ++c) {
    const auto [begin, end] = chunkBounds(c, contacts.size());
    total += evaluateRange<false>(precision, law, grains, h, rate, tangential_dt, contacts, begin, end, &grains.state,
                                  &plan, on_vectors);
  }
  return total;
}

// One job for the team: each member zeroes its share of the grains, then
// evaluates its shares of the pairs and scatters to the grains only its
// pairs reach; after a barrier the shared grains are gathered. Chunk sums
// are folded in chunk order, as on one thread.
PairSums scatterOnThreads(const ContactLaw& law, Grains& grains, const std::array<double, 2>& h,
                          const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts,
                          ScatterPlan& plan, ParallelPass& pass, Precision precision, bool on_vectors) {
  startSlotPass(plan);
  const size_t n = contacts.size();
  const size_t chunks = chunkCount(n);
  const int parts = plan.threads;
  const int members = pass.members();
  std::vector<PairSums> partial(chunks);
  GrainState& s = grains.state;
  auto member_job = [&](int member) {
    // A team smaller than the plan takes several shares per member: the
    // shares, not the team, fix the bits.
    for (int t = member; t < parts; t += members) {
      const size_t first = evenBegin(grains.size(), parts, t), last = evenBegin(grains.size(), parts, t + 1);
      zeroGrainForces(s, first, last);
      if (on_vectors && !plan.records_current) packGrainRecords(grains, first, last, plan.records);
    }
    pass.barrier();
    for (int t = member; t < parts; t += members) {
      const double start = secondsNow();
      for (size_t c = plan.part_begin[t]; c < plan.part_begin[t + 1]; ++c) {
        const auto [begin, end] = chunkBounds(c, n);
        partial[c] = evaluateRange<true>(precision, law, grains, h, rate, tangential_dt, contacts, begin, end, &s,
                                         &plan, on_vectors);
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

bool usesVectorKernel(PairKernel kernel, Precision precision, const ContactLaw& law) {
  return kernel == PairKernel::kVector && precision == Precision::kDouble && vectorKernelCovers(law);
}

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
  return plan;
}

PairSums computePairForces(const ContactLaw& law, const Grains& grains, const std::array<double, 2>& h,
                           const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts,
                           ParallelPass& pass, Precision precision) {
  return pass.reduce<PairSums>(contacts.size(), [&](size_t begin, size_t end) {
    return evaluateRange<false>(precision, law, grains, h, rate, tangential_dt, contacts, begin, end, nullptr, nullptr);
  });
}

PairSums computePairForcesAndScatter(const ContactLaw& law, Grains& grains, const std::array<double, 2>& h,
                                     const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts,
                                     ScatterPlan& plan, ParallelPass& pass, Precision precision, PairKernel kernel) {
  if (plan.shares_version != pass.sharesVersion()) plan = planScatter(contacts, grains.size(), pass);
  const bool on_vectors = usesVectorKernel(kernel, precision, law);
  if (on_vectors) plan.records.resize(grains.size());
  const PairSums sums =
      plan.threads <= 1 || pass.members() <= 1
          ? scatterOnOneThread(law, grains, h, rate, tangential_dt, contacts, plan, precision, on_vectors)
          : scatterOnThreads(law, grains, h, rate, tangential_dt, contacts, plan, pass, precision, on_vectors);
  plan.records_current = false;
  pass.close();
  return sums;
}

void gatherGrainForces(const ContactLaw& law, const ContactStore& c, Grains& grains, ParallelPass& pass) {
  GrainState& s = grains.state;
  const double* radius = grains.props.radius.data();
  pass.forEach(grains.size(), [&](size_t g) { gatherGrain(law, c, radius, s, g); });
}

}  // namespace grainlog
