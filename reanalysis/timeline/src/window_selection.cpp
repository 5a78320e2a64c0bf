#include "grainlog/reanalysis/timeline/window_selection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grainlog::reanalysis {

namespace {

double positive(double value, const std::string& text, const std::string& what) {
  if (!(value > 0.0)) throw std::invalid_argument(what + ": '" + text + "' must be positive");
  return value;
}

// A window given as a multiple of a unit with a suffix ("2T", "4p").
bool parseMultiple(const std::string& item, char suffix, double unit, const std::string& what, double& size) {
  if (item.size() < 2 || item.back() != suffix) return false;
  size = unit * positive(parseNumber(item.substr(0, item.size() - 1), what), item, what);
  return true;
}

}  // namespace

// Steps are int64 in the log; larger counts would not convert.
constexpr double kLargestStep = 4611686018427387904.0;  // 2^62

StateList parseStates(const std::string& text) {
  const std::string what = "--states";
  const size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument(what + " '" + text + "': expected delta:LIST, eps1:LIST or step:LIST");
  const std::string kind = text.substr(0, colon);
  StateList states;
  if (kind == "delta")
    states.kind = StateList::Kind::kDelta;
  else if (kind == "eps1")
    states.kind = StateList::Kind::kEps1;
  else if (kind == "step")
    states.kind = StateList::Kind::kStep;
  else
    throw std::invalid_argument(what + " '" + text + "': unknown kind '" + kind + "' (delta, eps1 or step)");
  for (const std::string& item : splitList(text.substr(colon + 1), what)) {
    const double v = parseNumber(item, what);
    if (states.kind == StateList::Kind::kDelta && !(v >= 0.0 && v < 1.0))
      throw std::invalid_argument(what + ": delta '" + item + "' must be in [0, 1)");
    if (states.kind != StateList::Kind::kDelta && v < 0.0)
      throw std::invalid_argument(what + ": '" + item + "' must not be negative");
    if (states.kind == StateList::Kind::kStep && !(v <= kLargestStep && v == std::floor(v)))
      throw std::invalid_argument(what + ": step '" + item + "' must be a whole step count up to 2^62");
    if (std::find(states.values.begin(), states.values.end(), v) != states.values.end())
      throw std::invalid_argument(what + ": '" + item + "' is given twice");
    states.values.push_back(v);
  }
  return states;
}

std::vector<WindowRequest> parseStressRateWindows(const std::string& text, double steps_per_T) {
  const std::string what = "--windows (stress-rate: multiples of T like 2T, or steps)";
  std::vector<WindowRequest> windows;
  for (const std::string& item : splitList(text, what)) {
    WindowRequest w{item, true, 0.0};
    if (!parseMultiple(item, 'T', steps_per_T, what, w.size)) w.size = positive(parseNumber(item, what), item, what);
    w.size = std::max(1.0, std::round(w.size));
    windows.push_back(w);
  }
  return windows;
}

std::vector<WindowRequest> parseStrainWindows(const std::string& text) {
  const std::string what = "--windows (strain: d eps1 like 1e-5, or multiples of d eps_p like 2p)";
  std::vector<WindowRequest> windows;
  for (const std::string& item : splitList(text, what)) {
    WindowRequest w{item, false, 0.0};
    if (!parseMultiple(item, 'p', kPlasticStrainWindow, what, w.size))
      w.size = positive(parseNumber(item, what), item, what);
    windows.push_back(w);
  }
  return windows;
}

double stepsPerElasticTime(size_t grain_count) {
  return std::round(100.0 * std::sqrt(static_cast<double>(grain_count)));
}

size_t stateSnapshot(const RunTimeline& timeline, StateList::Kind kind, double value, double tau_c) {
  const std::vector<MacroRow>& macro = timeline.macro();
  int64_t step = static_cast<int64_t>(value);
  std::string name = "step " + std::to_string(step);
  if (kind != StateList::Kind::kStep) {
    const bool by_delta = kind == StateList::Kind::kDelta;
    const double target = by_delta ? tau_c * (1.0 - value) : value;
    name = (by_delta ? "delta " : "eps1 ") + showNumber(value);
    const auto reached = std::find_if(macro.begin(), macro.end(),
                                      [&](const MacroRow& m) { return (by_delta ? m.tau : m.eps1) >= target; });
    if (reached == macro.end())
      throw std::invalid_argument("--states: the biaxial test never reaches " + name + " (" +
                                  (by_delta ? "tau " : "eps1 ") + showNumber(target) + ")");
    step = reached->step;
  }
  const std::vector<log::SnapshotEntry>& snapshots = timeline.snapshots();
  const auto after = std::upper_bound(snapshots.begin(), snapshots.end(), step,
                                      [](int64_t s, const log::SnapshotEntry& e) { return s < e.step; });
  if (after == snapshots.begin()) throw std::invalid_argument("--states: no biaxial snapshot at or before " + name);
  return static_cast<size_t>(after - snapshots.begin()) - 1;
}

std::optional<size_t> windowEndSnapshot(const RunTimeline& timeline, size_t start, const WindowRequest& window) {
  const std::vector<log::SnapshotEntry>& snapshots = timeline.snapshots();
  const auto coordinate = [&](size_t k) {
    const double step = static_cast<double>(snapshots[k].step);
    return window.in_steps ? step : timeline.eps1At(snapshots[k].step);
  };
  const double target = coordinate(start) + window.size;
  size_t first_past = start + 1;
  while (first_past < snapshots.size() && coordinate(first_past) < target) ++first_past;
  if (first_past >= snapshots.size()) return std::nullopt;
  const size_t before = first_past - 1;
  if (before > start && target - coordinate(before) < coordinate(first_past) - target) return before;
  return first_past;
}

}  // namespace grainlog::reanalysis
