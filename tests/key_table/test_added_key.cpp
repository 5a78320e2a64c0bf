// A config key declared once reaches every reader of keys. This test's
// build adds the keys of config_key_probe.def to the key table
// (GRAINLOG_EXTRA_CONFIG_KEYS) and compiles the table, the engine's config
// and its command line with them; nothing else names them. Each test below
// is one reader: the program's options and --help, validate, the config a
// run writes, the run id, resume, the preparation's continuation, the
// campaign's file and drift, and the ensembles' check.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "../../engine/app/cli.h"
#include "grainlog/campaign/campaign_spec.h"
#include "grainlog/campaign/config_drift.h"
#include "grainlog/campaign/run_plan.h"
#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/vocabulary/config_keys.h"
#include "grainlog/vocabulary/input_error.h"

using namespace grainlog;
namespace fs = std::filesystem;

namespace {

app::CommandLine parse(std::vector<std::string> args) {
  args.insert(args.begin(), "grainlog-sim");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  return app::parseCommandLine(static_cast<int>(argv.size()), argv.data());
}

// The message of the InputError that `action` throws ("" if none).
std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class AddedKey : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("grainlog_added_key_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(AddedKey, IsInTheTableWithItsDefaultUnitAndRoles) {
  const ConfigKey* key = findConfigKey("probe.stiffness");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->default_text, "2.5");
  EXPECT_EQ(std::string(key->unit), "sigma3");
  EXPECT_TRUE(key->has(kNumbers) && key->has(kPreparing));
  EXPECT_EQ(configKeys().back().name, "probe.mode");
  EXPECT_EQ(quietKeyDefaults().at("probe.mode"), "stress");
}

TEST_F(AddedKey, IsAMemberOfTheConfigAtItsDefault) {
  const EngineConfig c;
  EXPECT_EQ(c.probe.stiffness, 2.5);
  EXPECT_EQ(c.probe.mode, AxisControl::kStress);
  EXPECT_EQ(configValues(c).at("probe.stiffness"), "2.5");
}

TEST_F(AddedKey, IsAnOptionWithItsHelp) {
  const std::string help = app::helpText();
  const size_t option = help.find("--probe.stiffness arg (=2.5)");
  ASSERT_NE(option, std::string::npos);
  const std::string line = help.substr(option, help.find("--probe.mode", option) - option);
  EXPECT_NE(line.find("a number key that only"), std::string::npos) << line;
  EXPECT_NE(line.find("[sigma3]"), std::string::npos) << line;
  EXPECT_NE(help.find("--probe.mode arg (=stress)"), std::string::npos);
  const app::CommandLine cl = parse({"--probe.stiffness=4", "--probe.mode=strain"});
  EXPECT_EQ(cl.config.probe.stiffness, 4.0);
  EXPECT_EQ(cl.config.probe.mode, AxisControl::kStrainRate);
  EXPECT_NE(refusal([] { parse({"--probe.mode=sideways"}); }).find("probe.mode = sideways: must be stress or strain"),
            std::string::npos);
}

TEST_F(AddedKey, IsReadFromAConfigFileAndWrittenIntoTheRunsConfig) {
  write(dir_ / "run.ini", "[probe]\nstiffness = 3.25\n");
  const app::CommandLine given = parse({(dir_ / "run.ini").string()});
  EXPECT_EQ(given.config.probe.stiffness, 3.25);
  EXPECT_NE(given.resolved_ini.find("[probe]\nstiffness = 3.25\n"), std::string::npos) << given.resolved_ini;
  // A quiet key stays out of the config at its default, and is written away from it.
  EXPECT_EQ(given.resolved_ini.find("mode ="), std::string::npos);
  EXPECT_NE(parse({"--probe.mode=strain"}).resolved_ini.find("mode = strain\n"), std::string::npos);
}

TEST_F(AddedKey, IsCheckedByValidate) {
  EngineConfig c;
  c.probe.stiffness = -1.0;
  EXPECT_NE(refusal([&] { validate(c); }).find("probe.stiffness = -1: must be a finite number > 0"),
            std::string::npos);
  c.probe.stiffness = 1.0;
  EXPECT_NO_THROW(validate(c));
}

