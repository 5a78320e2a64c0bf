// grainlog-sim driven as a user drives it: help, bad input, overwrite
// protection, outputs, and byte-identical reruns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "grainlog/log_format/run_id.h"
#include "grainlog/vocabulary/config_keys.h"
#include "grainlog/log_format/run_log.h"
#include "program_runner.h"

namespace fs = std::filesystem;

namespace {

using grainlog::testing::Result;

class Cli : public grainlog::testing::ScratchDirectory {
 protected:
  Result run(const std::string& args) const { return runProgram(GRAINLOG_SIM, args); }
  static std::string read(const fs::path& path) { return grainlog::testing::readFile(path); }

  // A tiny prepare+biaxial run that finishes in about a second.
  std::string tiny(const std::string& run_dir) const {
    return "--grains.count=60 --biaxial.dsigma1=1e-4 --biaxial.stop_tau=0.3 --output.macro_every=500 "
           "--output.dir=" +
           out(run_dir);
  }

  // Success when `args` exit with 2, a message containing `fragment`, and nothing written.
  ::testing::AssertionResult badInput(const std::string& args, const std::string& fragment) const {
    const Result r = run(args + " --output.dir=" + out("never"));
    if (r.exit_code != 2) return ::testing::AssertionFailure() << args << ": exit " << r.exit_code << "\n" << r.output;
    if (r.output.find(fragment) == std::string::npos)
      return ::testing::AssertionFailure() << args << ": the message lacks '" << fragment << "'\n" << r.output;
    if (fs::exists(out("never"))) return ::testing::AssertionFailure() << args << ": bad input must write nothing";
    return ::testing::AssertionSuccess();
  }
};

}  // namespace

TEST_F(Cli, HelpListsEveryRequiredKeyWithDefault) {
  const Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* key : {"grains.count",
                          "grains.size_ratio",
                          "grains.seed",
                          "grains.from_file",
                          "contact.kappa",
                          "contact.mu",
                          "contact.damping_ratio",
                          "time.step_factor",
                          "cell.mass_ratio",
                          "cell.damping",
                          "biaxial.dsigma1",
                          "biaxial.stop_tau",
                          "biaxial.stop_eps1",
                          "biaxial.stop_inertial_number",
                          "run.protocol",
                          "run.max_steps",
                          "run.threads",
                          "output.dir",
                          "output.macro_every",
                          "contact.lever_arm",
                          "contact.tangential_spring",
                          "contact.damping_form",
                          "contact.damping_per_mass",
                          "contact.normal_force",
                          "cell.control",
                          "cell.berendsen_time",
                          "cell.bulk_modulus",
                          "biaxial.control",
                          "biaxial.strain_rate",
                          "biaxial.lateral_control",
                          "biaxial.lateral_strain_rate"})
    EXPECT_NE(r.output.find(std::string("--") + key + " arg (="), std::string::npos) << key;
  EXPECT_NE(r.output.find("contact.kappa arg (=1000)"), std::string::npos);
  EXPECT_NE(r.output.find("biaxial.dsigma1 arg (=1e-06)"), std::string::npos);
}

