#include "grainlog/log_format/block_stream.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "grainlog/log_format/byte_codec.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/vocabulary/assertions.h"

namespace grainlog::log {
namespace {

constexpr uint32_t kMagic = 0x4b424c47;  // "GLBK" little-endian
constexpr uint16_t kEncodingRaw = 0, kEncodingZlib = 1;
constexpr uint32_t kMaxPayload = 1u << 30;

uint32_t crc(const uint8_t* data, size_t n) {
  return static_cast<uint32_t>(crc32_z(crc32_z(0L, Z_NULL, 0), data, n));
}

std::string ioError(const std::string& path, const char* what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

BlockWriter::BlockWriter(const std::string& path, uint64_t run_tag, int format_major, int64_t truncate_to)
    : path_(path), run_tag_(run_tag), format_major_(format_major) {
  GRAINLOG_ASSERT(format_major == 1 || format_major == kStreamFormatMajor, "a stream format this build writes");
  GRAINLOG_ASSERT(format_major >= 2 || run_tag <= 0xffffffffu, "a format 1 tag is 32 bits");
  if (truncate_to >= 0 && std::filesystem::exists(path))
    std::filesystem::resize_file(path, static_cast<uintmax_t>(truncate_to));
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw FormatError(ioError(path, "cannot open for appending"));
  size_ = std::filesystem::file_size(path);
}

BlockWriter::~BlockWriter() {
  if (file_) std::fclose(file_);
}

void BlockWriter::append(RecordType type, int64_t first_step, int64_t last_step, const std::vector<uint8_t>& raw,
                         bool compress) {
  GRAINLOG_ASSERT(first_step <= last_step, "a block covers its steps forward");
  if (raw.size() > kMaxPayload) throw FormatError(path_ + ": block payload too large");
  std::vector<uint8_t> packed(compressBound(raw.size()));
  uLongf packed_size = packed.size();
  uint16_t encoding = kEncodingRaw;
  const std::vector<uint8_t>* stored = &raw;
  if (compress && !raw.empty() && compress2(packed.data(), &packed_size, raw.data(), raw.size(), 6) == Z_OK &&
      packed_size < raw.size()) {
    packed.resize(packed_size);
    encoding = kEncodingZlib;
    stored = &packed;
  }
  ByteWriter h;
  h.putU32(kMagic);
  h.putU16(static_cast<uint16_t>(format_major_));
  h.putU16(format_major_ == kStreamFormatMajor ? kStreamFormatMinor : 1);
  h.putU16(static_cast<uint16_t>(type));
  h.putU16(encoding);
  h.putU32(static_cast<uint32_t>(stored->size()));
  h.putU32(static_cast<uint32_t>(raw.size()));
  h.putU32(crc(stored->data(), stored->size()));
  h.putI64(first_step);
  h.putI64(last_step);
  if (format_major_ >= 2)
    h.putU64(run_tag_);
  else
    h.putU32(static_cast<uint32_t>(run_tag_));
  h.putU32(crc(h.bytes().data(), h.bytes().size()));
  const size_t header_bytes = blockHeaderBytes(format_major_);
  GRAINLOG_ASSERT(h.bytes().size() == header_bytes, "a block header of its format's size");
  if (std::fwrite(h.bytes().data(), 1, header_bytes, file_) != header_bytes ||
      (!stored->empty() && std::fwrite(stored->data(), 1, stored->size(), file_) != stored->size()) ||
      std::fflush(file_) != 0)
    throw FormatError(ioError(path_, "write failed"));
  size_ += header_bytes + stored->size();
}

void BlockWriter::sync() {
  if (std::fflush(file_) != 0 || ::fdatasync(::fileno(file_)) != 0) throw FormatError(ioError(path_, "sync failed"));
}

BlockReader::BlockReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw FormatError(ioError(path, "cannot open"));
  std::error_code ec;
  file_size_ = std::filesystem::file_size(path, ec);
}

BlockReader::~BlockReader() {
  if (file_) std::fclose(file_);
}

bool BlockReader::stop(StreamEnd::Kind kind, uint64_t offset, const std::string& why) {
  end_ = {kind, offset, path_ + " at byte " + std::to_string(offset) + ": " + why};
  done_ = true;
  return false;
}

bool BlockReader::next(BlockInfo& info, std::vector<uint8_t>& payload) {
  if (done_) return false;
  // The first 8 bytes (magic and version) say how long the header is.
  uint8_t header[blockHeaderBytes(kStreamFormatMajor)];
  constexpr size_t kLead = 8;
  const size_t lead = std::fread(header, 1, kLead, file_);
  if (lead == 0) return stop(StreamEnd::kClean, offset_, "end of stream");
  if (lead < kLead) return stop(StreamEnd::kTruncated, offset_, "incomplete block header (interrupted write)");
  ByteReader v(header, kLead, path_);
  const uint32_t magic = v.getU32();
  const uint16_t major = v.getU16();
  v.getU16();  // minor: any minor of a major we read
  if (magic != kMagic || major == 0)
    return stop(StreamEnd::kCorrupt, offset_, "block header fails its checksum (damaged data)");
  // A major this build does not know has a header whose size and checksum
  // it cannot know either: a newer stream, or a damaged version field.
  if (major > kStreamFormatMajor)
    return stop(StreamEnd::kNewerVersion, offset_,
                "stream format " + std::to_string(major) + ".x is newer than this build reads (" +
                    std::to_string(kStreamFormatMajor) + ".x; or its block header is damaged); use a newer grainlog");
  const size_t header_bytes = blockHeaderBytes(major);
  if (std::fread(header + kLead, 1, header_bytes - kLead, file_) < header_bytes - kLead)
    return stop(StreamEnd::kTruncated, offset_, "incomplete block header (interrupted write)");
  ByteReader h(header + kLead, header_bytes - kLead, path_);
  const uint16_t type = h.getU16();
  const uint16_t encoding = h.getU16();
  const uint32_t stored = h.getU32();
  const uint32_t raw = h.getU32();
  const uint32_t payload_crc = h.getU32();
  const int64_t first = h.getI64();
  const int64_t last = h.getI64();
  const uint64_t run_tag = major >= 2 ? h.getU64() : h.getU32();
  const uint32_t header_crc = h.getU32();
  // A complete header that fails its checksum is damage: a killed writer
  // leaves a short file, never wrong bytes.
  if (header_crc != crc(header, header_bytes - 4))
    return stop(StreamEnd::kCorrupt, offset_, "block header fails its checksum (damaged data)");
  // zlib expands at most ~1032:1; anything claiming more is not ours.
  if (stored > kMaxPayload || raw > kMaxPayload || (encoding != kEncodingRaw && encoding != kEncodingZlib) ||
      (encoding == kEncodingZlib && raw > 1032ull * stored + 64))
    return stop(StreamEnd::kCorrupt, offset_, "block header holds impossible sizes");
  if (offset_ + header_bytes + stored > file_size_)
    return stop(StreamEnd::kTruncated, offset_, "incomplete block payload (interrupted write)");
  std::vector<uint8_t> buffer(stored);
  if (std::fread(buffer.data(), 1, stored, file_) != stored)
    return stop(StreamEnd::kTruncated, offset_, "incomplete block payload (interrupted write)");
  if (crc(buffer.data(), buffer.size()) != payload_crc)
    return stop(StreamEnd::kCorrupt, offset_, "block payload fails its checksum (damaged data)");
  if (encoding == kEncodingZlib) {
    payload.resize(raw);
    uLongf out = raw;
    if (uncompress(payload.data(), &out, buffer.data(), buffer.size()) != Z_OK || out != raw)
      return stop(StreamEnd::kCorrupt, offset_, "block payload does not decompress");
  } else {
    if (stored != raw) return stop(StreamEnd::kCorrupt, offset_, "raw block with inconsistent sizes");
    payload.swap(buffer);
  }
  info = {static_cast<RecordType>(type), first, last, offset_, stored, raw, run_tag, major};
  offset_ += header_bytes + stored;
  return true;
}

}  // namespace grainlog::log
