// Wall time spent in each phase of the step, for profiling.
#pragma once

#include <array>
#include <chrono>

namespace grainlog {

// kPairForces includes adding the forces to the grains.
enum class Phase { kKickDrift, kNeighbors, kPairForces, kKick, kCell, kSteer, kCount };

inline const char* phaseName(Phase p) {
  static const char* const names[] = {"kick_drift", "neighbors", "pair_forces", "kick", "cell", "steer"};
  return names[static_cast<int>(p)];
}

class PhaseProfile {
 public:
  double seconds(Phase p) const { return seconds_[static_cast<int>(p)]; }
  double total() const {
    double t = 0.0;
    for (double s : seconds_) t += s;
    return t;
  }
  void add(Phase p, double s) { seconds_[static_cast<int>(p)] += s; }

 private:
  std::array<double, static_cast<int>(Phase::kCount)> seconds_{};
};

// Adds the lifetime of the scope to one phase.
class ScopedPhase {
 public:
  ScopedPhase(PhaseProfile& profile, Phase phase)
      : profile_(profile), phase_(phase), start_(std::chrono::steady_clock::now()) {}
  ~ScopedPhase() {
    profile_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseProfile& profile_;
  Phase phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace grainlog