TEST_F(Cli, RejectsBadInputWithKeyValueAndExitTwo) {
  write("unknown.ini", "[grains]\ncount = 100\ncolour = red\n");
  EXPECT_TRUE(badInput(out("unknown.ini"), "grains.colour"));
  EXPECT_TRUE(badInput("--grains.colour=red", "grains.colour"));
  EXPECT_TRUE(badInput("--grains.count=1", "grains.count = 1"));
  EXPECT_TRUE(badInput("--grains.count=abc", "grains.count"));
  EXPECT_TRUE(badInput("--grains.size_ratio=0.5", "grains.size_ratio = 0.5"));
  EXPECT_TRUE(badInput("--contact.kappa=0", "contact.kappa = 0"));
  EXPECT_TRUE(badInput("--contact.mu=-1", "contact.mu = -1"));
  EXPECT_TRUE(badInput("--contact.damping_ratio=-0.5", "contact.damping_ratio = -0.5"));
  EXPECT_TRUE(badInput("--time.step_factor=0", "time.step_factor = 0"));
  EXPECT_TRUE(badInput("--time.step_factor=1", "time.step_factor = 1"));
  EXPECT_TRUE(badInput("--prepare.phi_initial=0.95", "prepare.phi_initial = 0.95"));
  EXPECT_TRUE(badInput("--run.protocol=shear", "run.protocol = shear"));
  EXPECT_TRUE(badInput("--output.profile=tiny", "output.profile = tiny"));
  // A run that could never be resumed: its config is kept as INI text.
  for (const char* control : {"\n", "\t"}) {
    const std::string odd = out("a") + control + "b";
    const Result r = run("'--output.dir=" + odd + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("output.dir"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("control character"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(odd));
  }
  EXPECT_TRUE(badInput("--output.strain_snapshot_precision=float16", "output.strain_snapshot_precision = float16"));
  EXPECT_TRUE(badInput("--grains.from_file=" + out("nothing.h5"), "no such file"));
  write("bad.csv", "# cell = 4 4\nx,y,radius\n1,1,zero\n");
  EXPECT_TRUE(badInput("--grains.from_file=" + out("bad.csv"), "radius = 'zero'"));
  write("dup.data", "t\n\n2 atoms\n0 9 xlo xhi\n0 9 ylo yhi\n\nAtoms # sphere\n\n7 1 1 1 2 2 0\n7 1 1 1 5 5 0\n");
  EXPECT_TRUE(badInput("--grains.from_file=" + out("dup.data"), "id 7 already used"));
  write("short.data", "t\n\n2 atoms\n0 9 xlo xhi\n0 9 ylo yhi\n\nAtoms # sphere\n\n1 1 1 2 2 0\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(badInput("--grains.from_file=" + out("short.data"), "found 6"));
  EXPECT_TRUE(badInput(out("missing.ini"), "cannot open"));
  EXPECT_TRUE(badInput("--biaxial.dsigma1=0", "biaxial.dsigma1 = 0"));
  EXPECT_TRUE(badInput("--contact.lever_arm=middle", "contact.lever_arm = middle"));
  EXPECT_TRUE(badInput("--contact.tangential_spring=twist", "contact.tangential_spring = twist"));
  EXPECT_TRUE(badInput("--contact.damping_form=viscous", "contact.damping_form = viscous"));
  EXPECT_TRUE(badInput("--contact.normal_force=pulling", "contact.normal_force = pulling"));
  EXPECT_TRUE(badInput("--cell.control=nose_hoover", "cell.control = nose_hoover"));
  EXPECT_TRUE(badInput("--numerics.precision=single", "numerics.precision = single"));
  EXPECT_TRUE(badInput("--numerics.pair_kernel=simd", "numerics.pair_kernel = simd"));
  EXPECT_TRUE(badInput("--biaxial.control=shear", "biaxial.control = shear"));
  EXPECT_TRUE(badInput("--biaxial.lateral_control=none", "biaxial.lateral_control = none"));
  EXPECT_TRUE(badInput("--contact.cell_motion=sometimes", "contact.cell_motion = sometimes"));
  EXPECT_TRUE(badInput("--biaxial.strain_rate=nan", "biaxial.strain_rate"));
  // A bare command starts nothing: it says how to run.
  const Result bare = run("");
  EXPECT_EQ(bare.exit_code, 2) << bare.output;
  EXPECT_NE(bare.output.find("no config given"), std::string::npos) << bare.output;
}

// A key that only another key's setting reads, set without that setting,
// would stand in the run's config and id unread: refused by --check and by
// the run, naming the setting that reads it; not a number is no default.
TEST_F(Cli, AKeySetWhereNothingReadsItIsRefused) {
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--contact.damping_per_mass=5", "contact.damping_per_mass = 5: is read only under contact.damping_form = "
                                            "per_mass"},
           {"--contact.damping_form=per_mass --contact.damping_per_mass=50 --contact.damping_ratio=0.5",
            "contact.damping_ratio = 0.5: is read only under contact.damping_form = ratio"},
           {"--cell.berendsen_time=nan", "cell.berendsen_time = nan: is read only under cell.control = berendsen"},
           {"--cell.bulk_modulus=50", "cell.bulk_modulus = 50: is read only under cell.control = berendsen"},
           {"--biaxial.strain_rate=1e-5", "biaxial.strain_rate = 1e-05: is read only under biaxial.control = strain"},
           {"--biaxial.lateral_strain_rate=1e-5",
            "biaxial.lateral_strain_rate = 1e-05: is read only under biaxial.lateral_control = strain"}}) {
    EXPECT_TRUE(badInput(args, message));
    EXPECT_TRUE(badInput("--check " + args, message));
  }
  // Under the setting that reads it, the same key is taken.
  EXPECT_EQ(run("--check --cell.control=berendsen --cell.berendsen_time=2 --output.dir=" + out("checked")).exit_code,
            0);
}

