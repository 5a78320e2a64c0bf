// What the multi-scale subcommands (multiscale, map, figures) share: their
// common options and an open log with its timeline, critical point and
// snapshot cache.
#pragma once

#include <optional>
#include <string>

#include "arguments.h"
#include "grainlog/reanalysis/sweep.h"

namespace grainlog::reanalysis::app {

struct MultiscaleOptions {
  std::string q = "1,2";
  std::optional<double> tau_c;  // absent: detected from the macro series
  double quasi_static_inertial_number = 1e-4;
  uint64_t null_seed = 1;
  LadderSettings ladder;
  bool fluctuations = false;
};

void addMultiscaleOptions(po::options_description& options, MultiscaleOptions& values);

// The ensemble commands (collapse, chi4, compare) need finished runs: a log
// still being written would enter with part of its test. Throws
// invalid_argument naming the log and its writer's pid.
void requireFinishedRun(const std::string& dir);
SweepRequest sweepRequest(const MultiscaleOptions& options, FieldKind field, const std::string& states);

// One of the sweep's tables (header, then `rows` of every curve) to `path`,
// or to stdout for "-" or "".
void writeTable(const std::string& path, const char* header, const SweepResult& result,
                void (*rows)(std::ostream&, const Curve&));

class MultiscaleSession {
 public:
  // `need_tau_c`: fail when tau_c is neither given nor detected.
  MultiscaleSession(const std::string& dir, const MultiscaleOptions& options, bool need_tau_c);
  const RunTimeline& timeline() const { return timeline_; }
  SnapshotCache& cache() { return cache_; }
  std::optional<double> tauC() const { return tau_c_; }
  std::vector<WindowRequest> parseWindows(FieldKind field, const std::string& text) const;

 private:
  log::RunLogReader reader_;
  RunTimeline timeline_;
  SnapshotCache cache_;
  std::optional<double> tau_c_;
};

}  // namespace grainlog::reanalysis::app
