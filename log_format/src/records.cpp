#include "grainlog/log_format/records.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "compressed_section.h"
#include "grainlog/log_format/byte_codec.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/vocabulary/contacts.h"

namespace grainlog::log {
namespace {

constexpr uint64_t kFtNegative = 1, kFtExplicit = 2;

// The same bits as another type of the same size (float <-> uint32_t, ...).
template <typename To, typename From>
To bitCast(const From& from) {
  static_assert(sizeof(To) == sizeof(From), "bitCast needs types of one size");
  To to;
  std::memcpy(&to, &from, sizeof to);
  return to;
}

uint32_t bitsOf(float v) {
  return bitCast<uint32_t>(v);
}
float floatOf(uint32_t b) {
  return bitCast<float>(b);
}

// A running sum of decoded deltas; a damaged or hostile payload must not
// overflow it (undefined behaviour), it is refused.
int64_t checkedSum(int64_t sum, int64_t delta, const std::string& where, const char* what) {
  int64_t result;
  if (__builtin_add_overflow(sum, delta, &result)) throw FormatError(where + ": " + what + " out of range");
  return result;
}

}  // namespace

float roundForce(float force, int force_mantissa_bits) {
  if (force_mantissa_bits >= kExactForceBits || !std::isfinite(force)) return force;
  const int drop = kExactForceBits - std::max(force_mantissa_bits, 0);
  uint32_t bits = bitsOf(force);
  bits += 1u << (drop - 1);  // half an ulp of the kept precision: round to nearest
  bits &= ~((1u << drop) - 1u);
  return floatOf(bits);
}

namespace {

// Contacts at the Coulomb limit chatter: most onsets in a block repeat a
// pair seen a few onsets before. Pairs are therefore coded by their rank in
// a move-to-front list of the block's recent pairs (one byte), and a
// repeat's fn by its bits XOR the pair's previous fn (mostly zero bytes).
constexpr size_t kRecentPairs = 64;

struct RecentPair {
  uint64_t key;
  uint32_t fn_bits;
};

class RecentPairs {
 public:
  // Rank of `key` (0 most recent), or -1.
  int find(uint64_t key) const {
    for (size_t r = 0; r < list_.size(); ++r)
      if (list_[r].key == key) return static_cast<int>(r);
    return -1;
  }
  const RecentPair& at(int rank) const { return list_[static_cast<size_t>(rank)]; }
  // Moves the pair to the front (inserting it if new) with its latest fn.
  void touch(int rank, uint64_t key, uint32_t fn_bits) {
    if (rank >= 0) list_.erase(list_.begin() + rank);
    list_.insert(list_.begin(), RecentPair{key, fn_bits});
    if (list_.size() > kRecentPairs) list_.pop_back();
  }

