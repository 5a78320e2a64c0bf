// The reduction chunks of the parallel passes (ParallelPass): their size
// does not depend on the thread count, so that each chunk's sum, and the
// fold of the chunk sums in chunk order, are the same bits on 1 or many
// threads, whichever thread sums which chunk.
#pragma once

#include <chrono>
#include <cstddef>
#include <utility>

namespace grainlog {

// Small enough that two threads get an even share of a 2500-grain scene
// (2048 left one thread with four fifths of its grains).
inline constexpr size_t kReductionChunk = 256;
// Loops over fewer items stay serial: handing out the parts costs more.
inline constexpr size_t kParallelMinimum = 2048;

inline size_t chunkCount(size_t n) {
  return (n + kReductionChunk - 1) / kReductionChunk;
}

// Items [begin, end) of chunk c of n items.
inline std::pair<size_t, size_t> chunkBounds(size_t c, size_t n) {
  const size_t begin = c * kReductionChunk;
  return {begin, begin + kReductionChunk < n ? begin + kReductionChunk : n};
}

// Item t * n / parts of n: where part t of an even split of n items begins.
inline size_t evenBegin(size_t n, int parts, int t) {
  return n * static_cast<size_t>(t) / static_cast<size_t>(parts);
}

// Seconds since an arbitrary start, for timing a share of a pass.
inline double secondsNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace grainlog
