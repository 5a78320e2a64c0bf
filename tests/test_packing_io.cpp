// Packings in and out: our state file, LAMMPS data and CSV tables, round
// trips and clear errors for broken files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "builders.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/vocabulary/input_error.h"
#include "grainlog/log_format/state_file.h"
#include "grainlog/vocabulary/units.h"

using namespace grainlog;
namespace fs = std::filesystem;

namespace {

class PackingIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("grainlog_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    PeriodicCell cell;
    packing_.grains = scene::randomGas(50, 0.5, 0.01, 4, cell);
    packing_.grains.state.image_x[3] = 2;
    packing_.grains.state.image_y[7] = -1;
    packing_.cell = cell;
    packing_.cell.h[1] *= 1.1;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void writeFile(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  // Success when loading `name` fails with a message containing every fragment.
  ::testing::AssertionResult rejected(const std::string& name, std::initializer_list<const char*> fragments) const {
    try {
      loadPacking(path(name));
    } catch (const InputError& e) {
      for (const char* f : fragments)
        if (std::string(e.what()).find(f) == std::string::npos)
          return ::testing::AssertionFailure() << "the message lacks '" << f << "': " << e.what();
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << name << " was accepted";
  }

  void expectSamePacking(const Packing& a, const Packing& b, double tolerance) const {
    ASSERT_EQ(a.grains.size(), b.grains.size());
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(a.cell.h[k], b.cell.h[k], tolerance);
    for (size_t k = 0; k < a.grains.size(); ++k) {
      EXPECT_NEAR(a.grains.props.radius[k], b.grains.props.radius[k], tolerance);
      EXPECT_NEAR(a.grains.props.mass[k], b.grains.props.mass[k], tolerance);
      EXPECT_NEAR(a.grains.state.sx[k], b.grains.state.sx[k], tolerance);
      EXPECT_NEAR(a.grains.state.sy[k], b.grains.state.sy[k], tolerance);
      EXPECT_EQ(a.grains.state.image_x[k], b.grains.state.image_x[k]);
      EXPECT_EQ(a.grains.state.image_y[k], b.grains.state.image_y[k]);
      EXPECT_NEAR(a.grains.state.ux[k], b.grains.state.ux[k], tolerance);
      EXPECT_NEAR(a.grains.state.spin[k], b.grains.state.spin[k], tolerance);
    }
  }

  fs::path dir_;
  Packing packing_;
};

}  // namespace

TEST_F(PackingIo, StateFileRoundTripIsExact) {
  packing_.history = {{contactKey(1, 2), contactKey(3, 9)}, {0.5, -0.25}, {1, 3}};
  writePacking(path("p.h5"), packing_, "test");
  EXPECT_EQ(detectPackingFormat(path("p.h5")), PackingFormat::kState);
  const Packing back = loadPacking(path("p.h5"));
  expectSamePacking(packing_, back, 0.0);
  EXPECT_EQ(back.history.key, packing_.history.key);
  EXPECT_EQ(back.history.ft, packing_.history.ft);
  EXPECT_EQ(back.history.flags, packing_.history.flags);
}

TEST_F(PackingIo, StateFileIsByteIdenticalWhenWrittenTwice) {
  writePacking(path("a.h5"), packing_, "test");
  writePacking(path("b.h5"), packing_, "test");
  std::ifstream a(path("a.h5"), std::ios::binary), b(path("b.h5"), std::ios::binary);
  const std::string bytes_a((std::istreambuf_iterator<char>(a)), {}), bytes_b((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(bytes_a.empty());
  EXPECT_EQ(bytes_a, bytes_b);
}

// The grains' state datasets are declared once (log_format's state_file.cpp):
// FORMAT.md's table has a row for each with its type and shape, and no
// other /grains row but the properties'.
TEST_F(PackingIo, FormatMdListsEveryGrainStateDatasetAsWritten) {
  std::ifstream in(std::string(GRAINLOG_SOURCE_DIR) + "/log_format/FORMAT.md");
  const std::string format((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string state = format.substr(format.find("## State file"), format.find("## Run summary") -
                                                                             format.find("## State file"));
  const std::vector<log::StateDataset> datasets = log::grainStateDatasets();
  ASSERT_EQ(datasets.size(), 6u);
  for (const log::StateDataset& d : datasets)
    EXPECT_NE(state.find("| `" + d.path + "` | " + d.type + " | " + d.shape + " |"), std::string::npos)
        << d.path << " (" << d.type << ", " << d.shape << ") is not in FORMAT.md's state table as written";
  size_t rows = 0;
  for (size_t at = state.find("| `/grains/"); at != std::string::npos; at = state.find("| `/grains/", at + 1)) ++rows;
  EXPECT_EQ(rows, datasets.size() + 2) << "a /grains row of FORMAT.md is neither declared nor a property";
}

TEST_F(PackingIo, LammpsDataRoundTripKeepsMassesAndPositions) {
  writePacking(path("p.data"), packing_, "test");
  EXPECT_EQ(detectPackingFormat(path("p.data")), PackingFormat::kLammpsData);
  expectSamePacking(packing_, loadPacking(path("p.data")), 1e-12);
}

TEST_F(PackingIo, LammpsDensityIsThreeDimensional) {
  // A 2D disk of mass pi R^2 is exported with density 3 / (4 R).
  writeFile("one.data",
            "title\n\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n"
            "1 1 1.0 1.5 2 2 0\n2 1 0.5 3.0 5 5 0\n");
  const Packing p = loadPacking(path("one.data"));
  EXPECT_NEAR(p.grains.props.mass[0], M_PI * 0.25, 1e-14);
  EXPECT_NEAR(p.grains.props.mass[1], M_PI * 0.0625, 1e-14);
}

TEST_F(PackingIo, CsvRoundTrip) {
  writePacking(path("p.csv"), packing_, "test");
  EXPECT_EQ(detectPackingFormat(path("p.csv")), PackingFormat::kCsv);
  expectSamePacking(packing_, loadPacking(path("p.csv")), 1e-12);
}

TEST_F(PackingIo, CsvMinimalTableGetsDiskMasses) {
  writeFile("m.csv", "# cell = 4 3\nx,y,radius\n1,1,0.5\n5,2.5,0.25\n");
  const Packing p = loadPacking(path("m.csv"));
  ASSERT_EQ(p.grains.size(), 2u);
  EXPECT_NEAR(p.grains.props.mass[1], M_PI * 0.0625, 1e-15);
  EXPECT_NEAR(p.grains.state.sx[1], 0.25, 1e-15);  // x = 5 wraps to 1 in a cell of 4
  EXPECT_EQ(p.grains.state.image_x[1], 1);
}

TEST_F(PackingIo, RejectsBrokenLammpsFiles) {
  const std::string head =
      "title\n\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  writeFile("dup.data", head + "1 1 1 1 2 2 0\n1 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("dup.data", {"dup.data:12", "id 1 already used on line 11"}));
  writeFile("short.data", head + "1 1 1 1 2 2\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("short.data", {"short.data:11", "7 or 10 fields", "found 6"}));
  writeFile("count.data", head + "1 1 1 1 2 2 0\n");
  EXPECT_TRUE(rejected("count.data", {"announces 2 atoms", "lists 1"}));
  writeFile("nan.data", head + "1 1 abc 1 2 2 0\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("nan.data", {"diameter = 'abc'"}));
  writeFile("z.data", head + "1 1 1 1 2 2 0.5\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("z.data", {"z = 0.5"}));
  writeFile("nobox.data", "title\n\n2 atoms\n\nAtoms # sphere\n\n1 1 1 1 2 2 0\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("nobox.data", {"xlo xhi"}));
  writeFile("style.data", "title\n\n2 atoms\n0 10 xlo xhi\n0 10 ylo yhi\n\nAtoms # atomic\n\n1 1 2 2 0\n");
  EXPECT_TRUE(rejected("style.data", {"style 'atomic'"}));
}

TEST_F(PackingIo, RejectsBrokenCsvAndUnknownFiles) {
  writeFile("nocell.csv", "x,y,radius\n1,1,0.5\n2,2,0.5\n");
  EXPECT_TRUE(rejected("nocell.csv", {"# cell = HX HY"}));
  writeFile("col.csv", "# cell = 4 4\nx,y\n1,1\n");
  EXPECT_TRUE(rejected("col.csv", {"col.csv:2", "'radius'"}));
  writeFile("text.csv", "# cell = 4 4\nx,y,radius\n1,1,0.5\n1,oops,0.5\n");
  EXPECT_TRUE(rejected("text.csv", {"text.csv:4", "y = 'oops'"}));
  writeFile("neg.csv", "# cell = 4 4\nx,y,radius\n1,1,0.5\n1,2,-0.5\n");
  EXPECT_TRUE(rejected("neg.csv", {"radius = -0.5"}));
  writeFile("junk.txt", "hello\n");
  EXPECT_TRUE(rejected("junk.txt", {"junk.txt", "not a grainlog state file"}));
  EXPECT_TRUE(rejected("missing.h5", {"missing.h5", "no such file"}));
}

TEST_F(PackingIo, RejectsDamagedAndForeignStateFiles) {
  writePacking(path("good.h5"), packing_, "test");
  const auto size = fs::file_size(path("good.h5"));
  fs::copy_file(path("good.h5"), path("cut.h5"));
  fs::resize_file(path("cut.h5"), size / 2);
  EXPECT_TRUE(rejected("cut.h5", {"cut.h5"}));
  // An HDF5 file that is not ours.
  log::StateRecord other = stateFromPacking(packing_);
  other.id[5] = 99;
  log::writeStateFile(path("ids.h5"), other, "test");
  EXPECT_TRUE(rejected("ids.h5", {"/grains/id"}));
}

// HDF5's serial build is not thread-safe; every call into it holds one
// lock (log_format/hdf5_lock.h), so that two threads may read and write
// state files at once, as a run's snapshot worker and an analysis do.
TEST_F(PackingIo, StateFilesAreReadAndWrittenOnTwoThreadsAtOnce) {
  writePacking(path("shared.h5"), packing_, "test");
  const log::StateRecord reference = log::readStateFile(path("shared.h5"));
  std::vector<int> wrong(2, 0);
  auto work = [&](int t) {
    for (int k = 0; k < 20; ++k) {
      log::writeStateFile(path("own_" + std::to_string(t) + ".h5"), reference, "test");
      const log::StateRecord back = log::readStateFile(path("shared.h5"));
      if (back.sx != reference.sx || back.radius != reference.radius) ++wrong[t];
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  EXPECT_EQ(wrong[0] + wrong[1], 0);
  EXPECT_EQ(log::readStateFile(path("own_0.h5")).sx, reference.sx);
  EXPECT_EQ(log::readStateFile(path("own_1.h5")).sx, reference.sx);
}

// A packing read from a file keeps its lengths and masses: the files' units
// text says what they are instead of the generated packings' Dmax = 1.
TEST_F(PackingIo, UnitsTextNamesThePackingsOwnDmaxAndDensity) {
  EXPECT_EQ(log::unitsDescription({0.5, 0.25}, {M_PI * 0.25, M_PI * 0.0625}),
            "sigma3 = 1, Dmax = 1, 2D mass density = 1");
  EXPECT_EQ(log::unitsDescription({0.49, 0.2}, {M_PI * 0.49 * 0.49, M_PI * 0.04}),
            "sigma3 = 1, Dmax = 1, 2D mass density = 1")
      << "a generated packing's disks are at most Dmax = 1";
  const std::string own = log::unitsDescription({1.5, 0.5}, {M_PI * 2.25, M_PI * 0.25});
  EXPECT_NE(own.find("largest diameter 3;"), std::string::npos) << own;
  EXPECT_NE(own.find("2D mass density = 1"), std::string::npos) << own;
  const std::string heavy = log::unitsDescription({0.5}, {2.0});
  EXPECT_NE(heavy.find("masses as the packing gives them"), std::string::npos) << heavy;

  for (size_t k = 0; k < packing_.grains.size(); ++k) {
    packing_.grains.props.radius[k] *= 3.0;
    packing_.grains.props.mass[k] *= 9.0;
  }
  packing_.cell.h = {packing_.cell.h[0] * 3.0, packing_.cell.h[1] * 3.0};
  writePacking(path("big.csv"), packing_, "test");
  std::ifstream in(path("big.csv"));
  std::string first;
  std::getline(in, first);
  EXPECT_NE(first.find("lengths in the packing's own unit, largest diameter "), std::string::npos) << first;
}

// Impossible or non-finite packings are bad input: refused at load with
// the grain and the field named, before a run writes anything.
TEST_F(PackingIo, NonFiniteOrImpossibleStatesAreRefusedAtLoad) {
  const auto broken = [&](const std::string& name, auto change) {
    Packing p = packing_;
    change(p);
    writePacking(path(name), p, "test");
  };
  const double nan = std::nan(""), inf = INFINITY;
  broken("nan_x.h5", [&](Packing& p) { p.grains.state.sx[3] = nan; });
  EXPECT_TRUE(rejected("nan_x.h5", {"grain id 3", "x = nan", "not a finite number"}));
  broken("nan_v.h5", [&](Packing& p) { p.grains.state.uy[4] = nan; });
  EXPECT_TRUE(rejected("nan_v.h5", {"grain id 4", "vy"}));
  broken("inf_spin.h5", [&](Packing& p) { p.grains.state.spin[5] = inf; });
  EXPECT_TRUE(rejected("inf_spin.h5", {"grain id 5", "spin = inf"}));
  broken("nan_force.h5", [&](Packing& p) { p.grains.state.fx[6] = nan; });
  EXPECT_TRUE(rejected("nan_force.h5", {"grain id 6", "fx"}));
  broken("inf_mass.h5", [&](Packing& p) { p.grains.props.mass[7] = inf; });
  EXPECT_TRUE(rejected("inf_mass.h5", {"grain id 7", "mass = inf"}));
  broken("outside.h5", [&](Packing& p) { p.grains.state.sy[8] = 1.5; });
  EXPECT_TRUE(rejected("outside.h5", {"grain id 8", "reduced y = 1.5", "outside the cell"}));
  broken("twins.h5", [&](Packing& p) {
    p.grains.state.sx[9] = p.grains.state.sx[2];
    p.grains.state.sy[9] = p.grains.state.sy[2];
  });
  EXPECT_TRUE(rejected("twins.h5", {"grain id 2", "grain id 9", "same position"}));
  broken("huge.h5", [&](Packing& p) { p.grains.props.radius[1] = p.cell.h[0]; });
  EXPECT_TRUE(rejected("huge.h5", {"grain id 1", "does not fit the cell"}));
  broken("dust.h5", [&](Packing& p) { p.grains.props.radius[0] = 1e-300; });
  EXPECT_TRUE(rejected("dust.h5", {"grain id 0", "radius = 1e-300", "below 1e-6 of the largest"}));
  writeFile("image.data",
            "title\n\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
            "Atoms # sphere\n\n1 1 1.0 1.5 2 2 0 99999999999 0 0\n2 1 0.5 3.0 5 5 0 0 0 0\n");
  EXPECT_TRUE(rejected("image.data", {"ix = 99999999999", "out of range"}));
  // A position so far out that its wraps overflow the image counter.
  const std::string head =
      "title\n\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  writeFile("far.data", head + "1 1 1 1 1e12 2 0\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("far.data", {"far.data:11", "x = 1e+12", "image counter would be out of range"}));
  writeFile("farther.data", head + "1 1 1 1 2 1e308 0\n2 1 1 1 5 5 0\n");
  EXPECT_TRUE(rejected("farther.data", {"farther.data:11", "y = 1e+308", "out of range"}));
  EXPECT_NO_THROW(loadPacking((writePacking(path("fine.h5"), packing_, "test"), path("fine.h5"))));
}
