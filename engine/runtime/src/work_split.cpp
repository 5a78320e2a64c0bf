#include "grainlog/engine/runtime/work_split.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "grainlog/vocabulary/assertions.h"

namespace grainlog {
namespace {

// No part's target falls below about a quarter of an even share: a part
// needs chunks to be timed at all, and a core that was slow may be fast again.
constexpr double kSmallestShareOfEven = 0.25;
// Half the way to the target per rebalancing: the speeds are measured on the
// current shares, and a part's chunks do not all cost the same.
constexpr double kStep = 0.5;

double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

WorkSplit::WorkSplit(int parts) : bound_(static_cast<size_t>(std::max(parts, 1)) + 1), rates_(bound_.size() - 1) {
  const int n = this->parts();
  for (int t = 0; t <= n; ++t) bound_[t] = static_cast<double>(t) / n;
  clearWindow();
}

size_t WorkSplit::begin(size_t chunks, int part) const {
  if (part <= 0) return 0;
  if (part >= parts()) return chunks;
  const auto b = static_cast<size_t>(std::llround(bound_[part] * static_cast<double>(chunks)));
  return std::min(b, chunks);
}

void WorkSplit::record(int part, size_t chunks, double seconds) {
  GRAINLOG_ASSERT(part >= 0 && part < parts(), "a part of this split");
  if (chunks == 0 || !(seconds > 0.0)) return;
  rates_[part].rate[pass_] = static_cast<double>(chunks) / seconds;
  rates_[part].last_seconds = seconds;
}

bool WorkSplit::endPass() {
  if (fixed_ || parts() == 1) return false;  // nothing to move: the window is never read
  if (++pass_ < kWindow) return false;
  std::vector<double> speed(rates_.size());
  bool every_part_timed = true;
  for (size_t t = 0; t < rates_.size(); ++t) {
    std::vector<double> timed;
    for (double r : rates_[t].rate)
      if (std::isfinite(r)) timed.push_back(r);
    if (timed.empty()) {
      every_part_timed = false;
      break;
    }
    speed[t] = median(timed);
  }
  clearWindow();
  return every_part_timed && moveShares(speed);
}

bool WorkSplit::moveShares(const std::vector<double>& speed) {
  const int n = parts();
  std::vector<double> finish(n);
  for (int t = 0; t < n; ++t) finish[t] = share(t) / speed[t];
  const auto [fastest, slowest] = std::minmax_element(finish.begin(), finish.end());
  if (*slowest - *fastest <= kDeadBand * *slowest) return false;
  // Targets: shares proportional to speed, none below the floor. The new
  // shares lie between the old and the targets, so they sum to 1 as both do.
  const double total_speed = std::accumulate(speed.begin(), speed.end(), 0.0);
  const double floor = kSmallestShareOfEven / n;
  std::vector<double> target(n);
  for (int t = 0; t < n; ++t) target[t] = std::max(floor, speed[t] / total_speed);
  const double total_target = std::accumulate(target.begin(), target.end(), 0.0);
  std::vector<double> next(n);
  for (int t = 0; t < n; ++t) next[t] = share(t) + kStep * (target[t] / total_target - share(t));
  for (int t = 0; t < n; ++t) bound_[t + 1] = bound_[t] + next[t];
  bound_[n] = 1.0;
  // Each share moved between a share and a target, both at least the
  // floor: no part is left without work, and the bounds still rise to 1.
  for (int t = 0; t < n; ++t) GRAINLOG_ASSERT(bound_[t] < bound_[t + 1], "every part keeps a share");
  ++moves_;
  return true;
}

void WorkSplit::fix(const std::vector<double>& shares) {
  if (static_cast<int>(shares.size()) != parts())
    throw std::invalid_argument("WorkSplit::fix: " + std::to_string(shares.size()) + " shares for " +
                                std::to_string(parts()) + " parts");
  const double total = std::accumulate(shares.begin(), shares.end(), 0.0);
  const bool valid = std::all_of(shares.begin(), shares.end(), [](double s) { return s >= 0.0; });
  if (!valid || std::fabs(total - 1.0) > 1e-9)
    throw std::invalid_argument("WorkSplit::fix: the shares must be non-negative and sum to 1");
  for (int t = 0; t < parts(); ++t) bound_[t + 1] = bound_[t] + shares[t];
  bound_[parts()] = 1.0;
  fixed_ = true;
}

void WorkSplit::clearWindow() {
  pass_ = 0;
  for (PartRates& r : rates_) r.rate.fill(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace grainlog
