// The records of the run log's stream, as plain data, and their encodings.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "grainlog/vocabulary/macro_row.h"

namespace grainlog::log {

// A contact that went from stuck (or new) to sliding during `step`. At onset
// the tangential force sits on the Coulomb cone, ft = +-mu fn.
struct SlipEvent {
  int64_t step = 0;
  uint32_t i = 0, j = 0;  // grain ids, i < j
  float fn = 0.0f;
  float ft = 0.0f;
};

// A slip onset's fields, in SlipEvent's order: the columns `grainlog-reanalyze
// events` prints and the Python package's (python/tests/test_schema.py).
inline constexpr std::array<const char*, 5> kSlipEventFields{{"step", "i", "j", "fn", "ft"}};

// Slip events, sorted by (step, i, j), steps within [first_step, ...]:
// column-wise (step deltas; pairs as a rank among the recent pairs or in
// full, with the sign of ft; fn as byte planes) so that the block
// compressor finds the regularities (log_format/FORMAT.md). ft is stored
// only when it is off the cone +-mu fn (mu is in the payload).
// Forces keep `force_mantissa_bits` of float32's 23 mantissa bits (rounded
// to nearest; 23 stores them exactly, 10 is float16's precision, a
// relative error below 2^-11): the dropped bits are zeros, which the
// compressor removes.
inline constexpr int kExactForceBits = 23;
std::vector<uint8_t> encodeSlipEvents(const std::vector<SlipEvent>& events, int64_t first_step, double mu,
                                      int force_mantissa_bits = kExactForceBits);
// The value a force is stored as.
float roundForce(float force, int force_mantissa_bits);
std::vector<SlipEvent> decodeSlipEvents(const std::vector<uint8_t>& payload, int64_t first_step,
                                        const std::string& where);

// The phase a record's word names; FormatError naming `where` for any
// other word.
RunPhase phaseNamed(const std::string& word, const std::string& where);

std::vector<uint8_t> encodeMacro(const std::vector<MacroRow>& rows);
std::vector<MacroRow> decodeMacro(const std::vector<uint8_t>& payload, const std::string& where);

// What one stream block holds: the slip onsets of its steps and the macro
// samples taken in them, each section compressed on its own.
struct IntervalRecord {
  std::vector<SlipEvent> events;
  std::vector<MacroRow> macro;
  size_t event_bytes = 0, macro_bytes = 0;  // stored size of each section in the payload
};

std::vector<uint8_t> encodeInterval(const std::vector<SlipEvent>& events, int64_t first_step, double mu,
                                    int force_mantissa_bits, const std::vector<MacroRow>& macro);
// Throws FormatError unless every event lies in [first_step, last_step].
IntervalRecord decodeInterval(const std::vector<uint8_t>& payload, int64_t first_step, int64_t last_step,
                              const std::string& where);

}  // namespace grainlog::log
