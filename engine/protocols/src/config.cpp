#include "grainlog/engine/protocols/config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "grainlog/vocabulary/assertions.h"
#include "grainlog/vocabulary/input_error.h"

namespace grainlog {
namespace {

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

constexpr double kPi = 3.14159265358979323846;

// The limits below are estimates of what a scene does before it runs, so
// that a run that cannot work is refused up front rather than failing after
// hours. They use the generated packing's statistics (areas uniform in
// [Amin, r^2 Amin], Dmax = 1) and sigma3 = 1.

// Under a stress sigma a contact carries a force of order sigma D: an
// overlap of about 2 sigma/kappa of a radius on average, and five times
// that on the strongest chains and in the preparation's dynamic compression
// (kappa = 51 and 100 still overshot 0.2 at tau = 4 in a 64-grain test).
// The largest stress is sigma3 + biaxial.stop_tau.
constexpr double kPeakOverlapPerMean = 5.0;

// Estimates are shown to two digits.
std::string estimate(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", x);
  return text;
}

void checkStiffness(const EngineConfig& c) {
  const double largest_stress = 1.0 + (c.run.protocol == Protocol::kPrepare ? 0.0 : c.biaxial.stop_tau);
  const double needed = kPeakOverlapPerMean * 2.0 * largest_stress / c.numerics.max_overlap;
  require(c.contact.kappa > needed, "contact.kappa", c.contact.kappa,
          "too soft for numerics.max_overlap = " + formatNumber(c.numerics.max_overlap) +
              " up to sigma = " + formatNumber(largest_stress) +
              " sigma3 (1 + biaxial.stop_tau): overlaps reach about 2 sigma/kappa "
              "of a radius on average and five times that in the strongest contacts; kappa must exceed " +
              estimate(needed) + " (paper: 1000)");
}

// The cell of a generated packing after preparation (phi ~ 0.84) must
// exceed twice the interaction reach Dmax + skin, as the neighbour list
// requires; small cells come out anisotropic (N = 12 had h_x 15% below the
// estimate), hence the margin.
constexpr double kCellMargin = 1.25;
void checkCellHoldsTheGrains(const EngineConfig& c) {
  if (!c.grains.from_file.empty()) return;  // the file's cell is checked when it is read
  const double r = c.grains.size_ratio;
  const double mean_area = 0.5 * (kPi / 4.0) * (1.0 + 1.0 / (r * r));
  const double side = std::sqrt(static_cast<double>(c.grains.count) * mean_area / 0.84);
  const double reach = 1.0 + c.neighbor.skin / r;
  require(side > kCellMargin * 2.0 * reach, "grains.count", c.grains.count,
          "too few grains: the packed cell would be about " + estimate(side) +
              " Dmax wide; the periodic "
              "neighbour list needs more than twice the interaction reach Dmax + skin = " +
              estimate(reach) + ", with a margin of " + estimate(kCellMargin) + " for the cell's anisotropy");
}

// Without viscous damping nothing takes the gas's energy away: the
// preparation would never come to rest.
void checkPreparationDissipates(const EngineConfig& c) {
  const bool per_mass = c.contact.damping_form == DampingForm::kPerMass;
  const char* key = per_mass ? "contact.damping_per_mass" : "contact.damping_ratio";
  const double level = per_mass ? c.contact.damping_per_mass : c.contact.damping_ratio;
  require(c.run.protocol == Protocol::kBiaxial || level > 0.0, key, level,
          "must be > 0 to prepare a packing: without damping the gas never comes to rest (a biaxial test alone, "
          "from grains.from_file, may run undamped)");
}

// LAMMPS's Berendsen cell rescales stress-controlled sides only.
void checkBerendsenCell(const EngineConfig& c) {
  if (c.cell.control != CellDynamics::kBerendsen) return;
  require(c.biaxial.control == AxisControl::kStress && c.biaxial.lateral_control == AxisControl::kStress,
          "cell.control", std::string("berendsen"),
          "rescales stress-controlled sides only: set biaxial.control = stress and biaxial.lateral_control = stress, "
          "or cell.control = inertial");
}

// A key that only a setting of another key reads, set away from its
// default without that setting: the run would not read it, yet it would
// stand in the run's config and id as if it had (two such runs would write
// the same numbers under two ids). Refused, naming the setting that reads
// it. A value that is not a number is never its default.
void refuseKeysNotRead(const ConfigValues& values) {
  for (const ConfigKey& key : configKeys()) {
    const std::optional<std::string> setting = missingSetting(key.name, values);
    const std::string& value = values.at(key.name);
    if (setting && value != key.default_text)
      throw InputError(invalidValue(key.name, value,
                                    "is read only under " + *setting + ": leave it at its default (" +
                                        key.default_text + ") or set " + *setting));
  }
}

// A value as an error message shows it: a text with a control character
// (which would break the message's line) by that fact.
template <typename T>
std::string shownValue(const T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    if (value.empty()) return "\"\"";
    if (holdsControlCharacter(value)) return "(a text with a control character)";
    return value;
  } else {
    return text(value);
  }
}

// Each key against its own check in the key table: a number within its
// bounds, a text that reads back as INI (a word's value is checked when
// it is parsed).
template <typename T>
void requireInTable(const char* name, const T& value) {
  const ConfigKey* key = findConfigKey(name);
  GRAINLOG_ASSERT(key, "every member of the config is a key of the table");
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    std::optional<std::string> why;
    if constexpr (std::is_arithmetic_v<T>)
      why = numberProblem(*key, static_cast<double>(value));
    else
      why = textProblem(*key, value);
    if (why) throw InputError(invalidValue(name, shownValue(value), *why));
  }
}

