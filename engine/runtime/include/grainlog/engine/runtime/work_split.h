// How the reduction chunks of one kind of parallel pass are shared between
// threads, and how the shares follow the threads' measured speed.
//
// Results never depend on where the shares end: every chunk is summed on
// its own and the chunk sums are folded in chunk order (ParallelPass), and the
// pair pass plans its scatter for the shares it is given (contact_forces.h).
// So the shares are free to move, and they move to where the threads finish
// together. An even split is only right when the cores run at the same
// speed; on a virtual machine one core can run 10-30% slower than the other
// for seconds at a time (measured on the 2-core development machine, docs/performance.md),
// and the fast thread would wait for the slow one at every barrier.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace grainlog {

class WorkSplit {
 public:
  // Passes whose timings one rebalancing weighs: enough for a median that
  // ignores a pass the host interrupted, few enough to follow the host.
  static constexpr int kWindow = 16;
  // Shares move only when the predicted finishing times differ by more than
  // this fraction: a move costs the pair pass a new scatter plan.
  static constexpr double kDeadBand = 0.03;

  explicit WorkSplit(int parts = 1);

  int parts() const { return static_cast<int>(bound_.size()) - 1; }
  // Part t takes chunks [begin(chunks, t), begin(chunks, t + 1)) of `chunks`.
  size_t begin(size_t chunks, int part) const;

  // Part `part` took `seconds` for its `chunks` chunks in the current pass.
  // Called by the thread that ran it; parts write apart from each other.
  void record(int part, size_t chunks, double seconds);
  // Closes a pass. Every kWindow passes, moves the shares toward those that
  // equalise the parts' median speeds; true when they moved.
  bool endPass();

  // Shares fixed at these fractions (one per part, summing to 1) and never
  // moved again: for tests and benchmarks that need a known split.
  void fix(const std::vector<double>& shares);

  double share(int part) const { return bound_[part + 1] - bound_[part]; }
  // How many times the shares have moved.
  long moves() const { return moves_; }
  // The seconds part `part` took in the last pass it was timed in (0: never).
  double lastSeconds(int part) const { return rates_[part].last_seconds; }

 private:
  // One part's chunks per second in the window's passes (NaN: not timed).
  struct alignas(64) PartRates {
    std::array<double, kWindow> rate;
    double last_seconds = 0.0;
  };

  void clearWindow();
  bool moveShares(const std::vector<double>& speed);

  std::vector<double> bound_;  // cumulative shares: 0 = bound_[0] <= ... <= bound_[parts] = 1
  std::vector<PartRates> rates_;
  int pass_ = 0;
  long moves_ = 0;
  bool fixed_ = false;
};

}  // namespace grainlog
