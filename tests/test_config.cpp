// validate() rejects every invalid value with the key and the value named.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <type_traits>
#include <vector>

#include "grainlog/engine/protocols/config.h"
#include "grainlog/vocabulary/input_error.h"

using namespace grainlog;

namespace {

// Success when validate() refuses the edited config naming "key = value".
::testing::AssertionResult rejected(const std::function<void(EngineConfig&)>& edit, const std::string& key,
                                    const std::string& value) {
  EngineConfig c;
  edit(c);
  try {
    validate(c);
  } catch (const InputError& e) {
    if (std::string(e.what()).find(key + " = " + value) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the message does not name " << key << " = " << value << ": " << e.what();
  }
  return ::testing::AssertionFailure() << key << " = " << value << " was accepted";
}

}  // namespace

TEST(Config, DefaultsAreValid) {
  EXPECT_NO_THROW(validate(EngineConfig{}));
}

TEST(Config, RejectsEachInvalidValueByName) {
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.grains.count = 1; }, "grains.count", "1"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.grains.size_ratio = 0.5; }, "grains.size_ratio", "0.5"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.grains.seed = -3; }, "grains.seed", "-3"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.kappa = 0; }, "contact.kappa", "0"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.kappa = -5; }, "contact.kappa", "-5"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.mu = -0.1; }, "contact.mu", "-0.1"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.damping_ratio = -1; }, "contact.damping_ratio", "-1"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.damping_ratio = 100; }, "contact.damping_ratio", "100"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.time.step_factor = 0; }, "time.step_factor", "0"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.time.step_factor = 0.5; }, "time.step_factor", "0.5"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.cell.mass_ratio = 0; }, "cell.mass_ratio", "0"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.cell.mass_ratio = 1e-5; }, "cell.mass_ratio", "1e-05"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.cell.mass_ratio = 100; }, "cell.mass_ratio", "100"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.kappa = 10; }, "contact.kappa", "10"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.grains.count = 4; }, "grains.count", "4"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.contact.damping_ratio = 0; }, "contact.damping_ratio", "0"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.prepare.phi_initial = 0.9; }, "prepare.phi_initial", "0.9"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.biaxial.dsigma1 = -1e-6; }, "biaxial.dsigma1", "-1e-06"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.run.threads = 0; }, "run.threads", "0"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.output.macro_every = 0; }, "output.macro_every", "0"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.run.protocol = Protocol::kBiaxial; }, "run.protocol", "biaxial"));
}

TEST(Config, TheFastPreparationAndTheLoadingScheduleAreChecked) {
  const double nan = std::nan("");
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.prepare.fire_alpha = 1.0; }, "prepare.fire_alpha", "1"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.prepare.fire_alpha = -1e-3; }, "prepare.fire_alpha", "-0.001"));
  EXPECT_TRUE(rejected([nan](EngineConfig& c) { c.prepare.fire_alpha = nan; }, "prepare.fire_alpha", "nan"));
  auto schedule = [](double early, double until) {
    return [early, until](EngineConfig& c) {
      c.biaxial.early_dsigma1 = early;
      c.biaxial.early_until_tau = until;
    };
  };
  EXPECT_NO_THROW({
    EngineConfig c;
    schedule(1e-5, 1.1)(c);
    validate(c);
  });
  EXPECT_TRUE(rejected(schedule(1e-6, 1.1), "biaxial.early_dsigma1", "1e-06"));  // not faster than dsigma1
  EXPECT_TRUE(rejected(schedule(-1e-5, 0.0), "biaxial.early_dsigma1", "-1e-05"));
  EXPECT_TRUE(rejected(schedule(1e-5, 0.0), "biaxial.early_until_tau", "0"));
  EXPECT_TRUE(rejected(schedule(1e-5, 4.0), "biaxial.early_until_tau", "4"));  // at stop_tau
  EXPECT_TRUE(rejected(schedule(1e-5, nan), "biaxial.early_until_tau", "nan"));
  EXPECT_TRUE(rejected(schedule(0.0, 1.1), "biaxial.early_until_tau", "1.1"));  // without a faster start
  EXPECT_TRUE(rejected(
      [&](EngineConfig& c) {
        schedule(1e-5, 1.1)(c);
        c.biaxial.control = AxisControl::kStrainRate;
        c.biaxial.strain_rate = 1e-5;
      },
      "biaxial.early_dsigma1", "1e-05"));
}