void requireKeysInTable(const EngineConfig& c) {
#define GRAINLOG_CONFIG_SECTION(section, Struct)
#define GRAINLOG_CONFIG_SECTION_END(section)
#define GRAINLOG_CONFIG_KEY(section, name, ...) requireInTable(#section "." #name, c.section.name);
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
#undef GRAINLOG_CONFIG_SECTION
}

template <typename T>
std::string valueText(const T& value) {
  if constexpr (std::is_enum_v<T>)
    return nameOf(wordsOf(value), value);
  else
    return text(value);
}

// The cell's oscillation, in elastic times T = 100 sqrt(N) steps: with the
// packing's stiffness ~ kn / 2 per axis, its period is
// P = 2 pi sqrt((1 + r^2) m N) / factor steps, so P / T depends on the mass
// ratio m, r and the step factor only. Measured (N = 64, cell.damping = 0,
// 2e6 steps): with r = 3, m = 1e-3 (P/T = 0.16) and 1 (5.0) prepare and
// load, m = 1e-4 (0.05) and 10 (16) never settle; with r = 1, m = 1e-3
// (0.07) prepares and loads.
constexpr double kLightestCell = 0.06, kHeaviestCell = 10.0;  // bounds on P / T

}  // namespace

// P / T = 2 pi sqrt(2 m m_mean / m_min) / (100 factor); the generated
// packing's m_mean / m_min is (1 + r^2) / 2. The heavy bound is the
// preparation's (a cell that slow never settles); a biaxial test alone may
// load through a heavy cell, which lags the load (docs/tradeoffs.md). A cell
// whose sides are all strain-driven has no dynamics to check.
void checkCellInertia(const EngineConfig& c, double mean_over_min_mass) {
  const bool preparing = c.run.protocol != Protocol::kBiaxial;
  const bool moving =
      preparing || (c.cell.control == CellDynamics::kInertial &&
                    (c.biaxial.control == AxisControl::kStress || c.biaxial.lateral_control == AxisControl::kStress));
  if (!moving) return;
  const double period_per_t =
      2.0 * kPi * std::sqrt(2.0 * mean_over_min_mass * c.cell.mass_ratio) / (100.0 * c.time.step_factor);
  require(!preparing || period_per_t <= kHeaviestCell, "cell.mass_ratio", c.cell.mass_ratio,
          "too heavy: one oscillation of the cell would take " + estimate(period_per_t) +
              " elastic times T = 100 sqrt(N) steps (at most " + formatNumber(kHeaviestCell) +
              "); the cell could not follow the load and the preparation would not settle (paper: 0.001)");
  require(period_per_t >= kLightestCell || c.cell.damping > 0.0, "cell.mass_ratio", c.cell.mass_ratio,
          "too light for an undamped cell: it would ring with a period of " + estimate(period_per_t) + " T (at least " +
              formatNumber(kLightestCell) +
              ") and the load would not settle; raise it "
              "or set cell.damping > 0 (paper: 0.001)");
}

