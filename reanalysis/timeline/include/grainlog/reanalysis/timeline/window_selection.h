// States and windows of a multi-scale sweep, as a user writes them, and the
// snapshots that serve them.
//
// A state is chosen by Delta = (tau_c - tau)/tau_c, by eps1 or by step; it
// is served by the latest snapshot at or before the first biaxial sample
// that reaches it. A window starts at the state's snapshot and ends at the
// snapshot nearest its requested end, among the two that bracket that end;
// the window actually used is always reported.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grainlog/reanalysis/timeline/run_timeline.h"
#include "grainlog/reanalysis/common/text_values.h"

namespace grainlog::reanalysis {

struct StateList {
  enum class Kind { kDelta, kEps1, kStep } kind = Kind::kDelta;
  std::vector<double> values;
};

// "delta:0.4,0.1,0.005", "eps1:0.01,0.02" or "step:1000000,2000000".
StateList parseStates(const std::string& text);

struct WindowRequest {
  std::string text;      // as written
  bool in_steps = true;  // else in eps1
  double size = 0.0;     // steps or d eps1
};

// Stress-rate windows: multiples of T ("1T", "16T"; T = `steps_per_T`
// steps) or steps ("5000"). Strain windows: d eps1 ("1e-5") or multiples of
// d eps_p = 1e-5 ("2p", "32p").
std::vector<WindowRequest> parseStressRateWindows(const std::string& text, double steps_per_T);
std::vector<WindowRequest> parseStrainWindows(const std::string& text);

// The paper's T = 100 sqrt(N) t_r, in steps (the engine's dt is t_r).
double stepsPerElasticTime(size_t grain_count);
inline constexpr double kPlasticStrainWindow = 1e-5;  // d eps_p

// Index (into timeline.snapshots()) of the snapshot serving a state.
// `tau_c` is needed for Delta states. Throws std::invalid_argument naming
// the state when the test never reaches it.
size_t stateSnapshot(const RunTimeline& timeline, StateList::Kind kind, double value, double tau_c);

// Index of the snapshot ending a window from snapshot `start`; none when
// the log ends before the window does.
std::optional<size_t> windowEndSnapshot(const RunTimeline& timeline, size_t start, const WindowRequest& window);

}  // namespace grainlog::reanalysis
