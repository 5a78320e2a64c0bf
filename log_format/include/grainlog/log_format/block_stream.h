// An append-only stream of framed, checksummed, compressed blocks (the run
// log's event and macro stream). Each block is a fixed header then its
// payload; in stream format 2 the header is 52 bytes:
//
//   offset size field
//   0      4    magic "GLBK"
//   4      2    format major, 2 minor
//   8      2    record type, 2 encoding (0 raw, 1 zlib)
//   12     4    stored payload bytes, 4 raw payload bytes
//   20     4    CRC-32 of the stored payload
//   24     8    first step, 8 last step covered by the block
//   40     8    the run's stream tag (run_id.h: its run id; 0: a log from before run ids)
//   48     4    CRC-32 of header bytes 0..47
//
// Stream format 1 (1.0, 1.1), which readers still read and a resumed log
// of that format goes on writing, has a 48-byte header: a 4-byte tag at 40
// (the run id's low 32 bits) and the CRC at 44.
//
// A writer killed at any instant leaves at most one incomplete block at the
// end; the reader stops cleanly before it. A block whose checksums fail is
// reported with its offset and never decoded.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace grainlog::log {

inline constexpr int kStreamFormatMajor = 2;  // 2.0: blocks carry the whole run id (1.1: its low 32 bits)
inline constexpr int kStreamFormatMinor = 0;

// The block header's size in a stream of format `major` (1 or 2).
constexpr size_t blockHeaderBytes(int major) { return major >= 2 ? 52 : 48; }

enum class RecordType : uint16_t {
  kInterval = 1,  // slip onsets and macro samples of a range of steps (records.h)
};

struct BlockInfo {
  RecordType type = RecordType::kInterval;
  int64_t first_step = 0;
  int64_t last_step = 0;
  uint64_t offset = 0;        // of the block header in the file
  uint32_t stored_bytes = 0;  // payload as stored
  uint32_t raw_bytes = 0;     // payload decoded
  uint64_t run_tag = 0;       // the writing run's stream tag (run_id.h)
  int format_major = kStreamFormatMajor;

  uint64_t end() const { return offset + blockHeaderBytes(format_major) + stored_bytes; }
};

class BlockWriter {
 public:
  // Opens `path` for appending; truncate_to >= 0 first cuts the file there
  // (resuming drops what followed the last snapshot). Creates the file.
  // Every block carries run_tag, the run's stream tag, in the block layout
  // of stream format `format_major` (a resumed log keeps its own).
  BlockWriter(const std::string& path, uint64_t run_tag, int format_major = kStreamFormatMajor,
              int64_t truncate_to = -1);
  ~BlockWriter();
  BlockWriter(const BlockWriter&) = delete;
  BlockWriter& operator=(const BlockWriter&) = delete;

  // Compresses (when asked and when it pays) and appends one block; it
  // reaches the operating system at once, so a killed process loses nothing
  // written.
  void append(RecordType type, int64_t first_step, int64_t last_step, const std::vector<uint8_t>& raw,
              bool compress = true);
  // Forces written blocks to the disk (survives power loss).
  void sync();
  uint64_t size() const { return size_; }

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  uint64_t run_tag_ = 0;
  int format_major_ = kStreamFormatMajor;
  uint64_t size_ = 0;
};

// How reading a stream ended.
struct StreamEnd {
  enum Kind { kClean, kTruncated, kCorrupt, kNewerVersion } kind = kClean;
  uint64_t offset = 0;  // where the first unreadable byte is
  std::string message;
  bool stopped = false;  // kClean: the reader stopped where its caller asked, before the stream's end
};

class BlockReader {
 public:
  explicit BlockReader(const std::string& path);
  ~BlockReader();
  BlockReader(const BlockReader&) = delete;
  BlockReader& operator=(const BlockReader&) = delete;

  // The next complete, intact block; false at the end of what is readable
  // (see end()). `payload` receives the decoded bytes.
  bool next(BlockInfo& info, std::vector<uint8_t>& payload);
  const StreamEnd& end() const { return end_; }
  uint64_t fileSize() const { return file_size_; }

 private:
  bool stop(StreamEnd::Kind kind, uint64_t offset, const std::string& why);
  std::FILE* file_ = nullptr;
  std::string path_;
  uint64_t offset_ = 0;
  uint64_t file_size_ = 0;
  StreamEnd end_;
  bool done_ = false;
};

}  // namespace grainlog::log
