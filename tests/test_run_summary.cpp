// The run summary file: every field comes back as written, bit for bit;
// files that are not summaries, or are newer than this build, are refused
// by name.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/run_summary.h"
#include "grainlog/log_format/summary_datasets.h"
#include "program_runner.h"

namespace {

using grainlog::log::CrossoverStudy;
using grainlog::log::FormatError;
using grainlog::log::RunSummary;

RunSummary sampleSummary() {
  RunSummary s;
  s.program_version = "grainlog test";
  s.log_program_version = "grainlog engine";
  s.source = "runs/n2500/seed_0001";
  s.run_id = "0123456789abcdef";
  s.config_ini = "[grains]\ncount = 2500\n";
  s.result_ini = "[result]\nfinal_step = 3007000\n";
  s.options = "q = 1,2\ndeltas = 0.42,0.1\n";
  s.grains = 2500;
  s.tau_c = 2.0 / 3.0;
  s.median_inertial_number_before_tau_c = 1.25e-6;
  for (int k = 0; k < 5; ++k) {
    grainlog::MacroRow m;
    m.step = 1000 * k + 7;
    m.time = 0.1 * k;
    m.tau = std::sqrt(2.0) * k;
    m.eps1 = 1e-4 * k / 3.0;
    m.contacts = 4000 + k;
    m.kinetic_energy = 1e-9 / (k + 1);
    m.phase = k < 2 ? grainlog::RunPhase::kPrepare : grainlog::RunPhase::kBiaxial;
    s.macro.push_back(m);
    s.slip_events.push_back(3 * k + 1);
  }
  s.crossovers_done = true;
  s.crossovers.push_back({CrossoverStudy::kStressRate, 0.42, 0.4187, 0.0, 52.3, 3.1, 11.5, 1.7, 0, 1});
  s.crossovers.push_back({CrossoverStudy::kStrainWindow, 0.005, 0.0051, 3.0, 52.3, 9.9, 14.0, 0.8, 2, 0});
  s.decays.push_back({0.005, 0.0051, 2.0, 1.95});
  s.overlap_tau_c = 2.1;
  for (int k = 0; k < 3; ++k) {
    grainlog::log::OverlapSample o;
    o.step = 5000 + k;
    o.contacts = {300 + k, 120, 180 + k};
    o.slid = {1, 2, 3, 4, 5, 6};  // 3 networks x 2 windows
    o.slid_by_tau_c = {9, 4, 5};
    o.slid_to_end = {{40 + k, 11, 29}};
    s.overlaps.push_back(o);
  }
  return s;
}

class RunSummaryFile : public grainlog::testing::ScratchDirectory {};

TEST_F(RunSummaryFile, EveryFieldComesBackAsWritten) {
  const RunSummary s = sampleSummary();
  const std::string path = out("s.h5");
  grainlog::log::writeRunSummary(path, s);
  ASSERT_TRUE(grainlog::log::looksLikeRunSummary(path));
  EXPECT_FALSE(grainlog::log::looksLikeRunSummary(dir_.string())) << "a directory is a log, not a summary";
  const RunSummary r = grainlog::log::readRunSummary(path);
  EXPECT_EQ(r.format_version[0], grainlog::log::kSummaryFormatMajor);
  EXPECT_EQ(r.program_version, s.program_version);
  EXPECT_EQ(r.log_program_version, s.log_program_version);
  EXPECT_EQ(r.source, s.source);
  EXPECT_EQ(r.run_id, s.run_id);
  EXPECT_EQ(r.config_ini, s.config_ini);
  EXPECT_EQ(r.result_ini, s.result_ini);
  EXPECT_EQ(r.options, s.options);
  EXPECT_EQ(r.grains, s.grains);
  EXPECT_EQ(r.tau_c, s.tau_c);
  EXPECT_EQ(r.critical_point, "yes");
  EXPECT_EQ(r.median_inertial_number_before_tau_c, s.median_inertial_number_before_tau_c);
  ASSERT_EQ(r.macro.size(), s.macro.size());
  for (size_t k = 0; k < s.macro.size(); ++k) {
    EXPECT_EQ(r.macro[k].step, s.macro[k].step);
    EXPECT_EQ(r.macro[k].time, s.macro[k].time);
    EXPECT_EQ(r.macro[k].tau, s.macro[k].tau);
    EXPECT_EQ(r.macro[k].eps1, s.macro[k].eps1);
    EXPECT_EQ(r.macro[k].contacts, s.macro[k].contacts);
    EXPECT_EQ(r.macro[k].kinetic_energy, s.macro[k].kinetic_energy);
    EXPECT_EQ(r.macro[k].phase, s.macro[k].phase);
  }
  EXPECT_EQ(r.slip_events, s.slip_events);
  EXPECT_TRUE(r.crossovers_done);
  ASSERT_EQ(r.crossovers.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const auto &a = r.crossovers[k], &b = s.crossovers[k];
    EXPECT_EQ(a.study, b.study);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.delta, b.delta);
    EXPECT_EQ(a.xi, b.xi);
    EXPECT_EQ(a.size, b.size);
    EXPECT_EQ(a.l_star, b.l_star);
    EXPECT_EQ(a.l_star_null, b.l_star_null);
    EXPECT_EQ(a.decay_exponent, b.decay_exponent);
    EXPECT_EQ(a.bound, b.bound);
    EXPECT_EQ(a.bound_null, b.bound_null);
  }
  ASSERT_EQ(r.decays.size(), 1u);
  EXPECT_EQ(r.decays[0].state, 0.005);
  EXPECT_EQ(r.decays[0].delta, 0.0051);
  EXPECT_EQ(r.decays[0].q, 2.0);
  EXPECT_EQ(r.decays[0].exponent, 1.95);
  EXPECT_EQ(r.overlap_tau_c, 2.1);
  ASSERT_EQ(r.overlaps.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(r.overlaps[k].step, s.overlaps[k].step);
    EXPECT_EQ(r.overlaps[k].contacts, s.overlaps[k].contacts);
    EXPECT_EQ(r.overlaps[k].slid, s.overlaps[k].slid);
    EXPECT_EQ(r.overlaps[k].slid_by_tau_c, s.overlaps[k].slid_by_tau_c);
    EXPECT_EQ(r.overlaps[k].slid_to_end, s.overlaps[k].slid_to_end);
  }
}