// Steps the biaxial test's stress ramp takes to the imposed stop_tau (an
// early_dsigma1 first, then dsigma1).
double loadingSteps(const BiaxialConfig& b) {
  if (b.early_dsigma1 <= 0.0 || b.early_until_tau <= 0.0) return b.stop_tau / b.dsigma1;
  const double early_tau = std::min(b.early_until_tau, b.stop_tau);
  return early_tau / b.early_dsigma1 + (b.stop_tau - early_tau) / b.dsigma1;
}

// The Berendsen cell's relaxation time, in steps. A side scaled by
// d = [1 - (dt / tau_p)(sigma_ext - sigma_int) / K]^(1/3) strains by
// dt (sigma_ext - sigma_int) / (3 tau_p K) a step, which moves its stress by
// that strain times the packing's stiffness per axis, at most ~ kn / 2 (the
// inertial cell's estimate): the stress error shrinks by 1 - 1/n a step,
// n = 6 tau_p K / (kn dt). Below n = 1 a step overshoots (below 1/2 the
// error grows every step: the run dies with a coordinate no longer finite);
// a cell that relaxes over more than a hundredth of the test's ramp lags the
// imposed stress by more than a hundredth of stop_tau (at tau_p = 1e300
// the sides never move). A real packing is softer than kn / 2, which only
// lengthens the true relaxation: measured on LAMMPS's 2500-grain packing
// (tests/lammps_reference/berendsen_2500, its deck's law, 20000 steps), the
// estimate's n = 0.03 diverges and n = 0.1, 0.3, 1 and 3 run, so the bound
// at 1 keeps a margin of ten.
void checkBerendsenRelaxation(const EngineConfig& c, double lightest_mass) {
  if (c.cell.control != CellDynamics::kBerendsen || c.run.protocol == Protocol::kPrepare) return;
  const double kn = c.contact.kappa;  // sigma3 = 1
  const double dt = c.time.step_factor * std::sqrt(lightest_mass / kn);
  const double relaxation = 6.0 * c.cell.berendsen_time * c.cell.bulk_modulus / (kn * dt);
  const std::string with = " with cell.bulk_modulus = " + formatNumber(c.cell.bulk_modulus) + " and dt = " +
                           estimate(dt) + ": the cell's stress would relax over " + estimate(relaxation) + " steps";
  require(relaxation >= 1.0, "cell.berendsen_time", c.cell.berendsen_time,
          "too short" + with + " (at least 1), so each rescaling would overshoot the imposed stress and the run "
          "diverge; raise it or cell.bulk_modulus (LAMMPS's deck: 1000 dt)");
  const double ramp = loadingSteps(c.biaxial);
  require(relaxation <= ramp / 100.0, "cell.berendsen_time", c.cell.berendsen_time,
          "too long" + with + ", more than a hundredth of the test's ramp to stop_tau (" + estimate(ramp) +
              " steps), so the sides would lag the imposed stress; lower it or cell.bulk_modulus");
}

int64_t snapshotEverySteps(const EngineConfig& config, size_t grain_count) {
  if (config.output.snapshot_every_steps > 0) return config.output.snapshot_every_steps;
  const double elastic_time = 100.0 * std::sqrt(static_cast<double>(grain_count));
  const double factor = config.output.profile == LogProfile::kMinimal ? 100.0 : 1.0;
  return std::max<int64_t>(1, std::llround(factor * elastic_time));
}

double snapshotEveryEps1(const EngineConfig& config) {
  return config.output.profile == LogProfile::kMinimal ? 0.0 : config.output.snapshot_every_eps1;
}

ConfigValues configValues(const EngineConfig& c) {
  ConfigValues values;
#define GRAINLOG_CONFIG_SECTION(section, Struct)
#define GRAINLOG_CONFIG_SECTION_END(section)
#define GRAINLOG_CONFIG_KEY(section, name, ...) values[#section "." #name] = valueText(c.section.name);
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
#undef GRAINLOG_CONFIG_SECTION
  return values;
}

