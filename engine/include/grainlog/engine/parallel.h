// Deterministic parallel loops. Reductions are split into chunks of a fixed
// size that does not depend on the thread count; each chunk is summed in
// order and the chunk sums are combined in order. The result is therefore
// bit-identical on 1 or many threads, and whichever thread sums which chunk.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <omp.h>

#include "grainlog/engine/work_split.h"

namespace grainlog {

// Small enough that two threads get an even share of a 2500-grain scene
// (2048 left one thread with four fifths of its grains).
inline constexpr size_t kReductionChunk = 256;
// Loops over fewer items stay serial: a parallel region costs more.
inline constexpr size_t kParallelMinimum = 2048;

inline size_t chunkCount(size_t n) { return (n + kReductionChunk - 1) / kReductionChunk; }

// Items [begin, end) of chunk c of n items.
inline std::pair<size_t, size_t> chunkBounds(size_t c, size_t n) {
  const size_t begin = c * kReductionChunk;
  return {begin, begin + kReductionChunk < n ? begin + kReductionChunk : n};
}

// body(begin, end) -> Partial for each chunk; partials are then folded in
// chunk order with Partial::operator+=. Part t of `split` takes a contiguous
// run of chunks (WorkSplit::begin) and its time is recorded there; the
// caller closes the pass (WorkSplit::endPass).
//
// A serial run never enters an OpenMP region: even a one-thread region
// costs a team set-up, which at a few hundred grains is a third of a step.
template <typename Partial, typename Body>
Partial chunkedReduce(size_t n, WorkSplit& split, Body body) {
  const size_t chunks = chunkCount(n);
  std::vector<Partial> partial(chunks);
  auto run_chunk = [&](size_t c) {
    const auto [begin, end] = chunkBounds(c, n);
    partial[c] = body(begin, end);
  };
  const int parts = split.parts();
  if (parts > 1 && n > kParallelMinimum) {
#pragma omp parallel num_threads(parts)
    {
      // A team smaller than asked for takes several parts per thread.
      for (int t = omp_get_thread_num(); t < parts; t += omp_get_num_threads()) {
        const double start = omp_get_wtime();
        const size_t first = split.begin(chunks, t), last = split.begin(chunks, t + 1);
        for (size_t c = first; c < last; ++c) run_chunk(c);
        split.record(t, last - first, omp_get_wtime() - start);
      }
    }
  } else {
    for (size_t c = 0; c < chunks; ++c) run_chunk(c);
  }
  Partial total{};
  for (const Partial& p : partial) total += p;
  return total;
}

// The same on an even split of `threads` parts, for passes outside the step.
template <typename Partial, typename Body>
Partial chunkedReduce(size_t n, int threads, Body body) {
  WorkSplit even(threads);
  return chunkedReduce<Partial>(n, even, body);
}

// body(i) for i in [0, n), no reduction; order of side effects must not matter.
template <typename Body>
void parallelFor(size_t n, int threads, Body body) {
  if (threads > 1 && n > kParallelMinimum) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (size_t i = 0; i < n; ++i) body(i);
  } else {
    for (size_t i = 0; i < n; ++i) body(i);
  }
}

}  // namespace grainlog
