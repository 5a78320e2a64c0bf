// A zlib-compressed section inside a block payload: raw size, stored size
// (0: stored raw), bytes. Sections of one block are compressed apart so that
// each one's cost is known exactly (inspect reports bytes per event).
#pragma once

#include <cstdint>
#include <vector>

#include "grainlog/log_format/byte_codec.h"

namespace grainlog::log {

// Appends `raw`, compressed when that pays; returns the bytes appended.
size_t putCompressedSection(ByteWriter& out, const std::vector<uint8_t>& raw);

// Reads one section back; `stored` receives the bytes it took in the payload.
std::vector<uint8_t> getCompressedSection(ByteReader& in, size_t& stored, const std::string& where);

}  // namespace grainlog::log
