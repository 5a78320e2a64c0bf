// One kind of parallel pass: the team that runs it and how its fixed-size
// reduction chunks are shared between the team's threads (WorkSplit). This
// is all the physics sees of the threads: its loops are written as
// reduce() or forEach() over items, or, for the pair pass's scatter, as
// a job per member on the pass's shares.
//
// Reductions are bit-identical on any team and any shares: each chunk is
// summed in order on its own, and the chunk sums are folded in chunk order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grainlog/engine/runtime/reduction_chunks.h"
#include "grainlog/engine/runtime/thread_team.h"
#include "grainlog/engine/runtime/work_split.h"

namespace grainlog {

class ParallelPass {
 public:
  // A pass on `team` (which must outlive it), one share per member; with
  // `even`, the shares stay even instead of following the threads' speed.
  explicit ParallelPass(ThreadTeam& team, bool even = false);

  // body(begin, end) -> Partial for each chunk of n items, folded in chunk
  // order with Partial::operator+=. Closes the pass (the shares may move).
  // Short loops stay on the calling thread: handing out the parts costs more.
  template <typename Partial, typename Body>
  Partial reduce(size_t n, Body body);

  // body(i) for i in [0, n) on even shares; the order of side effects must
  // not matter.
  template <typename Body>
  void forEach(size_t n, Body body);

  // For a pass that is more than a reduction. Member m of the team takes
  // parts m, m + members(), ...; part t is chunks [partBegin(chunks, t),
  // partBegin(chunks, t + 1)). Each part's time goes to record(); close()
  // ends the pass.
  bool parallel(size_t n) const { return split_.parts() > 1 && team_->size() > 1 && n > kParallelMinimum; }
  int parts() const { return split_.parts(); }
  int members() const { return team_->size(); }
  size_t partBegin(size_t chunks, int part) const { return split_.begin(chunks, part); }
  template <typename Job>
  void run(Job& job) {
    team_->run(job);
  }
  void barrier() { team_->barrier(); }
  void record(int part, size_t chunks, double seconds) { split_.record(part, chunks, seconds); }
  void close();

  // Changes whenever the shares move: what was planned for the shares
  // (the pair pass's scatter) is planned again when this differs.
  uint64_t sharesVersion() const { return shares_version_; }
  // Shares fixed at these fractions (one per thread, summing to 1), for
  // tests and benchmarks that need a known split. Results are the same.
  void fixShares(const std::vector<double>& shares);
  // Where the shares end now, how often they moved, each part's last time.
  const WorkSplit& split() const { return split_; }

 private:
  ThreadTeam* team_;
  WorkSplit split_;
  uint64_t shares_version_ = 0;
};

template <typename Partial, typename Body>
Partial ParallelPass::reduce(size_t n, Body body) {
  const size_t chunks = chunkCount(n);
  std::vector<Partial> partial(chunks);
  auto run_chunks = [&](size_t first, size_t last) {
    for (size_t c = first; c < last; ++c) {
      const auto [begin, end] = chunkBounds(c, n);
      partial[c] = body(begin, end);
    }
  };
  if (parallel(n)) {
    auto member_parts = [&](int member) {
      for (int t = member; t < parts(); t += members()) {
        const double start = secondsNow();
        const size_t first = partBegin(chunks, t), last = partBegin(chunks, t + 1);
        run_chunks(first, last);
        record(t, last - first, secondsNow() - start);
      }
    };
    team_->run(member_parts);
  } else {
    run_chunks(0, chunks);
  }
  close();
  Partial total{};
  for (const Partial& p : partial) total += p;
  return total;
}

template <typename Body>
void ParallelPass::forEach(size_t n, Body body) {
  if (team_->size() > 1 && n > kParallelMinimum) {
    auto member_items = [&](int member) {
      const size_t end = evenBegin(n, team_->size(), member + 1);
      for (size_t i = evenBegin(n, team_->size(), member); i < end; ++i) body(i);
    };
    team_->run(member_items);
  } else {
    for (size_t i = 0; i < n; ++i) body(i);
  }
}

}  // namespace grainlog
