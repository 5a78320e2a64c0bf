// libFuzzer target for the run log's readers: arbitrary bytes as a stream
// file (BlockReader) and as block payloads (the record decoders). Every
// input must end in data or a FormatError / StreamEnd report: no crash, no
// hang, no sanitizer finding. Built with clang: see tests/fuzz/CMakeLists.txt.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/records.h"

using namespace grainlog::log;

namespace {

template <typename Decode>
void tryDecode(Decode decode) {
  try {
    decode();
  } catch (const FormatError&) {}
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  tryDecode([&] { (void)decodeSlipEvents(bytes, 0, "fuzz"); });
  tryDecode([&] { (void)decodeMacro(bytes, "fuzz"); });
  tryDecode([&] { (void)decodeInterval(bytes, 0, INT64_MAX, "fuzz"); });

  static const std::string path = "/tmp/grainlog_fuzz_stream_" + std::to_string(::getpid()) + ".glog";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    BlockReader reader(path);
    BlockInfo info;
    std::vector<uint8_t> payload;
    while (reader.next(info, payload))
      tryDecode([&] { (void)decodeInterval(payload, info.first_step, info.last_step, "fuzz"); });
  } catch (const FormatError&) {}
  return 0;
}
