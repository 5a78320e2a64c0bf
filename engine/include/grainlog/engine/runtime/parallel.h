// Deterministic parallel loops. Reductions are split into chunks of a fixed
// size that does not depend on the thread count; each chunk is summed in
// order and the chunk sums are combined in order. The result is therefore
// bit-identical on 1 or many threads, and whichever thread sums which chunk.
#pragma once

#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

#include "grainlog/engine/runtime/thread_team.h"
#include "grainlog/engine/runtime/work_split.h"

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

// body(begin, end) -> Partial for each chunk; partials are then folded in
// chunk order with Partial::operator+=. Part t of `split` takes a contiguous
// run of chunks (WorkSplit::begin) and its time is recorded there; the
// caller closes the pass (WorkSplit::endPass). Member m of `team` takes
// parts m, m + team.size(), ...
//
// Short loops stay on the calling thread: handing out the parts costs more.
template <typename Partial, typename Body>
Partial chunkedReduce(size_t n, ThreadTeam& team, WorkSplit& split, Body body) {
  const size_t chunks = chunkCount(n);
  std::vector<Partial> partial(chunks);
  auto run_chunks = [&](size_t first, size_t last) {
    for (size_t c = first; c < last; ++c) {
      const auto [begin, end] = chunkBounds(c, n);
      partial[c] = body(begin, end);
    }
  };
  const int parts = split.parts();
  if (parts > 1 && team.size() > 1 && n > kParallelMinimum) {
    auto member_parts = [&](int member) {
      for (int t = member; t < parts; t += team.size()) {
        const double start = secondsNow();
        const size_t first = split.begin(chunks, t), last = split.begin(chunks, t + 1);
        run_chunks(first, last);
        split.record(t, last - first, secondsNow() - start);
      }
    };
    team.run(member_parts);
  } else {
    run_chunks(0, chunks);
  }
  Partial total{};
  for (const Partial& p : partial) total += p;
  return total;
}

// The same on even shares, for passes outside the step.
template <typename Partial, typename Body>
Partial chunkedReduce(size_t n, ThreadTeam& team, Body body) {
  WorkSplit even(team.size());
  return chunkedReduce<Partial>(n, team, even, body);
}

// body(i) for i in [0, n), no reduction; order of side effects must not matter.
template <typename Body>
void parallelFor(size_t n, ThreadTeam& team, Body body) {
  if (team.size() > 1 && n > kParallelMinimum) {
    auto member_items = [&](int member) {
      const size_t end = evenBegin(n, team.size(), member + 1);
      for (size_t i = evenBegin(n, team.size(), member); i < end; ++i) body(i);
    };
    team.run(member_items);
  } else {
    for (size_t i = 0; i < n; ++i) body(i);
  }
}

}  // namespace grainlog