// Every dataset of a written summary, with its type: what kSummaryDatasets
// declares (FORMAT.md's table and the Python reader are held to the same
// declaration by python/tests/test_schema.py).
TEST_F(RunSummaryFile, TheFileHoldsExactlyTheDeclaredDatasets) {
  const std::string path = out("s.h5");
  grainlog::log::writeRunSummary(path, sampleSummary());
  std::map<std::string, std::string> found;
  // Walks the file by link index (an API stable across HDF5 1.10 and later).
  std::function<void(hid_t, const std::string&)> walk = [&](hid_t group, const std::string& prefix) {
    H5G_info_t info;
    ASSERT_GE(H5Gget_info(group, &info), 0);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[256];
      ASSERT_GT(H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT), 0);
      const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
      ASSERT_GE(object, 0) << name;
      if (H5Iget_type(object) == H5I_GROUP) {
        walk(object, prefix + name + "/");
      } else if (H5Iget_type(object) == H5I_DATASET) {
        const hid_t type = H5Dget_type(object);
        found[prefix + name] =
            std::string(H5Tget_class(type) == H5T_FLOAT ? "float" : "int") + std::to_string(8 * H5Tget_size(type));
        H5Tclose(type);
      }
      H5Oclose(object);
    }
  };
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  walk(file, "");
  H5Fclose(file);
  std::map<std::string, std::string> declared;
  for (const auto& d : grainlog::log::kSummaryDatasets) declared[d.path] = d.type;
  EXPECT_EQ(found, declared);
}

// A summary of format 1.0 (counted to tau_c only) is still read, and says
// it has no count to the end of the run rather than inventing one.
TEST(RunSummaryFormat, TheFirstFormatIsReadWithoutTheCountToTheEnd) {
  const std::string path = std::string(GRAINLOG_SOURCE_DIR) + "/results/small/n1000/seed_0001.h5";
  const RunSummary r = grainlog::log::readRunSummary(path);
  ASSERT_EQ(r.format_version[0], 1);
  ASSERT_EQ(r.format_version[1], 0) << "the fixture must stay a format 1.0 file";
  ASSERT_FALSE(r.overlaps.empty());
  for (const grainlog::log::OverlapSample& o : r.overlaps) EXPECT_FALSE(o.slid_to_end.has_value());
}

// A log that no analysis could use keeps its reasons and empty sections.
TEST_F(RunSummaryFile, EmptySectionsKeepTheirReasons) {
  RunSummary s;
  s.tau_c = std::nan("");
  s.critical_point = "tau never left the quasi-static range";
  s.crossovers_skipped = "no tau_c";
  s.overlaps_skipped = "no snapshot leaves room";
  grainlog::log::writeRunSummary(out("e.h5"), s);
  const RunSummary r = grainlog::log::readRunSummary(out("e.h5"));
  EXPECT_TRUE(std::isnan(r.tau_c));
  EXPECT_EQ(r.critical_point, s.critical_point);
  EXPECT_FALSE(r.crossovers_done);
  EXPECT_EQ(r.crossovers_skipped, s.crossovers_skipped);
  EXPECT_EQ(r.overlaps_skipped, s.overlaps_skipped);
  EXPECT_TRUE(r.macro.empty() && r.crossovers.empty() && r.overlaps.empty());
}

TEST_F(RunSummaryFile, OtherFilesAreRefusedByName) {
  std::ofstream(out("text.h5")) << "not hdf5";
  try {
    grainlog::log::readRunSummary(out("text.h5"));
    FAIL() << "read a text file as a summary";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("text.h5"), std::string::npos) << e.what();
  }
  // A summary from a newer major version.
  grainlog::log::writeRunSummary(out("new.h5"), sampleSummary());
  {
    const hid_t file = H5Fopen(out("new.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t attr = H5Aopen(file, "format_version", H5P_DEFAULT);
    const int32_t version[2] = {grainlog::log::kSummaryFormatMajor + 1, 0};
    H5Awrite(attr, H5T_NATIVE_INT32, version);
    H5Aclose(attr);
    H5Fclose(file);
  }
  try {
    grainlog::log::readRunSummary(out("new.h5"));
    FAIL() << "read a newer summary";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("newer than this build reads"), std::string::npos) << e.what();
  }
}

}  // namespace
