// examples/lammps_biaxial.ini as a user runs it, from the repository root,
// against LAMMPS's own run of its deck (tests/lammps_reference/berendsen.in
// on the anchors' 2500-disk packing that LAMMPS prepared, 5000 steps of
// loading; the suite never runs LAMMPS): the barostat's pressures, the box
// and the translational kinetic energy every 500 steps, within round-off's
// growth (LAMMPS's own with newton on against off, tests/support/lammps_dump.h).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "grainlog/engine/packings/packing.h"
#include "grainlog/log_format/run_log.h"
#include "lammps_dump.h"
#include "program_runner.h"

using namespace grainlog;
using grainlog::testing::ScratchDirectory;

namespace {

const std::string kSource = GRAINLOG_SOURCE_DIR;
const std::string kCase = kSource + "/tests/lammps_reference/berendsen_2500/";

std::vector<MacroRow> macroRows(const std::string& dir) {
  std::vector<MacroRow> rows;
  log::RunLogReader(dir).scanSound([&](const log::BlockInfo&, const log::IntervalRecord& interval) {
    rows.insert(rows.end(), interval.macro.begin(), interval.macro.end());
  });
  return rows;
}

double relative(double a, double b) {
  return std::fabs(a - b) / std::fabs(a);
}

class LammpsExample : public ScratchDirectory {};

}  // namespace

TEST_F(LammpsExample, FollowsLammpsBerendsenRunOnItsPacking) {
  const std::string run = out("run");
  // Every step sampled: a row's stress is over the area of its step, which
  // the row before gives (thermo divides by the rescaled area).
  const grainlog::testing::Result r =
      runProgram("cd " + kSource + " && " GRAINLOG_SIM,
                 "examples/lammps_biaxial.ini --run.max_steps=5000 --output.macro_every=1 "
                 "--output.snapshot_every_steps=500 --output.dir=" +
                     run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<MacroRow> rows = macroRows(run);
  ASSERT_EQ(rows.size(), 5001u);
  const Packing start = loadPacking(kCase + "packing.data");
  const double h_y0 = start.cell.h[1], area0 = start.cell.area();
  auto area = [&](const MacroRow& m) { return area0 * (1.0 + m.dS_S0); };
  const std::map<int64_t, lammps_dump::ThermoRow> lammps = lammps_dump::readThermoRows(kCase + "thermo.txt");
  const std::map<int64_t, lammps_dump::ThermoRow> newton_on =
      lammps_dump::readThermoRows(kCase + "thermo_newton_on.txt");
  int compared = 0;
  for (const auto& [step, theirs] : lammps) {
    if (step == 0) continue;
    const MacroRow& m = rows.at(static_cast<size_t>(step));
    ASSERT_EQ(m.step, step);
    const double over_rescaled = area(rows.at(static_cast<size_t>(step) - 1)) / area(m);
    const double ly = h_y0 * (1.0 - m.eps1), lx = area(m) / ly;
    const std::array<double, 4> ours{m.sigma_xx * over_rescaled, m.sigma_yy * over_rescaled, lx, ly};
    for (int k = 0; k < 4; ++k) {
      const double bound = lammps_dump::roundOffBound(relative(theirs[k], newton_on.at(step)[k]), 0.0);
      EXPECT_LT(relative(theirs[k], ours[k]), bound) << "column " << k << " at step " << step;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 11);  // step 1, then every 500 steps
  // The translational kinetic energy per disk, from the snapshots.
  const log::RunLogReader reader(run);
  int kinetic_compared = 0;
  for (const log::SnapshotEntry& entry : reader.snapshots()) {
    if (entry.step == 0 || !lammps.count(entry.step)) continue;
    const log::StateRecord state = reader.readSnapshot(entry);
    double ke = 0.0;
    for (size_t k = 0; k < state.mass.size(); ++k)
      ke += 0.5 * state.mass[k] * (state.ux[k] * state.ux[k] + state.uy[k] * state.uy[k]);
    ke /= static_cast<double>(state.mass.size());
    const double theirs = lammps.at(entry.step)[4];
    // A packing at rest: its seed is larger (tests/test_lammps_berendsen.cpp).
    EXPECT_LT(relative(theirs, ke),
              lammps_dump::roundOffBound(relative(theirs, newton_on.at(entry.step)[4]), 0.0, 100.0))
        << "kinetic energy at step " << entry.step;
    ++kinetic_compared;
  }
  EXPECT_EQ(kinetic_compared, 10);
}
