// A one-line progress display on a terminal (step, tau/sigma3, eps1, I,
// steps/s, ETA), redrawn at most twice a second; silent when stderr is not
// a terminal, so batch jobs and ensembles log nothing.
#pragma once

#include <chrono>
#include <cstdint>

#include "grainlog/engine/protocols/protocols.h"

namespace grainlog::app {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  void update(const ProgressState& p);
  void finish();  // ends the line

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_draw_;
  std::chrono::steady_clock::time_point rate_since_;
  int64_t rate_step_ = -1;
  double steps_per_second_ = 0.0;
};

bool stderrIsTerminal();

}  // namespace grainlog::app