 private:
  std::vector<RecentPair> list_;
};

}  // namespace

std::vector<uint8_t> encodeSlipEvents(const std::vector<SlipEvent>& events, int64_t first_step, double mu,
                                      int force_mantissa_bits) {
  if (force_mantissa_bits < 0 || force_mantissa_bits > kExactForceBits)
    throw FormatError("slip event force precision must be 0..23 mantissa bits");
  ByteWriter w;
  w.putF64(mu);
  w.putU8(static_cast<uint8_t>(force_mantissa_bits));
  w.putVarint(events.size());
  int64_t step = first_step;
  for (const SlipEvent& e : events) {
    if (e.step < step) throw FormatError("slip events out of step order");
    w.putVarint(static_cast<uint64_t>(e.step - step));
    step = e.step;
  }
  RecentPairs recent;
  std::vector<uint32_t> fn_code;
  std::vector<float> explicit_ft;
  fn_code.reserve(events.size());
  uint32_t previous_fn = 0;
  int64_t previous_new_i = 0;
  for (const SlipEvent& e : events) {
    if (e.j <= e.i) throw FormatError("slip event with grain ids not in (lower, higher) order");
    uint64_t flags = std::signbit(e.ft) ? kFtNegative : 0;
    if (std::fabs(e.ft) != static_cast<float>(mu * e.fn)) {
      flags |= kFtExplicit;
      explicit_ft.push_back(roundForce(e.ft, force_mantissa_bits));
    }
    const uint32_t fn_bits = bitsOf(roundForce(e.fn, force_mantissa_bits));
    const uint64_t key = contactKey(e.i, e.j);  // i < j: (i << 32) | j
    const int rank = recent.find(key);
    if (rank >= 0) {
      w.putVarint((static_cast<uint64_t>(rank + 1) << 2) | flags);
      fn_code.push_back(fn_bits ^ recent.at(rank).fn_bits);
    } else {
      w.putVarint(flags);
      w.putSigned(static_cast<int64_t>(e.i) - previous_new_i);
      w.putVarint(e.j - e.i);
      previous_new_i = e.i;
      fn_code.push_back(fn_bits ^ previous_fn);
    }
    recent.touch(rank, key, fn_bits);
    previous_fn = fn_bits;
  }
  for (int plane = 0; plane < 4; ++plane)
    for (uint32_t b : fn_code) w.putU8(static_cast<uint8_t>(b >> (8 * plane)));
  for (float ft : explicit_ft) w.putF32(ft);
  return std::move(w.bytes());
}

std::vector<SlipEvent> decodeSlipEvents(const std::vector<uint8_t>& payload, int64_t first_step,
                                        const std::string& where) {
  ByteReader r(payload, where);
  const double mu = r.getF64();
  if (r.getU8() > kExactForceBits) throw FormatError(where + ": slip event force precision out of range");
  const uint64_t n = r.getVarint();
  if (n > payload.size()) throw FormatError(where + ": slip event count exceeds the block");
  std::vector<SlipEvent> events(n);
  int64_t step = first_step;
  for (SlipEvent& e : events) {
    const uint64_t delta = r.getVarint();
    if (delta > (uint64_t{1} << 62)) throw FormatError(where + ": slip event step out of range");
    e.step = step = checkedSum(step, static_cast<int64_t>(delta), where, "slip event step");
  }
  // Pairs: a rank in the recent list, or a new pair in full.
  std::vector<uint64_t> flags(n);
  std::vector<int> rank_of(n);
  std::vector<uint64_t> keys(n);
  {
    std::vector<uint64_t> recent;  // keys only; fn is resolved below
    int64_t previous_new_i = 0;
    for (size_t k = 0; k < n; ++k) {
      const uint64_t code = r.getVarint();
      flags[k] = code & 3;
      const uint64_t rank_plus_one = code >> 2;
      uint64_t key = 0;
      if (rank_plus_one > 0) {
        if (rank_plus_one > recent.size()) throw FormatError(where + ": slip event refers to an unknown pair");
        key = recent[rank_plus_one - 1];
        recent.erase(recent.begin() + static_cast<long>(rank_plus_one - 1));
      } else {
        const int64_t i = previous_new_i + r.getSigned();
        const uint64_t gap = r.getVarint();
        if (i < 0 || i > UINT32_MAX || gap == 0 || static_cast<uint64_t>(i) + gap > UINT32_MAX)
          throw FormatError(where + ": slip event grain id out of range");
        previous_new_i = i;
        key = contactKey(static_cast<uint32_t>(i), static_cast<uint32_t>(i + static_cast<int64_t>(gap)));
      }
      rank_of[k] = static_cast<int>(rank_plus_one) - 1;
      keys[k] = key;
      recent.insert(recent.begin(), key);
      if (recent.size() > kRecentPairs) recent.pop_back();
    }
  }
  std::vector<uint32_t> fn_code(n, 0);
  for (int plane = 0; plane < 4; ++plane)
    for (size_t k = 0; k < n; ++k) fn_code[k] |= static_cast<uint32_t>(r.getU8()) << (8 * plane);
  RecentPairs recent;
  uint32_t previous_fn = 0;
  for (size_t k = 0; k < n; ++k) {
    SlipEvent& e = events[k];
    e.i = contactKeyLow(keys[k]);
    e.j = contactKeyHigh(keys[k]);
    const int rank = rank_of[k];
    const uint32_t fn_bits = fn_code[k] ^ (rank >= 0 ? recent.at(rank).fn_bits : previous_fn);
    recent.touch(rank, keys[k], fn_bits);
    previous_fn = fn_bits;
    e.fn = floatOf(fn_bits);
    const float on_cone = static_cast<float>(mu * e.fn);
    e.ft = (flags[k] & kFtExplicit) ? r.getF32() : ((flags[k] & kFtNegative) ? -on_cone : on_cone);
  }
  return events;
}

namespace {

// The float64 columns of a macro row, in stream order (vocabulary/macro_row.h).
const std::array<double MacroRow::*, kMacroRealColumns> kStreamReals = [] {
  std::array<double MacroRow::*, kMacroRealColumns> reals{};
  size_t k = 0;
  for (const MacroColumn& c : kMacroColumns)
    if (c.real) reals.at(k++) = c.real;
  return reals;
}();

}  // namespace

RunPhase phaseNamed(const std::string& word, const std::string& where) {
  if (const std::optional<RunPhase> phase = valueOf(kPhaseWords, word)) return *phase;
  throw FormatError(where + ": phase '" + word + "' is none of " + wordList(kPhaseWords));
}

std::vector<uint8_t> encodeMacro(const std::vector<MacroRow>& rows) {
  // Column by column; each value XOR the row before, so that what changes
  // slowly (sign, exponent, leading digits) becomes zero bytes.
  ByteWriter w;
  w.putVarint(rows.size());
  int64_t previous_step = 0, previous_contacts = 0;
  for (const MacroRow& m : rows) {
    w.putSigned(m.step - previous_step);
    previous_step = m.step;
  }
  for (double MacroRow::*column : kStreamReals) {
    uint64_t previous = 0;
    for (const MacroRow& m : rows) {
      const uint64_t b = bitCast<uint64_t>(m.*column);
      w.putU64(b ^ previous);
      previous = b;
    }
  }
  for (const MacroRow& m : rows) {
    w.putSigned(m.contacts - previous_contacts);
    previous_contacts = m.contacts;
  }
  for (const MacroRow& m : rows) w.putString(nameOf(kPhaseWords, m.phase));
  return std::move(w.bytes());
}

std::vector<MacroRow> decodeMacro(const std::vector<uint8_t>& payload, const std::string& where) {
  ByteReader r(payload, where);
  const uint64_t n = r.getVarint();
  if (n > payload.size()) throw FormatError(where + ": macro row count exceeds the block");
  std::vector<MacroRow> rows(n);
  int64_t step = 0, contacts = 0;
  for (MacroRow& m : rows) m.step = step = checkedSum(step, r.getSigned(), where, "macro step");
  for (double MacroRow::*column : kStreamReals) {
    uint64_t previous = 0;
    for (MacroRow& m : rows) {
      previous ^= r.getU64();
      m.*column = bitCast<double>(previous);
    }
  }
  for (MacroRow& m : rows) m.contacts = contacts = checkedSum(contacts, r.getSigned(), where, "macro contact count");
  for (MacroRow& m : rows) m.phase = phaseNamed(r.getString(), where);
  return rows;
}

std::vector<uint8_t> encodeInterval(const std::vector<SlipEvent>& events, int64_t first_step, double mu,
                                    int force_mantissa_bits, const std::vector<MacroRow>& macro) {
  ByteWriter w;
  putCompressedSection(w, encodeSlipEvents(events, first_step, mu, force_mantissa_bits));
  putCompressedSection(w, encodeMacro(macro));
  return std::move(w.bytes());
}

IntervalRecord decodeInterval(const std::vector<uint8_t>& payload, int64_t first_step, int64_t last_step,
                              const std::string& where) {
  ByteReader r(payload, where);
  IntervalRecord out;
  out.events = decodeSlipEvents(getCompressedSection(r, out.event_bytes, where), first_step, where);
  out.macro = decodeMacro(getCompressedSection(r, out.macro_bytes, where), where);
  if (r.remaining() != 0) throw FormatError(where + ": bytes after the block's sections");
  if (!out.events.empty() && out.events.back().step > last_step)
    throw FormatError(where + ": slip event at step " + std::to_string(out.events.back().step) +
                      " past the block's last step " + std::to_string(last_step));
  return out;
}

}  // namespace grainlog::log
