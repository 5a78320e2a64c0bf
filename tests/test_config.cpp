// validate() rejects every invalid value with the key and the value named.
#include <gtest/gtest.h>

#include <functional>

#include "grainlog/engine/config.h"
#include "grainlog/engine/errors.h"

using namespace grainlog;

namespace {

void expectRejected(const std::function<void(EngineConfig&)>& edit, const std::string& key, const std::string& value) {
  EngineConfig c;
  edit(c);
  try {
    validate(c);
    ADD_FAILURE() << key << " = " << value << " was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key + " = " + value), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Config, DefaultsAreValid) { EXPECT_NO_THROW(validate(EngineConfig{})); }

TEST(Config, RejectsEachInvalidValueByName) {
  expectRejected([](EngineConfig& c) { c.grains.count = 1; }, "grains.count", "1");
  expectRejected([](EngineConfig& c) { c.grains.size_ratio = 0.5; }, "grains.size_ratio", "0.5");
  expectRejected([](EngineConfig& c) { c.grains.seed = -3; }, "grains.seed", "-3");
  expectRejected([](EngineConfig& c) { c.contact.kappa = 0; }, "contact.kappa", "0");
  expectRejected([](EngineConfig& c) { c.contact.kappa = -5; }, "contact.kappa", "-5");
  expectRejected([](EngineConfig& c) { c.contact.mu = -0.1; }, "contact.mu", "-0.1");
  expectRejected([](EngineConfig& c) { c.contact.damping_ratio = -1; }, "contact.damping_ratio", "-1");
  expectRejected([](EngineConfig& c) { c.contact.damping_ratio = 100; }, "contact.damping_ratio", "100");
  expectRejected([](EngineConfig& c) { c.time.step_factor = 0; }, "time.step_factor", "0");
  expectRejected([](EngineConfig& c) { c.time.step_factor = 0.5; }, "time.step_factor", "0.5");
  expectRejected([](EngineConfig& c) { c.cell.mass_ratio = 0; }, "cell.mass_ratio", "0");
  expectRejected([](EngineConfig& c) { c.prepare.phi_initial = 0.9; }, "prepare.phi_initial", "0.9");
  expectRejected([](EngineConfig& c) { c.biaxial.dsigma1 = -1e-6; }, "biaxial.dsigma1", "-1e-06");
  expectRejected([](EngineConfig& c) { c.run.threads = 0; }, "run.threads", "0");
  expectRejected([](EngineConfig& c) { c.output.macro_every = 0; }, "output.macro_every", "0");
  expectRejected([](EngineConfig& c) { c.run.protocol = Protocol::kBiaxial; }, "run.protocol", "biaxial");
}

TEST(Config, NumbersAreShownExactlyAndShort) {
  EXPECT_EQ(formatNumber(0.04), "0.04");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatNumber(1e-6), "1e-06");
}