// A key the run has no use for at all (a packing file's test given a seed
// or a preparation's key) is ignored, said so, and left out of the run id.
TEST_F(Cli, AKeyTheRunHasNoUseForIsIgnoredAndSaid) {
  ASSERT_EQ(run(tiny("prepared") + " --run.protocol=prepare").exit_code, 0);
  const std::string test = "--run.protocol=biaxial --grains.from_file=" + out("prepared/prepared.h5") +
                           " --biaxial.dsigma1=1e-4 --biaxial.stop_tau=0.2 --output.macro_every=500";
  const Result checked = run("--check " + test + " --grains.seed=3 --prepare.phi_initial=0.5 --output.dir=" + out("x"));
  EXPECT_EQ(checked.exit_code, 0) << checked.output;
  EXPECT_NE(checked.output.find("note: this run does not read grains.seed, prepare.phi_initial (ignored, not in "
                                "its run id)"),
            std::string::npos)
      << checked.output;
  const Result plain = run(test + " --output.dir=" + out("plain"));
  const Result given = run(test + " --grains.seed=3 --prepare.phi_initial=0.5 --output.dir=" + out("given"));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_EQ(given.exit_code, 0) << given.output;
  EXPECT_EQ(plain.output.find("does not read"), std::string::npos) << plain.output;
  EXPECT_EQ(grainlog::log::RunLogReader(out("plain")).header().run_id,
            grainlog::log::RunLogReader(out("given")).header().run_id);
  EXPECT_TRUE(read(dir_ / "plain" / "stream.glog") == read(dir_ / "given" / "stream.glog"));
}

