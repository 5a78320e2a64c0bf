#include "validation.h"

#include <algorithm>
#include <unordered_set>

#include "grainlog/engine/runtime/reduction_chunks.h"
#include "grainlog/vocabulary/contacts.h"

namespace grainlog {
namespace {

std::string at(const char* what, size_t index) {
  return std::string(what) + " at " + std::to_string(index);
}

// The share of chunk c in the plan's partition.
int shareOf(const ScatterPlan& plan, size_t chunk) {
  return static_cast<int>(std::upper_bound(plan.part_begin.begin(), plan.part_begin.end(), chunk) -
                          plan.part_begin.begin()) -
         1;
}

}  // namespace

std::string contactStoreProblem(const ContactStore& c, const Grains& grains) {
  const size_t n = c.size(), grain_count = grains.size();
  for (size_t size : {c.i.size(), c.j.size(), c.damping.size(), c.ft.size(), c.flags.size(), c.fn.size(),
                      c.overlap.size(), c.force_x.size(), c.force_y.size()})
    if (size != n)
      return "a per-pair array of " + std::to_string(size) + " entries for " + std::to_string(n) + " pairs";
  for (size_t p = 0; p < n; ++p) {
    if (c.i[p] >= grain_count || c.j[p] >= grain_count || c.i[p] == c.j[p]) return at("a pair's grains", p);
    if (c.key[p] != contactKey(grains.props.id[c.i[p]], grains.props.id[c.j[p]])) return at("a key not its grains'", p);
    if (p > 0 && !(c.key[p - 1] < c.key[p])) return at("keys out of order", p);
  }
  if (c.grain_offset.size() != grain_count + 1 || c.grain_entries.size() != 2 * n)
    return "grain rows of the wrong size";
  for (size_t g = 0; g < grain_count; ++g) {
    for (uint32_t e = c.grain_offset[g]; e < c.grain_offset[g + 1]; ++e) {
      const uint32_t entry = c.grain_entries[e], p = entry >> 1;
      if (p >= n || ((entry & 1u) ? c.j[p] : c.i[p]) != g) return at("a grain row listing another grain's pair", g);
      if (e > c.grain_offset[g] && !(c.grain_entries[e - 1] >> 1 < p)) return at("a grain row out of order", g);
    }
    if (c.grain_offset[g + 1] < c.grain_offset[g]) return at("grain rows out of order", g);
  }
  return {};
}

std::string grainProblem(const Grains& grains) {
  const size_t n = grains.size();
  const GrainState& s = grains.state;
  for (size_t size : {grains.props.id.size(), grains.props.mass.size(), grains.props.inv_mass.size(),
                      grains.props.inv_inertia.size(), s.sx.size(), s.sy.size(), s.image_x.size(), s.image_y.size(),
                      s.ux.size(), s.uy.size(), s.spin.size(), s.fx.size(), s.fy.size(), s.torque.size()})
    if (size != n)
      return "a per-grain array of " + std::to_string(size) + " entries for " + std::to_string(n) + " grains";
  std::unordered_set<uint32_t> seen;
  for (size_t k = 0; k < n; ++k)
    if (!seen.insert(grains.props.id[k]).second) return at("a grain id used twice", k);
  return {};
}

std::string scatterPlanProblem(const ScatterPlan& plan, const ContactStore& c, size_t grain_count) {
  if (plan.threads <= 1) return {};
  const size_t chunks = chunkCount(c.size());
  if (plan.part_begin.size() != static_cast<size_t>(plan.threads) + 1 || plan.part_begin.front() != 0 ||
      plan.part_begin.back() != chunks || !std::is_sorted(plan.part_begin.begin(), plan.part_begin.end()))
    return "the shares do not cover the chunks in order";
  if (plan.shared.size() != grain_count) return "a shared flag per grain is missing";
  size_t slots = 0;
  for (size_t g = 0; g < grain_count; ++g) {
    bool spans = false;
    if (c.grain_offset[g] != c.grain_offset[g + 1]) {
      const size_t first = c.grain_entries[c.grain_offset[g]] >> 1;
      const size_t last = c.grain_entries[c.grain_offset[g + 1] - 1] >> 1;
      spans = shareOf(plan, first / kReductionChunk) != shareOf(plan, last / kReductionChunk);
    }
    if (spans != (plan.shared[g] != 0)) return at("a grain's shared flag", g);
    if (spans) {
      if (plan.first_slot[g] != slots) return at("a shared grain's slots", g);
      slots += c.grain_offset[g + 1] - c.grain_offset[g];
    }
  }
  if (slots != plan.slots.size()) return "slots for grains that are not shared";
  if (plan.pair_sharing.size() != c.size()) return "a sharing flag per pair is missing";
  for (size_t p = 0; p < c.size(); ++p)
    if (plan.pair_sharing[p] != plan.sharingOf(c.i[p], c.j[p])) return at("a pair's sharing flags", p);
  return {};
}

}  // namespace grainlog
