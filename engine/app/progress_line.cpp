#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace grainlog::app {

bool stderrIsTerminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled) {
  last_draw_ = rate_since_ = std::chrono::steady_clock::now();
}

void ProgressLine::update(const ProgressState& p) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (rate_step_ < 0) {
    rate_step_ = p.step;
    rate_since_ = now;
    return;
  }
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  if (since_draw < 0.5) return;
  const double window = std::chrono::duration<double>(now - rate_since_).count();
  if (window > 0) steps_per_second_ = static_cast<double>(p.step - rate_step_) / window;
  if (window > 10.0) {  // a moving window: the rate follows the run's changes
    rate_step_ = p.step;
    rate_since_ = now;
  }
  char eta[32] = "?";
  if (p.steps_left >= 0 && steps_per_second_ > 0) {
    const long s = static_cast<long>(static_cast<double>(p.steps_left) / steps_per_second_);
    std::snprintf(eta, sizeof eta, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  }
  std::fprintf(stderr, "\r[%s] step %lld  tau/s3 %.4f  eps1 %.3e  I %.2e  %.0f steps/s  ETA %s  %s   ",
               nameOf(kPhaseWords, p.phase), static_cast<long long>(p.step), p.tau, p.eps1, p.inertial_number,
               steps_per_second_, eta, p.detail.c_str());
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = now;
}

void ProgressLine::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace grainlog::app
