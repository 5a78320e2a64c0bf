#include "grainlog/engine/contact_forces.h"

#include <algorithm>
#include <cmath>

#include "grainlog/engine/parallel.h"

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

// One chunk of pairs. kFriction selects the tangential path at compile time:
// a frictionless scene keeps no tangential history at all. With `scatter`,
// each touching pair also adds its force and torques to its two grains.
template <bool kFriction>
PairSums evaluateChunk(const ContactLaw& law, const Grains& g, const std::array<double, 2>& h,
                       const std::array<double, 2>& rate, double tangential_dt, ContactStore& c, size_t begin,
                       size_t end, GrainState* scatter) {
  const GrainState& s = g.state;
  const double* radius = g.props.radius.data();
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
    const double dist = std::sqrt(dist2);
    const double nx = lx / dist, ny = ly / dist;
    const double overlap = contact_distance - dist;
    // Relative velocity of the contact points: fluctuating + affine (hdot h^-1 l).
    const double vx = s.ux[j] - s.ux[i] + rate[0] * lx;
    const double vy = s.uy[j] - s.uy[i] + rate[1] * ly;
    const double vn = vx * nx + vy * ny;
    double fn, ft = 0.0;
    uint8_t flags = contact_flag::kTouching;
    if constexpr (kFriction) {
      // The contact point sits mid-overlap, at lever arms a = R - delta/2
      // from both centres (a_i + a_j = |l|), so that each contact conserves
      // angular momentum exactly. t = (-n_y, n_x); spins move i's contact
      // point by +omega_i a_i t and j's by -omega_j a_j t.
      const double half_overlap = 0.5 * overlap;
      const double vt = -vx * ny + vy * nx - (s.spin[i] * (ri - half_overlap) + s.spin[j] * (rj - half_overlap));
      const ContactForce f = law.evaluate(overlap, vn, vt, c.ft[p], c.damping[p], tangential_dt);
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
      fn = law.evaluateNormal(overlap, vn, c.damping[p]);
    }
    const double fx = fn * nx - ft * ny;
    const double fy = fn * ny + ft * nx;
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
      // The very operations of gatherGrainForces, in the same (pair) order:
      // the same bits. Non-touching pairs add zeros there, nothing here.
      scatter->fx[j] += fx;
      scatter->fy[j] += fy;
      scatter->fx[i] -= fx;
      scatter->fy[i] -= fy;
      scatter->torque[i] -= (ri - 0.5 * overlap) * ft;
      scatter->torque[j] -= (rj - 0.5 * overlap) * ft;
    }
  }
  return sums;
}

PairSums evaluateAll(const ContactLaw& law, const Grains& grains, const std::array<double, 2>& h,
                     const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts, int threads,
                     GrainState* scatter) {
  return chunkedReduce<PairSums>(contacts.size(), threads, [&](size_t begin, size_t end) {
    return law.frictional()
               ? evaluateChunk<true>(law, grains, h, rate, tangential_dt, contacts, begin, end, scatter)
               : evaluateChunk<false>(law, grains, h, rate, tangential_dt, contacts, begin, end, scatter);
  });
}

}  // namespace

PairSums computePairForces(const ContactLaw& law, const Grains& grains, const std::array<double, 2>& h,
                           const std::array<double, 2>& rate, double tangential_dt, ContactStore& contacts,
                           int threads) {
  return evaluateAll(law, grains, h, rate, tangential_dt, contacts, threads, nullptr);
}

PairSums computePairForcesAndScatter(const ContactLaw& law, Grains& grains, const std::array<double, 2>& h,
                                     const std::array<double, 2>& rate, double tangential_dt,
                                     ContactStore& contacts) {
  GrainState& s = grains.state;
  std::fill(s.fx.begin(), s.fx.end(), 0.0);
  std::fill(s.fy.begin(), s.fy.end(), 0.0);
  std::fill(s.torque.begin(), s.torque.end(), 0.0);
  return evaluateAll(law, grains, h, rate, tangential_dt, contacts, 1, &s);
}

void gatherGrainForces(const ContactStore& c, Grains& grains, int threads) {
  GrainState& s = grains.state;
  const double* radius = grains.props.radius.data();
  parallelFor(grains.size(), threads, [&](size_t g) {
    double fx = 0.0, fy = 0.0, torque = 0.0;
    for (uint32_t e = c.grain_offset[g]; e < c.grain_offset[g + 1]; ++e) {
      const uint32_t entry = c.grain_entries[e];
      const uint32_t p = entry >> 1;
      const double sign = (entry & 1u) ? 1.0 : -1.0;  // the pair's force acts on j, its opposite on i
      fx += sign * c.force_x[p];
      fy += sign * c.force_y[p];
      // Both grains feel torque -a f_t, a = R - delta/2:
      // (-a_j n) x (f_t t) on j, (a_i n) x (-f_t t) on i.
      torque -= (radius[g] - 0.5 * c.overlap[p]) * c.ft[p];
    }
    s.fx[g] = fx;
    s.fy[g] = fy;
    s.torque[g] = torque;
  });
}

}  // namespace grainlog