TEST(Config, LammpsFormsAreCheckedWhereTheyApply) {
  // LAMMPS's damping rate: >= 0, > 0 to prepare, and stable for the step.
  auto per_mass = [](double rate) {
    return [rate](EngineConfig& c) {
      c.contact.damping_form = DampingForm::kPerMass;
      c.contact.damping_per_mass = rate;
    };
  };
  EXPECT_TRUE(rejected(per_mass(-1.0), "contact.damping_per_mass", "-1"));
  EXPECT_TRUE(rejected(per_mass(0.0), "contact.damping_per_mass", "0"));
  EXPECT_TRUE(rejected(per_mass(1e5), "contact.damping_per_mass", "100000"));
  EngineConfig lammps;
  per_mass(132.7)(lammps);
  EXPECT_NO_THROW(validate(lammps));
  // zeta, which per_mass does not read, set all the same: refused.
  EXPECT_TRUE(rejected(
      [&](EngineConfig& c) {
        per_mass(132.7)(c);
        c.contact.damping_ratio = 0.0;
      },
      "contact.damping_ratio", "0"));
  // The Berendsen cell rescales stress-controlled sides only.
  auto berendsen = [](EngineConfig& c) { c.cell.control = CellDynamics::kBerendsen; };
  EXPECT_TRUE(rejected(
      [&](EngineConfig& c) {
        berendsen(c);
        c.biaxial.control = AxisControl::kStrainRate;
      },
      "cell.control", "berendsen"));
  EXPECT_TRUE(rejected(
      [&](EngineConfig& c) {
        berendsen(c);
        c.biaxial.lateral_control = AxisControl::kStrainRate;
      },
      "cell.control", "berendsen"));
  EXPECT_TRUE(rejected(
      [&](EngineConfig& c) {
        berendsen(c);
        c.cell.berendsen_time = 0.0;
      },
      "cell.berendsen_time", "0"));
  EXPECT_TRUE(rejected(
      [&](EngineConfig& c) {
        berendsen(c);
        c.cell.bulk_modulus = -200.0;
      },
      "cell.bulk_modulus", "-200"));
  EngineConfig cell;
  berendsen(cell);
  EXPECT_NO_THROW(validate(cell));
}

// The Berendsen cell's relaxation against the step (shorter than a step: it
// overshoots and diverges) and against the test's ramp (longer than a
// hundredth of it: the sides lag the load, and at 1e300 never move).
TEST(Config, TheBerendsenCellRelaxesWithinTheTestAndNotFasterThanAStep) {
  const auto berendsen = [](double time, double modulus) {
    return [=](EngineConfig& c) {
      c.cell.control = CellDynamics::kBerendsen;
      c.cell.berendsen_time = time;
      c.cell.bulk_modulus = modulus;
    };
  };
  EXPECT_TRUE(rejected(berendsen(1e-300, 200.0), "cell.berendsen_time", "1e-300"));
  EXPECT_TRUE(rejected(berendsen(1e-6, 200.0), "cell.berendsen_time", "1e-06"));
  EXPECT_TRUE(rejected(berendsen(1.0, 1e-300), "cell.berendsen_time", "1"));
  EXPECT_TRUE(rejected(berendsen(1e300, 200.0), "cell.berendsen_time", "1e+300"));
  // LAMMPS's deck (Pdamp = 1000 dt, K = 200) and the defaults run.
  EngineConfig lammps;
  const double lightest = std::acos(-1.0) / 36.0;  // a generated packing's, Dmin = 1/3
  berendsen(1000.0 * 0.04 * std::sqrt(lightest / 1000.0), 200.0)(lammps);
  EXPECT_NO_THROW(validate(lammps));
  // The lag's bound follows the test's ramp: a slower ramp takes a slower cell.
  EngineConfig slow_cell;
  berendsen(2000.0, 200.0)(slow_cell);
  EXPECT_TRUE(rejected(berendsen(2000.0, 200.0), "cell.berendsen_time", "2000"));
  slow_cell.biaxial.dsigma1 = 1e-9;
  EXPECT_NO_THROW(validate(slow_cell));
  // A preparation alone never uses the Berendsen cell.
  EngineConfig preparation;
  berendsen(1e300, 200.0)(preparation);
  preparation.run.protocol = Protocol::kPrepare;
  EXPECT_NO_THROW(validate(preparation));
}

TEST(Config, TheLimitsLeaveRoomForWhatRunsStably) {
  // Measured to run (tests, docs/tradeoffs.md): these must stay accepted.
  const std::vector<std::function<void(EngineConfig&)>> accepted = {
      [](EngineConfig& c) { c.contact.kappa = 300; },
      [](EngineConfig& c) { c.contact.kappa = 1e6; },
      [](EngineConfig& c) { c.contact.mu = 0; },
      [](EngineConfig& c) { c.contact.mu = 1e9; },
      [](EngineConfig& c) { c.contact.damping_ratio = 1; },
      [](EngineConfig& c) { c.grains.count = 16; },
      [](EngineConfig& c) { c.grains.count = 45000; },
      [](EngineConfig& c) { c.grains.size_ratio = 1; },
      [](EngineConfig& c) { c.grains.size_ratio = 10; },
      [](EngineConfig& c) { c.cell.mass_ratio = 1; },
      [](EngineConfig& c) {
        c.cell.mass_ratio = 1e-6;
        c.cell.damping = 0.5;
      },
      [](EngineConfig& c) { c.biaxial.dsigma1 = 1e-9; },
      [](EngineConfig& c) { c.biaxial.dsigma1 = 1e-3; },
      [](EngineConfig& c) { c.prepare.phi_initial = 0.001; },
      [](EngineConfig& c) {
        c.run.protocol = Protocol::kBiaxial;
        c.grains.from_file = "p.h5";
        c.contact.damping_ratio = 0;
      },
  };
  for (size_t k = 0; k < accepted.size(); ++k) {
    EngineConfig c;
    accepted[k](c);
    EXPECT_NO_THROW(validate(c)) << "case " << k;
  }
}

