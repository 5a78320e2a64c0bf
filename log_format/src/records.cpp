#include "grainlog/log_format/records.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "grainlog/log_format/byte_codec.h"
#include "grainlog/log_format/format_error.h"

namespace grainlog::log {
namespace {

constexpr uint64_t kFtNegative = 1, kFtExplicit = 2;

uint32_t bitsOf(float v) {
  uint32_t b;
  std::memcpy(&b, &v, 4);
  return b;
}

float floatOf(uint32_t b) {
  float v;
  std::memcpy(&v, &b, 4);
  return v;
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
    w.putVarint(static_cast<uint64_t>(e.step - step));
    step = e.step;
  }
  int64_t previous_i = 0;
  for (const SlipEvent& e : events) {
    w.putSigned(static_cast<int64_t>(e.i) - previous_i);
    previous_i = e.i;
  }
  std::vector<float> explicit_ft;
  std::vector<uint32_t> fn_bits;
  fn_bits.reserve(events.size());
  for (const SlipEvent& e : events) {
    if (e.j <= e.i) throw FormatError("slip event with grain ids not in (lower, higher) order");
    uint64_t flags = std::signbit(e.ft) ? kFtNegative : 0;
    if (std::fabs(e.ft) != static_cast<float>(mu * e.fn)) {
      flags |= kFtExplicit;
      explicit_ft.push_back(roundForce(e.ft, force_mantissa_bits));
    }
    w.putVarint((static_cast<uint64_t>(e.j - e.i) << 2) | flags);
    fn_bits.push_back(bitsOf(roundForce(e.fn, force_mantissa_bits)));
  }
  for (int plane = 0; plane < 4; ++plane)
    for (uint32_t b : fn_bits) w.putU8(static_cast<uint8_t>(b >> (8 * plane)));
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
  for (SlipEvent& e : events) e.step = step += static_cast<int64_t>(r.getVarint());
  int64_t i = 0;
  for (SlipEvent& e : events) {
    i += r.getSigned();
    if (i < 0 || i > UINT32_MAX) throw FormatError(where + ": slip event grain id out of range");
    e.i = static_cast<uint32_t>(i);
  }
  std::vector<uint64_t> flags(n);
  for (size_t k = 0; k < n; ++k) {
    const uint64_t code = r.getVarint();
    const uint64_t j = events[k].i + (code >> 2);
    if (j > UINT32_MAX) throw FormatError(where + ": slip event grain id out of range");
    events[k].j = static_cast<uint32_t>(j);
    flags[k] = code & 3;
  }
  std::vector<uint32_t> bits(n, 0);
  for (int plane = 0; plane < 4; ++plane)
    for (size_t k = 0; k < n; ++k) bits[k] |= static_cast<uint32_t>(r.getU8()) << (8 * plane);
  for (size_t k = 0; k < n; ++k) {
    events[k].fn = floatOf(bits[k]);
    const float on_cone = static_cast<float>(mu * events[k].fn);
    events[k].ft = (flags[k] & kFtExplicit) ? r.getF32() : ((flags[k] & kFtNegative) ? -on_cone : on_cone);
  }
  return events;
}

std::vector<uint8_t> encodeMacro(const std::vector<MacroRecord>& rows) {
  ByteWriter w;
  w.putVarint(rows.size());
  for (const MacroRecord& m : rows) {
    w.putI64(m.step);
    for (double v : {m.time, m.sigma_xx, m.sigma_yy, m.sigma_xy, m.tau, m.eps1, m.dS_S0, m.inertial_number, m.phi,
                     m.z_star, m.rattler_fraction, m.sliding_fraction, m.kinetic_energy})
      w.putF64(v);
    w.putI64(m.contacts);
    w.putString(m.phase);
  }
  return std::move(w.bytes());
}

std::vector<MacroRecord> decodeMacro(const std::vector<uint8_t>& payload, const std::string& where) {
  ByteReader r(payload, where);
  const uint64_t n = r.getVarint();
  if (n > payload.size()) throw FormatError(where + ": macro row count exceeds the block");
  std::vector<MacroRecord> rows(n);
  for (MacroRecord& m : rows) {
    m.step = r.getI64();
    for (double* v : {&m.time, &m.sigma_xx, &m.sigma_yy, &m.sigma_xy, &m.tau, &m.eps1, &m.dS_S0, &m.inertial_number,
                      &m.phi, &m.z_star, &m.rattler_fraction, &m.sliding_fraction, &m.kinetic_energy})
      *v = r.getF64();
    m.contacts = r.getI64();
    m.phase = r.getString();
  }
  return rows;
}

}  // namespace grainlog::log
