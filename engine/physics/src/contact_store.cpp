#include "grainlog/engine/physics/contact_store.h"

#include "grainlog/vocabulary/assertions.h"

namespace grainlog {
namespace {

void buildGrainRows(ContactStore& store, size_t grain_count) {
  store.grain_offset.assign(grain_count + 1, 0);
  for (size_t p = 0; p < store.size(); ++p) {
    ++store.grain_offset[store.i[p] + 1];
    ++store.grain_offset[store.j[p] + 1];
  }
  for (size_t g = 0; g < grain_count; ++g) store.grain_offset[g + 1] += store.grain_offset[g];
  store.grain_entries.resize(2 * store.size());
  std::vector<uint32_t> cursor(store.grain_offset.begin(), store.grain_offset.end() - 1);
  // Pairs are visited in order, so each grain's row lists its pairs in
  // ascending pair order: the gather sums in a fixed order.
  for (size_t p = 0; p < store.size(); ++p) {
    store.grain_entries[cursor[store.i[p]]++] = static_cast<uint32_t>(2 * p);
    store.grain_entries[cursor[store.j[p]]++] = static_cast<uint32_t>(2 * p + 1);
  }
}

}  // namespace

void ContactStore::replacePairs(const std::vector<uint64_t>& new_keys, const std::vector<uint32_t>& new_i,
                                const std::vector<uint32_t>& new_j, size_t grain_count) {
  const size_t n = new_keys.size();
  GRAINLOG_ASSERT(new_i.size() == n && new_j.size() == n, "each new pair has its two grains");
  std::vector<uint64_t> old_key = std::move(key);
  std::vector<double> old_ft = std::move(ft);
  std::vector<uint8_t> old_flags = std::move(flags);
  key = new_keys;
  i = new_i;
  j = new_j;
  ft.assign(n, 0.0);
  flags.assign(n, 0);
  carryHistory(old_key, old_ft, old_flags);
  damping.assign(n, 0.0);
  fn.assign(n, 0.0);
  overlap.assign(n, 0.0);
  force_x.assign(n, 0.0);
  force_y.assign(n, 0.0);
  buildGrainRows(*this, grain_count);
}

void ContactStore::carryHistory(const std::vector<uint64_t>& from_key, const std::vector<double>& from_ft,
                                const std::vector<uint8_t>& from_flags) {
  // Both key lists are sorted: one merge pass.
  size_t from = 0;
  for (size_t p = 0; p < key.size(); ++p) {
    while (from < from_key.size() && from_key[from] < key[p]) ++from;
    if (from < from_key.size() && from_key[from] == key[p]) {
      ft[p] = from_ft[from];
      flags[p] = from_flags[from];
    }
  }
}

void ContactStore::carryNormalForces(const std::vector<uint64_t>& from_key, const std::vector<double>& from_fn) {
  size_t from = 0;
  for (size_t p = 0; p < key.size() && from_fn.size() == from_key.size(); ++p) {
    while (from < from_key.size() && from_key[from] < key[p]) ++from;
    if (from < from_key.size() && from_key[from] == key[p]) fn[p] = from_fn[from];
  }
}

ContactHistory ContactStore::history() const {
  ContactHistory h;
  for (size_t p = 0; p < size(); ++p) {
    if (!(flags[p] & contact_flag::kTouching)) continue;  // only contacts carry history
    h.key.push_back(key[p]);
    h.ft.push_back(ft[p]);
    h.flags.push_back(flags[p]);
  }
  return h;
}

}  // namespace grainlog
