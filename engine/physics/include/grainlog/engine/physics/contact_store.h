// Contacts as a first-class store: one entry per pair within the neighbour
// list's reach (a potential contact), in contiguous arrays sorted by key.
// The key is the ordered id pair (min << 32) | max, so it survives any
// re-ordering of grain storage. Tangential history (ft, sliding) is carried
// over by key when the neighbour list is rebuilt; a pair whose disks
// separate loses it at once ("contact ended"); a pair not carried over is a
// new potential contact with no history.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grainlog/vocabulary/contacts.h"

namespace grainlog {

// Tangential history of contacts by key, as saved in a packing or state.
struct ContactHistory {
  std::vector<uint64_t> key;  // ascending
  std::vector<double> ft;
  std::vector<uint8_t> flags;
};

struct ContactStore {
  // Identity, rebuilt with the neighbour list. i and j are storage indices.
  std::vector<uint64_t> key;
  std::vector<uint32_t> i, j;
  std::vector<double> damping;  // gamma_n of the pair
  // History, carried by key.
  std::vector<double> ft;
  std::vector<uint8_t> flags;
  // Results of the current step.
  std::vector<double> fn;
  std::vector<double> overlap;           // delta, 0 when not touching
  std::vector<double> force_x, force_y;  // total force on j (the opposite acts on i)
  // Per grain, the pairs it belongs to (compressed rows): entry = 2 * pair + (grain is j).
  std::vector<uint32_t> grain_offset;
  std::vector<uint32_t> grain_entries;

  size_t size() const { return key.size(); }

  // Replaces the pair set by `new_keys` (sorted, with their storage indices),
  // carrying ft and the sliding flag of pairs present before.
  void replacePairs(const std::vector<uint64_t>& new_keys, const std::vector<uint32_t>& new_i,
                    const std::vector<uint32_t>& new_j, size_t grain_count);

  // Sets ft and flags of the listed pairs found in `history` (by key).
  void carryHistory(const std::vector<uint64_t>& from_key, const std::vector<double>& from_ft,
                    const std::vector<uint8_t>& from_flags);
  // Sets fn of the listed pairs found in `from_key`: a restored state's
  // normal forces, which its snapshot records for analysis, so that a state
  // captured before the next step is the snapshot's own.
  void carryNormalForces(const std::vector<uint64_t>& from_key, const std::vector<double>& from_fn);
  ContactHistory history() const;
};

}  // namespace grainlog