TEST_F(Cli, TinyRunWritesItsOutputsAndRefusesToOverwrite) {
  const Result first = run(tiny("run"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  for (const char* name : {"macro.csv", "run.ini", "result.ini", "prepared.h5", "final.h5"})
    EXPECT_TRUE(fs::exists(dir_ / "run" / name)) << name;
  const std::string macro = read(dir_ / "run" / "macro.csv");
  EXPECT_EQ(macro.substr(0, macro.find('\n')),
            "step,time,sigma_xx,sigma_yy,sigma_xy,tau,eps1,dS_S0,inertial_number,phi,z_star,rattler_fraction,"
            "sliding_fraction,contacts,kinetic_energy,phase");
  EXPECT_NE(macro.find(",prepare\n"), std::string::npos);
  EXPECT_NE(macro.find(",biaxial\n"), std::string::npos);
  EXPECT_NE(read(dir_ / "run" / "result.ini").find("stop_reason = biaxial.stop_tau"), std::string::npos);
  EXPECT_NE(read(dir_ / "run" / "run.ini").find("count = 60"), std::string::npos);
  // What the run needed of the machine, for docs/scripts/run_costs.py.
  const std::regex footprint("peak memory ([0-9]+) MB; the run's folder holds ([0-9]+) bytes");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(first.output, m, footprint)) << first.output;
  EXPECT_GT(std::stod(m[1]), 0.0);
  EXPECT_GT(std::stod(m[2]), 0.0) << "the folder holds at least macro.csv and the snapshots";

  const Result again = run(tiny("run") + " --grains.seed=2");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(read(dir_ / "run" / "macro.csv"), macro) << "a refused run must not touch the old one";
  const Result forced = run(tiny("run") + " --grains.seed=2 --overwrite");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_NE(read(dir_ / "run" / "macro.csv"), macro);
}

TEST_F(Cli, NumericalBlowUpStopsWithClearErrorAndKeepsOutputs) {
  // A square lattice of touching disks, two of them thrown at each other
  // across a gap far faster than the contact can stop them: the overlap
  // passes numerics.max_overlap some 50 steps in. (Scenes too soft for their
  // load are refused before they start.)
  std::string grains = "# cell = 12 12\nx,y,radius,vx\n";
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      if (j == 6 && (i == 6 || i == 7)) continue;  // the gap
      const double vx = j == 6 && i == 5 ? 20.0 : j == 6 && i == 8 ? -20.0 : 0.0;
      grains += std::to_string(0.5 + i) + "," + std::to_string(0.5 + j) + ",0.49," + std::to_string(vx) + "\n";
    }
  write("collision.csv", grains);
  const Result r = run(
      "--run.protocol=biaxial --grains.from_file=" + out("collision.csv") +
      " --biaxial.stop_inertial_number=1e6 --biaxial.stop_eps1=100 --output.macro_every=5 --output.dir=" + out("soft"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("numerics.max_overlap = 0.2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("raise contact.kappa"), std::string::npos) << r.output;
  const std::string macro = read(dir_ / "soft" / "macro.csv");
  EXPECT_GT(std::count(macro.begin(), macro.end(), '\n'), 2) << "rows written before the failure are kept";
}

// Scenes that cannot work are refused before they start, naming the key,
// the value and the limit it crosses.
TEST_F(Cli, ScenesBeyondTheEnginesLimitsAreRefusedUpFront) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--contact.kappa=100", "kappa must exceed 2.5e+02"},
      {"--grains.count=9", "grains.count = 9: too few grains"},
      {"--contact.damping_ratio=0", "never comes to rest"},
      {"--cell.mass_ratio=1e-4", "too light for an undamped cell"},
      {"--cell.mass_ratio=10", "too heavy"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run(args + " --output.dir=" + out("refused"));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "refused")) << args << ": a refused run wrote something";
  }
  // Monodisperse disks are allowed, with a word on what they do.
  const Result equal = run("--grains.count=60 --grains.size_ratio=1 --run.max_steps=10 --output.dir=" + out("equal"));
  EXPECT_EQ(equal.exit_code, 0) << equal.output;
  EXPECT_NE(equal.output.find("crystallise"), std::string::npos) << equal.output;
  // So are more threads than cores, with a word on what they cost.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const Result crowded = run("--grains.count=60 --run.max_steps=10 --run.threads=" + std::to_string(cores + 1) +
                             " --output.dir=" + out("crowded"));
  EXPECT_EQ(crowded.exit_code, 0) << crowded.output;
  EXPECT_NE(crowded.output.find("more than the " + std::to_string(cores) + " cores"), std::string::npos)
      << crowded.output;
  EXPECT_EQ(equal.output.find("cores"), std::string::npos) << "one thread needs no note\n" << equal.output;
}

