#include "compressed_section.h"

#include <zlib.h>

#include "grainlog/log_format/format_error.h"

namespace grainlog::log {
namespace {

constexpr uint64_t kMaxSection = 1u << 30;

size_t varintSize(uint64_t v) {
  size_t n = 1;
  while (v >= 0x80) {
    v >>= 7;
    ++n;
  }
  return n;
}

}  // namespace

size_t putCompressedSection(ByteWriter& out, const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> packed(compressBound(raw.size()));
  uLongf packed_size = packed.size();
  const bool pays = !raw.empty() && compress2(packed.data(), &packed_size, raw.data(), raw.size(), 6) == Z_OK &&
                    packed_size < raw.size();
  const std::vector<uint8_t>& body = pays ? packed : raw;
  const size_t body_size = pays ? packed_size : raw.size();
  out.putVarint(raw.size());
  out.putVarint(pays ? body_size : 0);
  out.putBytes(body.data(), body_size);
  return varintSize(raw.size()) + varintSize(pays ? body_size : 0) + body_size;
}

std::vector<uint8_t> getCompressedSection(ByteReader& in, size_t& stored, const std::string& where) {
  const size_t before = in.remaining();
  const uint64_t raw_size = in.getVarint();
  const uint64_t packed_size = in.getVarint();
  const uint64_t body_size = packed_size == 0 ? raw_size : packed_size;
  // zlib expands at most ~1032:1; anything claiming more is not ours.
  if (raw_size > kMaxSection || body_size > in.remaining() || (packed_size > 0 && raw_size > 1032 * packed_size + 64))
    throw FormatError(where + ": section sizes are impossible");
  std::vector<uint8_t> body(static_cast<size_t>(body_size));
  in.getBytes(body.data(), body.size());
  stored = before - in.remaining();
  if (packed_size == 0) return body;
  std::vector<uint8_t> raw(static_cast<size_t>(raw_size));
  uLongf out_size = raw.size();
  if (uncompress(raw.data(), &out_size, body.data(), body.size()) != Z_OK || out_size != raw.size())
    throw FormatError(where + ": section does not decompress");
  return raw;
}

}  // namespace grainlog::log
