// count_log LOG: the slip events of a run log and the grains of its first
// snapshot, read through grainlog::log_format alone, in the words of
// `grainlog-reanalyze inspect` ("slip events N", "grains N").
#include <cstdio>
#include <exception>

#include "grainlog/log_format/run_log.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: count_log LOG\n", stderr);
    return 2;
  }
  try {
    const grainlog::log::RunLogReader log(argv[1]);
    long long events = 0;
    log.scanSound([&](const grainlog::log::BlockInfo&, const grainlog::log::IntervalRecord& block) {
      events += static_cast<long long>(block.events.size());
    });
    if (log.snapshots().empty()) {
      std::fprintf(stderr, "count_log: %s has no snapshot\n", argv[1]);
      return 1;
    }
    const grainlog::log::StateRecord first = log.readSnapshot(log.snapshots().front());
    std::printf("slip events %lld\ngrains %zu\n", events, first.id.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "count_log: %s\n", e.what());
    return 1;
  }
}
