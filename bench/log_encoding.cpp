// What the slip-event encoding costs on a real log, and what its options
// would: re-encodes every block's events of LOG with each force precision
// (mantissa bits kept) and prints bytes per event, the block framing
// included as the log pays it.
//
//   build/bench/grainlog_log_encoding LOG
#include <zlib.h>

#include <cstdio>
#include <vector>

#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/run_log.h"

using namespace grainlog::log;

namespace {

size_t compressedSize(const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> packed(compressBound(raw.size()));
  uLongf size = packed.size();
  if (compress2(packed.data(), &size, raw.data(), raw.size(), 6) != Z_OK) return raw.size();
  return std::min<size_t>(size, raw.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s LOG\n", argv[0]);
    return 2;
  }
  try {
    const RunLogReader reader(argv[1]);
    const double mu = reader.header().mu;
    const int bits_options[] = {23, 16, 10, 7};
    double stored[4] = {0, 0, 0, 0};
    double events = 0, blocks = 0;
    reader.scan([&](const BlockInfo& info, const IntervalRecord& block) {
      if (block.events.empty()) return;
      ++blocks;
      events += static_cast<double>(block.events.size());
      for (int k = 0; k < 4; ++k)
        stored[k] += static_cast<double>(
            compressedSize(encodeSlipEvents(block.events, info.first_step, mu, bits_options[k])) + 4);
    });
    // A block header (48 B) is shared with the macro rows: count it all here,
    // the worst case for events.
    std::printf("%s: %.0f events in %.0f blocks\n", argv[1], events, blocks);
    std::printf("force mantissa bits,bytes/event (events section),bytes/event (with the whole block header)\n");
    for (int k = 0; k < 4; ++k)
      std::printf("%d,%.3f,%.3f\n", bits_options[k], stored[k] / events,
                  (stored[k] + blocks * static_cast<double>(blockHeaderBytes(kStreamFormatMajor))) / events);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