void validate(const EngineConfig& c) {
  refuseKeysNotRead(configValues(c));
  requireKeysInTable(c);

  // Explicit damping is stable while gamma dt / m_ij < 2 for the lightest pair:
  // 2 zeta sqrt(2) factor < 2.
  require(c.contact.damping_ratio * std::sqrt(2.0) * c.time.step_factor < 1.0, "contact.damping_ratio",
          c.contact.damping_ratio,
          "too large for time.step_factor = " + formatNumber(c.time.step_factor) +
              ": the explicit viscous term would be unstable (zeta * sqrt(2) * factor < 1)");
  // gamma_n / m_ij = damping_per_mass: the explicit term is stable while
  // damping_per_mass dt < 2 (checked for a generated packing, whose
  // lightest disk has Dmin = 1 / size_ratio; a packing from a file is
  // checked when its dt is known).
  if (c.contact.damping_form == DampingForm::kPerMass && c.grains.from_file.empty()) {
    const double m_min = kPi / (4.0 * c.grains.size_ratio * c.grains.size_ratio);
    const double dt = c.time.step_factor * std::sqrt(m_min / c.contact.kappa);
    require(c.contact.damping_per_mass * dt < 1.0, "contact.damping_per_mass", c.contact.damping_per_mass,
            "too large for dt = " + estimate(dt) + ": the explicit viscous term would be unstable (rate * dt < 1)");
  }
  if (c.biaxial.early_dsigma1 > 0.0) {
    require(c.biaxial.control == AxisControl::kStress, "biaxial.early_dsigma1", c.biaxial.early_dsigma1,
            "a loading schedule needs biaxial.control = stress");
    require(c.biaxial.early_dsigma1 > c.biaxial.dsigma1, "biaxial.early_dsigma1", c.biaxial.early_dsigma1,
            "must exceed biaxial.dsigma1 (" + formatNumber(c.biaxial.dsigma1) + "): it is the faster start");
    require(c.biaxial.early_until_tau > 0.0 && c.biaxial.early_until_tau < c.biaxial.stop_tau,
            "biaxial.early_until_tau", c.biaxial.early_until_tau,
            "must be in (0, biaxial.stop_tau = " + formatNumber(c.biaxial.stop_tau) + ")");
  } else {
    require(c.biaxial.early_until_tau == 0.0, "biaxial.early_until_tau", c.biaxial.early_until_tau,
            "set only with biaxial.early_dsigma1 > 0");
  }
  // A stress ramp of zero loads nothing: only run.max_steps would stop the test.
  require(c.run.protocol == Protocol::kPrepare || c.biaxial.control != AxisControl::kStress || c.biaxial.dsigma1 > 0.0,
          "biaxial.dsigma1", c.biaxial.dsigma1,
          "must be > 0 under biaxial.control = stress (nothing would load the packing; to hold the axial side, "
          "set biaxial.control = strain with biaxial.strain_rate = 0)");
  require(c.run.protocol != Protocol::kBiaxial || !c.grains.from_file.empty() || !c.grains.from_run.empty(),
          "run.protocol", std::string("biaxial"),
          "a biaxial test alone needs a prepared packing: set grains.from_file or grains.from_run");
  require(c.grains.from_run.empty() || c.run.protocol == Protocol::kBiaxial, "grains.from_run", c.grains.from_run,
          "continues another run's preparation with a biaxial test: set run.protocol = biaxial");
  require(c.grains.from_run.empty() || c.grains.from_file.empty(), "grains.from_run", c.grains.from_run,
          "takes the grains from that run's prepared.h5: leave grains.from_file unset");

  checkStiffness(c);
  checkCellHoldsTheGrains(c);
  checkPreparationDissipates(c);
  checkBerendsenCell(c);
  // A packing from a file is checked with its own masses once it is read.
  if (c.grains.from_file.empty()) {
    checkCellInertia(c, 0.5 * (1.0 + c.grains.size_ratio * c.grains.size_ratio));
    checkBerendsenRelaxation(c, kPi / (4.0 * c.grains.size_ratio * c.grains.size_ratio));
  }
}

}  // namespace grainlog
