#include "grainlog/log_format/byte_codec.h"

#include "grainlog/log_format/format_error.h"

namespace grainlog::log {

void ByteReader::need(size_t n) const {
  if (static_cast<size_t>(end_ - p_) < n) throw FormatError(what_ + ": record ends early (damaged or foreign data)");
}

uint64_t ByteReader::getVarint() {
  uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const uint8_t b = getU8();
    v |= static_cast<uint64_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) return v;
  }
  throw FormatError(what_ + ": malformed variable-length integer");
}

std::string ByteReader::getString() {
  const uint64_t n = getVarint();
  need(n);
  std::string s(reinterpret_cast<const char*>(p_), n);
  p_ += n;
  return s;
}

}  // namespace grainlog::log
