#include "grainlog/engine/config.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "grainlog/engine/errors.h"

namespace grainlog {
namespace {

// Largest step factor at which a contact between the two lightest grains
// still spans more than 10 steps: its duration is pi sqrt(m_min / (2 kn)),
// i.e. 2.22 / factor steps.
constexpr double kMaxStepFactor = 0.2;

template <typename T>
std::string text(const T& value) {
  if constexpr (std::is_floating_point_v<T>)
    return formatNumber(value);
  else if constexpr (std::is_integral_v<T>)
    return std::to_string(value);
  else
    return std::string(value);
}

template <typename T>
void require(bool ok, const char* key, T value, const std::string& why) {
  if (!ok) throw InputError(invalidValue(key, text(value), why));
}

void requirePositive(const char* key, double value) {
  require(std::isfinite(value) && value > 0.0, key, value, "must be a finite number > 0");
}

void requireNonNegative(const char* key, double value) {
  require(std::isfinite(value) && value >= 0.0, key, value, "must be a finite number >= 0");
}

}  // namespace

int64_t snapshotEverySteps(const EngineConfig& config, size_t grain_count) {
  if (config.output.snapshot_every_steps > 0) return config.output.snapshot_every_steps;
  return std::max<int64_t>(1, std::llround(100.0 * std::sqrt(static_cast<double>(grain_count))));
}

const char* protocolName(Protocol protocol) {
  switch (protocol) {
    case Protocol::kPrepare: return "prepare";
    case Protocol::kBiaxial: return "biaxial";
    case Protocol::kPrepareThenBiaxial: return "prepare+biaxial";
  }
  return "?";
}

void validate(const EngineConfig& c) {
  require(c.grains.count >= 2, "grains.count", c.grains.count, "needs at least 2 grains");
  require(c.grains.count <= (int64_t{1} << 31), "grains.count", c.grains.count, "grain ids are 32-bit");
  require(c.grains.seed >= 0, "grains.seed", c.grains.seed, "must be >= 0");
  require(std::isfinite(c.grains.size_ratio) && c.grains.size_ratio >= 1.0, "grains.size_ratio",
          c.grains.size_ratio, "Dmax / Dmin must be >= 1 (Dmax smaller than Dmin)");

  requirePositive("contact.kappa", c.contact.kappa);
  requirePositive("contact.stiffness_ratio", c.contact.stiffness_ratio);
  requireNonNegative("contact.mu", c.contact.mu);
  requireNonNegative("contact.damping_ratio", c.contact.damping_ratio);

  requirePositive("time.step_factor", c.time.step_factor);
  require(c.time.step_factor <= kMaxStepFactor, "time.step_factor", c.time.step_factor,
          "too large: a contact would last fewer than 11 steps and go unresolved (at most 0.2; paper: 0.04)");
  // Explicit damping is stable while gamma dt / m_ij < 2 for the lightest pair:
  // 2 zeta sqrt(2) factor < 2.
  require(c.contact.damping_ratio * std::sqrt(2.0) * c.time.step_factor < 1.0, "contact.damping_ratio",
          c.contact.damping_ratio, "too large for time.step_factor = " + formatNumber(c.time.step_factor) +
                                       ": the explicit viscous term would be unstable (zeta * sqrt(2) * factor < 1)");

  requirePositive("cell.mass_ratio", c.cell.mass_ratio);
  requireNonNegative("cell.damping", c.cell.damping);
  requirePositive("neighbor.skin", c.neighbor.skin);
  require(c.neighbor.skin <= 10.0, "neighbor.skin", c.neighbor.skin, "more than 10 Dmin is never useful");

  require(std::isfinite(c.prepare.phi_initial) && c.prepare.phi_initial > 0.0 && c.prepare.phi_initial <= 0.6,
          "prepare.phi_initial", c.prepare.phi_initial,
          "must be in (0, 0.6]: a random gas of disks cannot be placed denser");
  requirePositive("prepare.inertial_number", c.prepare.inertial_number);
  requirePositive("prepare.stress_tolerance", c.prepare.stress_tolerance);
  requirePositive("prepare.velocity_tolerance", c.prepare.velocity_tolerance);
  requirePositive("prepare.force_tolerance", c.prepare.force_tolerance);
  require(c.prepare.check_every >= 1, "prepare.check_every", c.prepare.check_every, "must be >= 1");
  require(c.prepare.max_steps >= 1, "prepare.max_steps", c.prepare.max_steps, "must be >= 1");

  requireNonNegative("biaxial.dsigma1", c.biaxial.dsigma1);
  requirePositive("biaxial.stop_tau", c.biaxial.stop_tau);
  requirePositive("biaxial.stop_eps1", c.biaxial.stop_eps1);
  requirePositive("biaxial.stop_inertial_number", c.biaxial.stop_inertial_number);

  require(c.run.max_steps >= 0, "run.max_steps", c.run.max_steps, "must be >= 0");
  require(c.run.threads >= 1 && c.run.threads <= 1024, "run.threads", c.run.threads, "must be in [1, 1024]");
  require(c.run.protocol != Protocol::kBiaxial || !c.grains.from_file.empty(), "run.protocol",
          std::string("biaxial"), "a biaxial test alone needs a prepared packing: set grains.from_file");
  require(!c.output.dir.empty(), "output.dir", std::string("\"\""), "must name a directory");
  require(c.output.macro_every >= 1, "output.macro_every", c.output.macro_every, "must be >= 1");
  require(c.output.snapshot_every_steps >= 0, "output.snapshot_every_steps", c.output.snapshot_every_steps,
          "must be >= 0 (0: 100 sqrt(N))");
  requireNonNegative("output.snapshot_every_eps1", c.output.snapshot_every_eps1);
  requirePositive("output.snapshot_max_inertial_number", c.output.snapshot_max_inertial_number);
  require(c.output.event_force_bits >= 0 && c.output.event_force_bits <= 23, "output.event_force_bits",
          c.output.event_force_bits, "must be 0..23 (23: float32 exactly)");
  require(std::isfinite(c.numerics.max_overlap) && c.numerics.max_overlap > 0.0 && c.numerics.max_overlap <= 1.0,
          "numerics.max_overlap", c.numerics.max_overlap, "must be in (0, 1]");
}

}  // namespace grainlog
