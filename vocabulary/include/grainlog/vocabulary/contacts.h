// How the engine, the log and the reanalysis name a contact: its key and
// the meaning of its flags. One home, so that every side reads them alike.
#pragma once

#include <cstdint>

namespace grainlog {

// The ordered id pair (min << 32) | max: it survives any re-ordering of
// grain storage, and sorting by it sorts by (i, j) with i < j.
inline uint64_t contactKey(uint32_t id_a, uint32_t id_b) {
  const uint64_t lo = id_a < id_b ? id_a : id_b;
  const uint64_t hi = id_a < id_b ? id_b : id_a;
  return (lo << 32) | hi;
}
inline uint32_t contactKeyLow(uint64_t key) {
  return static_cast<uint32_t>(key >> 32);
}
inline uint32_t contactKeyHigh(uint64_t key) {
  return static_cast<uint32_t>(key & 0xffffffffu);
}

// Bits of a contact's flags, in snapshots and in the engine's store.
namespace contact_flag {
inline constexpr uint8_t kTouching = 1;   // overlap > 0 this step
inline constexpr uint8_t kSliding = 2;    // on the Coulomb cone this step
inline constexpr uint8_t kSlipOnset = 4;  // sliding now, not sliding (or new) the step before
}  // namespace contact_flag

}  // namespace grainlog
