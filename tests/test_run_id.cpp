// The run id (log_format/run_id.h): one id for runs that write the same
// numbers, another for any run that would not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "grainlog/log_format/run_id.h"

namespace {

using grainlog::log::runIdOf;

const std::vector<double> kRadius{0.5, 0.7, 0.6};
const std::vector<double> kMass{0.785, 1.539, 1.131};

std::string config(const std::string& extra_numerics, const std::string& extra_run = "", const std::string& mu = "0.3",
                   const std::string& precision = "double") {
  return "[run]\nprotocol = biaxial\n" + extra_run + "[contact]\nmu = " + mu +
         "\n[numerics]\nprecision = " + precision + "\n" + extra_numerics;
}

TEST(RunId, SettingsThatLeaveTheNumbersAloneKeepIt) {
  const std::string id = runIdOf(config(""), kRadius, kMass);
  ASSERT_EQ(id.size(), 16u);
  EXPECT_EQ(runIdOf(config("pair_kernel = scalar\n"), kRadius, kMass), id);
  EXPECT_EQ(runIdOf(config("pair_kernel = vector\n"), kRadius, kMass), id);
  EXPECT_EQ(runIdOf(config("", "threads = 7\nmax_steps = 100\n"), kRadius, kMass), id);
  EXPECT_EQ(runIdOf(config("") + "[output]\ndir = elsewhere\nmacro_every = 50\n", kRadius, kMass), id);
  EXPECT_EQ(runIdOf("# a comment\n" + config(""), kRadius, kMass), id);
}

TEST(RunId, AnySettingOrGrainThatChangesTheNumbersChangesIt) {
  const std::string id = runIdOf(config(""), kRadius, kMass);
  EXPECT_NE(runIdOf(config("", "", "0.3", "mixed"), kRadius, kMass), id);
  EXPECT_NE(runIdOf(config("", "", "0.4"), kRadius, kMass), id);
  std::vector<double> radius = kRadius;
  radius[1] = std::nextafter(radius[1], 1.0);  // one bit of one grain
  EXPECT_NE(runIdOf(config(""), radius, kMass), id);
  std::vector<double> mass = kMass;
  mass[2] = std::nextafter(mass[2], 2.0);
  EXPECT_NE(runIdOf(config(""), kRadius, mass), id);
}

// The engine writes these keys only away from their defaults, so a config
// without them (every log made before they existed among them) is read at
// the default: the paper's preparation and loading, a different experiment
// from a run that set them.
TEST(RunId, AKeyWrittenOnlyAwayFromItsDefaultIsReadAtItsDefault) {
  const auto keys = grainlog::log::settingKeysInEffect(config(""));
  EXPECT_EQ(keys.at("prepare.fire_alpha"), "0");
  EXPECT_EQ(keys.at("biaxial.early_dsigma1"), "0");
  EXPECT_EQ(keys.at("biaxial.early_until_tau"), "0");
  EXPECT_EQ(keys.at("contact.cell_motion"), "included");
  const auto steered = grainlog::log::settingKeysInEffect(config("") + "[prepare]\nfire_alpha = 0.001\n");
  EXPECT_EQ(steered.at("prepare.fire_alpha"), "0.001");
  EXPECT_NE(runIdOf(config("") + "[prepare]\nfire_alpha = 0.001\n", kRadius, kMass),
            runIdOf(config(""), kRadius, kMass));
}

// Definition 2: the keys the run reads and the state it starts from.
grainlog::log::RunIdInputs inputs(const std::string& extra, const std::string& state = "0123456789abcdef") {
  return {2, config("") + extra, state, kRadius, kMass};
}

TEST(RunId, TheSecondDefinitionHashesWhatTheRunReads) {
  using grainlog::log::runIdOf;
  const std::string id = runIdOf(inputs(""));
  ASSERT_EQ(id.size(), 16u);
  // The grains' keys: the initial state stands for what they make or name.
  EXPECT_EQ(runIdOf(inputs("[grains]\nseed = 2\nfrom_file = /a/copy/elsewhere.h5\n")), id);
  EXPECT_NE(runIdOf(inputs("", "fedcba9876543210")), id) << "another initial state is another run";
  // The macro interval sets the inertial-number stop rule's: it moves numbers.
  EXPECT_NE(runIdOf(inputs("[output]\nmacro_every = 500\n")), runIdOf(inputs("[output]\nmacro_every = 100\n")));
  EXPECT_EQ(runIdOf(inputs("[output]\ndir = x\n")), id);
  // A biaxial test alone does not read the preparation's keys; a key read
  // only under another's setting is not read without it.
  EXPECT_EQ(runIdOf(inputs("[prepare]\nphi_initial = 0.5\n")), id);
  EXPECT_EQ(runIdOf(inputs("[cell]\nberendsen_time = 7\n")), id);
  EXPECT_NE(runIdOf(inputs("[cell]\ncontrol = berendsen\nberendsen_time = 7\n")),
            runIdOf(inputs("[cell]\ncontrol = berendsen\nberendsen_time = 8\n")));
  EXPECT_NE(runIdOf(inputs("[contact]\nkappa = 100\n")), id);
  // Both definitions are checked as they were made.
  grainlog::log::RunIdInputs first = inputs("");
  first.definition = 1;
  EXPECT_TRUE(grainlog::log::runIdNames(runIdOf(config(""), kRadius, kMass), first));
  EXPECT_FALSE(grainlog::log::runIdNames(id, first));
  EXPECT_TRUE(grainlog::log::runIdNames(id, inputs("")));
}

}  // namespace