TEST(Config, NumbersAreShownExactlyAndShort) {
  EXPECT_EQ(formatNumber(0.04), "0.04");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatNumber(1e-6), "1e-06");
}

namespace {

// Each number key of the table with a way to set its member: the table
// expanded here as the engine's config expands it.
struct NumberMember {
  const char* name;
  std::function<void(EngineConfig&, double)> set;
};

template <typename T>
void assign(T& member, double value) {
  if constexpr (std::is_arithmetic_v<T>) member = static_cast<T>(value);
}

template <typename T>
constexpr bool isNumber(const T*) {
  return std::is_arithmetic_v<T>;
}

std::vector<NumberMember> numberMembers() {
  std::vector<NumberMember> members;
  const EngineConfig probe;
#define GRAINLOG_CONFIG_SECTION(section, Struct)
#define GRAINLOG_CONFIG_SECTION_END(section)
#define GRAINLOG_CONFIG_KEY(section, name, ...)                                                      \
  if (isNumber(&probe.section.name))                                                               \
    members.push_back({#section "." #name, [](EngineConfig& c, double v) { assign(c.section.name, v); }});
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
#undef GRAINLOG_CONFIG_SECTION
  return members;
}

}  // namespace

TEST(ConfigKeys, TheConfigsMembersAreTheTablesKeysAtTheirDefaults) {
  const ConfigValues values = configValues(EngineConfig{});
  ASSERT_EQ(values.size(), configKeys().size());
  for (const ConfigKey& key : configKeys()) {
    ASSERT_TRUE(values.count(key.name)) << key.name;
    EXPECT_EQ(values.at(key.name), key.default_text) << key.name;
    EXPECT_FALSE(numberProblem(key, key.kind == KeyKind::kReal || key.kind == KeyKind::kInteger
                                        ? std::stod(key.default_text)
                                        : 0.0))
        << key.name << "'s default is outside its own check";
    EXPECT_EQ(findConfigKey(key.name), &key);
  }
  EXPECT_EQ(findConfigKey("contact.no_such_key"), nullptr);
}

TEST(ConfigKeys, EveryNumberKeyIsCheckedAtItsBoundsAsTheTableSays) {
  const std::vector<NumberMember> members = numberMembers();
  ASSERT_GT(members.size(), 30u);
  for (const NumberMember& m : members) {
    const ConfigKey& key = *findConfigKey(m.name);
    ASSERT_TRUE(key.check.numeric) << m.name;
    const auto refuses = [&](double value, const std::string& shown) {
      return rejected([&](EngineConfig& c) { m.set(c, value); }, m.name, shown);
    };
    const bool integer = key.kind == KeyKind::kInteger;
    if (key.check.low > -kUnbounded) {
      const double outside = key.check.low_closed ? key.check.low - 1 : key.check.low;
      EXPECT_TRUE(refuses(outside, integer ? std::to_string(static_cast<int64_t>(outside)) : formatNumber(outside)));
    }
    if (key.check.high < kUnbounded) {
      const double outside = key.check.high_closed ? key.check.high + 1 : key.check.high;
      EXPECT_TRUE(refuses(outside, integer ? std::to_string(static_cast<int64_t>(outside)) : formatNumber(outside)));
    }
    if (!integer) {
      EXPECT_TRUE(refuses(std::nan(""), "nan"));
    }
    // The values every option meets: each one its check refuses, validate refuses naming the key.
    for (const double value : {std::nan(""), kUnbounded, -kUnbounded, 0.0, -1.0, 1e300}) {
      if (integer && !std::isfinite(value)) continue;  // no integer holds them
      if (integer && std::fabs(value) > 9e18) continue;
      if (!numberProblem(key, value)) continue;
      EXPECT_TRUE(refuses(value, integer ? std::to_string(static_cast<int64_t>(value)) : formatNumber(value)));
    }
  }
}

TEST(ConfigKeys, ATextKeyMustReadBackAsIni) {
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.grains.from_file = "a\nb.h5"; }, "grains.from_file",
                       "(a text with a control character)"));
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.output.dir = ""; }, "output.dir", "\"\""));
}

TEST(ConfigKeys, AKeyReadOnlyUnderASettingIsRefusedAwayFromItsDefaultWithoutIt) {
  for (const ConfigKey& key : configKeys()) {
    if (!key.read_under.setting) continue;
    ConfigValues values = configValues(EngineConfig{});
    EXPECT_EQ(missingSetting(key.name, values).has_value(),
              values.at(key.read_under.setting) != key.read_under.value)
        << key.name;
    values[key.read_under.setting] = key.read_under.value;
    EXPECT_FALSE(missingSetting(key.name, values)) << key.name;
  }
  EXPECT_TRUE(rejected([](EngineConfig& c) { c.cell.berendsen_time = 2.0; }, "cell.berendsen_time", "2"));
}