TEST_F(Cli, ConfigFileValuesAndOverrides) {
  write("c.ini", "[grains]\ncount = 60\n[biaxial]\ndsigma1 = 1e-4\nstop_tau = 0.2\n[output]\nmacro_every = 500\n");
  const Result r = run(out("c.ini") + " --biaxial.stop_tau=0.1 --output.dir=" + out("run"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string ini = read(dir_ / "run" / "run.ini");
  EXPECT_NE(ini.find("stop_tau = 0.1\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("dsigma1 = 0.0001\n"), std::string::npos) << ini;
}

// contact.cell_motion appears in run.ini and the log's config only away
// from its default: a config that gives the default, or does not name the
// key, keeps the run id and the numbers it had before the key existed (the
// stream, whose header carries the id, and the macro series).
TEST_F(Cli, AKeyAtItsDefaultLeavesTheLogAsItWasBeforeTheKey) {
  ASSERT_EQ(run(tiny("plain")).exit_code, 0);
  ASSERT_EQ(run(tiny("given") + " --contact.cell_motion=included").exit_code, 0);
  ASSERT_EQ(run(tiny("excluded") + " --contact.cell_motion=excluded").exit_code, 0);
  EXPECT_EQ(read(dir_ / "plain" / "run.ini").find("cell_motion"), std::string::npos);
  for (const char* quiet : {"fire_alpha", "early_dsigma1", "early_until_tau"})
    EXPECT_EQ(read(dir_ / "plain" / "run.ini").find(quiet), std::string::npos) << quiet;
  EXPECT_EQ(read(dir_ / "given" / "run.ini").find("cell_motion"), std::string::npos);
  EXPECT_NE(read(dir_ / "excluded" / "run.ini").find("cell_motion = excluded\n"), std::string::npos);
  for (const char* name : {"stream.glog", "macro.csv"}) {
    EXPECT_EQ(read(dir_ / "plain" / name), read(dir_ / "given" / name)) << name;
    EXPECT_NE(read(dir_ / "plain" / name), read(dir_ / "excluded" / name)) << name;
  }
  // The defaults a reader fills in for the keys a config leaves out are
  // the engine's: the key table's, which the help lists for every key.
  const std::string help = run("--help").output;
  for (const auto& [key, text] : grainlog::log::keysWrittenOnlyAwayFromDefault())
    EXPECT_TRUE(grainlog::findConfigKey(key)->has(grainlog::kQuietAtDefault)) << key;
  for (const grainlog::ConfigKey& key : grainlog::configKeys()) {
    const std::string& text = key.default_text;
    EXPECT_NE(help.find("--" + key.name + " arg (=" + (text.empty() ? "\"\"" : text) + ")"), std::string::npos)
        << key.name;
  }
}

TEST_F(Cli, SameConfigWritesSameBytesOnAnyThreadCount) {
  const std::string args = "--grains.count=2400 --run.max_steps=1500 --output.macro_every=100 ";
  ASSERT_EQ(run(args + "--output.dir=" + out("a")).exit_code, 0);
  ASSERT_EQ(run(args + "--output.dir=" + out("b")).exit_code, 0);
  ASSERT_EQ(run(args + "--run.threads=2 --output.dir=" + out("c")).exit_code, 0);
  for (const char* name : {"macro.csv", "final.h5", "result.ini", "stream.glog", "snapshots/step_000000000000.h5"}) {
    const std::string a = read(dir_ / "a" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, read(dir_ / "b" / name)) << name;
    EXPECT_EQ(a, read(dir_ / "c" / name)) << name << " differs with 2 threads";
  }
}

TEST_F(Cli, PackingConversionRoundTripsThroughLammpsAndCsv) {
  ASSERT_EQ(run(tiny("run")).exit_code, 0);
  const std::string prepared = (dir_ / "run" / "prepared.h5").string();
  ASSERT_EQ(run("--convert " + prepared + " " + out("p.data")).exit_code, 0);
  ASSERT_EQ(run("--convert " + out("p.data") + " " + out("p.csv")).exit_code, 0);
  EXPECT_NE(read(dir_ / "p.data").find("60 atoms"), std::string::npos);
  // A biaxial test from the imported packing runs.
  const Result r =
      run("--run.protocol=biaxial --grains.from_file=" + out("p.csv") +
          " --biaxial.dsigma1=1e-4 --biaxial.stop_tau=0.2 --output.macro_every=500 --output.dir=" + out("from_csv"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