TEST_F(AddedKey, IsInTheRunsIdentityWhereTheRunReadsIt) {
  const std::string ini = parse({"--probe.stiffness=4", "--probe.mode=strain"}).resolved_ini;
  const std::string identity = log::readKeysIdentity(ini);
  EXPECT_NE(identity.find("probe.stiffness = 4\n"), std::string::npos);
  EXPECT_NE(identity.find("probe.mode = strain\n"), std::string::npos);
  // A test-phase key is no part of a preparation's identity.
  const std::string prepared = log::readKeysIdentity(
      parse({"--probe.mode=strain", "--run.protocol=prepare"}).resolved_ini);
  EXPECT_EQ(prepared.find("probe.mode"), std::string::npos);
  EXPECT_NE(prepared.find("probe.stiffness = 2.5\n"), std::string::npos);
  log::RunIdInputs a{log::kRunIdDefinition, ini, "digest", {0.5}, {1.0}};
  log::RunIdInputs b = a;
  b.config_ini = parse({"--probe.stiffness=5", "--probe.mode=strain"}).resolved_ini;
  EXPECT_NE(log::runIdOf(a), log::runIdOf(b));
}

TEST_F(AddedKey, CannotChangeOnResume) {
  EXPECT_NE(refusal([&] { parse({"--resume", (dir_ / "log").string(), "--probe.stiffness=3"}); })
                .find("probe.stiffness = 3: cannot change when resuming; only run.max_steps and run.threads can"),
            std::string::npos);
}

TEST_F(AddedKey, IsKeptByATestThatContinuesAPreparation) {
  log::RunHeader header;
  header.config_ini = parse({"--probe.stiffness=4"}).resolved_ini;
  header.radius = {0.5};
  header.mass = {1.0};
  fs::create_directories(dir_ / "source");
  log::writeRunHeader((dir_ / "source" / "header.h5").string(), header);
  const std::vector<std::string> continuing{"--grains.from_run=" + (dir_ / "source").string(), "--run.protocol=biaxial"};
  std::vector<std::string> same = continuing, other = continuing, test_only = continuing;
  same.push_back("--probe.stiffness=4");
  other.push_back("--probe.stiffness=5");
  test_only.push_back("--probe.stiffness=4");
  test_only.push_back("--probe.mode=strain");
  EXPECT_EQ(refusal([&] { parse(same); }), "");
  EXPECT_NE(refusal([&] { parse(other); }).find("probe.stiffness = 5 (4 there)"), std::string::npos);
  // probe.mode is no preparation key: the test may set it as it likes.
  EXPECT_EQ(refusal([&] { parse(test_only); }), "");
}

TEST_F(AddedKey, IsComparedByTheCampaignAndLeftToIt) {
  write(dir_ / "base.ini", "[probe]\nstiffness = 3\n");
  const std::string campaign =
      "[campaign]\nname = c\nbase = base.ini\noutput = runs\n[group.g]\ngrains = 100\ndsigma1 = 1e-5\nsamples = 1\n";
  std::istringstream in(campaign);
  const campaign::CampaignSpec spec = campaign::parseCampaign(in, dir_);
  const std::vector<campaign::PlannedRun> runs = campaign::planRuns(spec);
  ASSERT_EQ(runs.size(), 1u);
  const std::string logged = parse({"--grains.count=100", "--grains.seed=" + std::to_string(runs[0].seed),
                                    "--biaxial.dsigma1=1e-5", "--probe.stiffness=4"})
                                 .resolved_ini;
  write(runs[0].dir / "run.ini", logged);
  const std::vector<campaign::ConfigDrift> drift = campaign::configDrift(spec, runs[0]);
  ASSERT_EQ(drift.size(), 1u) << campaign::describeDrift(drift);
  EXPECT_EQ(drift[0].key, "probe.stiffness");
  EXPECT_EQ(drift[0].logged, "4");
  // A group may set it as any engine key.
  std::istringstream with_key(campaign + "probe.stiffness = 6\n");
  EXPECT_EQ(campaign::parseCampaign(with_key, dir_).groups[0].overrides.at(0).first, "probe.stiffness");
}

TEST_F(AddedKey, TellsExperimentsApartAndIsAtItsDefaultWhereAConfigLacksIt) {
  const ConfigValues a = log::settingKeysInEffect(parse({"--probe.stiffness=4"}).resolved_ini);
  ConfigValues older = a;  // a config from before the key: its run behaved as the default
  older.erase("probe.stiffness");
  const ExperimentComparison c = compareExperiments(a, older);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0].key, "probe.stiffness");
  EXPECT_EQ(c.differences[0].second, "2.5");
  EXPECT_TRUE(c.not_comparable.empty());
  ConfigValues at_default = a;
  at_default["probe.stiffness"] = "2.5";
  EXPECT_TRUE(compareExperiments(at_default, older).differences.empty());
}
