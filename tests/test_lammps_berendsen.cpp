// The engine against LAMMPS's own biaxial deck with its Berendsen cell
// (tests/lammps_reference/berendsen.in, made by make_reference.sh; the
// suite never runs LAMMPS): 400 disks that LAMMPS prepared, loaded for 5000
// steps at dsigma1 = 1e-6 with gran/hooke/history (one damping rate for
// every pair, the signed normal force), nve/sphere on disks and
// press/berendsen (sigma_xx held at 1, sigma_yy ramped; modulus 200,
// Pdamp 1000 dt, dilate all). The engine runs the same scene with
// contact.damping_form = per_mass, contact.normal_force = signed,
// LAMMPS's lever arms and spring, and cell.control = berendsen.
//
// One step agrees to round-off; the loading stays within round-off's own
// growth, measured as in test_lammps_trajectory.cpp: LAMMPS with newton
// on against newton off, and the engine against itself with dt one unit
// in the last place apart. The engine's inertial cell, on the same
// packing and law, is far outside that bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "engine_frames.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/protocols/protocols.h"
#include "lammps_dump.h"

using namespace grainlog;
using namespace lammps_dump;

namespace {

const std::string kCase = std::string(GRAINLOG_SOURCE_DIR) + "/tests/lammps_reference/berendsen_400/";

// LAMMPS substitutes ${pdamp} into the fix as text with 15 digits.
double lammpsPdamp() {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", 1000.0 * readNumber(kCase + "dt.txt"));
  return std::stod(text);
}

// berendsen.in's scene in the engine's keys (examples/lammps_biaxial.ini).
EngineConfig lammpsBiaxial() {
  EngineConfig c;
  c.run.protocol = Protocol::kBiaxial;
  c.grains.from_file = kCase + "packing.data";
  c.contact.kappa = 1000.0;
  c.contact.stiffness_ratio = 1.0;
  c.contact.mu = 1.0;
  c.contact.damping_form = DampingForm::kPerMass;
  c.contact.damping_per_mass = 132.7;
  c.contact.normal_force = NormalForceSign::kSigned;
  c.contact.lever_arm = LeverArm::kRadius;
  c.contact.tangential_spring = TangentialSpring::kProject;
  c.time.step_factor = 0.04;
  c.cell.control = CellDynamics::kBerendsen;
  c.cell.berendsen_time = lammpsPdamp();
  c.cell.bulk_modulus = 200.0;
  c.biaxial.dsigma1 = 1e-6;
  return c;
}

struct EngineRun {
  std::unique_ptr<Simulation> sim;
  GrainIndex index;  // our id -> storage index
};

EngineRun engineRun(const EngineConfig& config, int dt_ulps = 0) {
  Packing packing = loadPacking(config.grains.from_file);
  EngineRun run;
  for (size_t k = 0; k < packing.grains.size(); ++k) run.index[packing.grains.props.id[k]] = k;
  SimulationSettings settings = simulationSettings(config, packing.grains);
  for (int k = 0; k < dt_ulps; ++k) settings.dt = std::nextafter(settings.dt, 1.0);
  applyCellInertia(config, packing.grains, packing.cell);
  run.sim = std::make_unique<Simulation>(packing.grains, packing.cell, contactLaw(config, config.contact.mu), settings);
  configureBiaxial(*run.sim, config);
  EXPECT_TRUE(run.sim->initialize(packing.history).ok());
  return run;
}

// Steps to `step`; returns the cell's area during the last step (a
// Berendsen cell changes only at a step's end).
double stepTo(Simulation& sim, int64_t step) {
  double area = sim.cell().area();
  while (sim.stepCount() < step) {
    area = sim.cell().area();
    const StepStatus status = sim.step();
    EXPECT_TRUE(status.ok()) << "step " << sim.stepCount() << ": " << status.message;
    if (!status.ok()) break;
  }
  return area;
}

std::array<double, 10> row(const EngineRun& run, int id) {
  return engineRow(*run.sim, run.index, id);
}

Distance fromFrame(const Frame& reference, const EngineRun& run) {
  return distance(reference, run.sim->cell().h, 2.0 * run.sim->grains().maxRadius(),
                  [&](int id) { return row(run, id); });
}

// The engine's state in the thermo row's terms: the step's stress sums
// over the rescaled area, as thermo evaluates the barostat's pressure
// compute after the rescaling (the barostat itself divided by the area
// of the step, `step_area`); the sides; the translational kinetic energy
// per disk (lj units normalise by N).
ThermoRow thermoRow(const Simulation& sim, double step_area) {
  const double over_rescaled = step_area / sim.cell().area();
  const GrainState& s = sim.grains().state;
  double ke = 0.0;
  for (size_t k = 0; k < sim.grains().size(); ++k)
    ke += 0.5 * sim.grains().props.mass[k] * (s.ux[k] * s.ux[k] + s.uy[k] * s.uy[k]);
  return {sim.internalStress().xx * over_rescaled, sim.internalStress().yy * over_rescaled, sim.cell().h[0],
          sim.cell().h[1], ke / static_cast<double>(sim.grains().size())};
}

// Largest relative difference of the pressures and sides, and of the
// kinetic energy, between two thermo rows.
struct ThermoDistance {
  double cell = 0.0;  // pxx, pyy, lx, ly
  double kinetic = 0.0;
};
ThermoDistance thermoDistance(const ThermoRow& a, const ThermoRow& b) {
  ThermoDistance d;
  for (int k = 0; k < 4; ++k) d.cell = std::max(d.cell, std::fabs(a[k] - b[k]) / std::fabs(a[k]));
  d.kinetic = std::fabs(a[4] - b[4]) / std::fabs(a[4]);
  return d;
}

}  // namespace

TEST(LammpsBerendsen, OneStepAgreesToRoundOff) {
  EngineRun run = engineRun(lammpsBiaxial());
  EXPECT_DOUBLE_EQ(run.sim->dt(), readNumber(kCase + "dt.txt"));
  const double step_area = stepTo(*run.sim, 1);
  const Frame lammps = frameAt(readDump(kCase + "step1.dump"), 1);
  const Distance d = fromFrame(lammps, run);
  EXPECT_LT(d.position, 1e-14);
  // The packing is at rest: a step's velocities and net forces are small
  // differences of contact forces about 1e6 times larger, and their
  // round-off is relative to the latter.
  EXPECT_LT(d.velocity, 1e-6);
  EXPECT_LT(d.spin, 1e-6);
  EXPECT_LT(d.force, 1e-6);
  EXPECT_LT(d.torque, 1e-6);
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(run.sim->cell().h[a], lammps.box[a], 1e-14 * lammps.box[a]) << "side " << a;
  const ThermoDistance t = thermoDistance(readThermoRows(kCase + "thermo.txt").at(1), thermoRow(*run.sim, step_area));
  EXPECT_LT(t.cell, 1e-13);
  EXPECT_LT(t.kinetic, 1e-9);
}

TEST(LammpsBerendsen, TheLoadingStaysWithinRoundOffDrift) {
  EngineRun run = engineRun(lammpsBiaxial()), nudged = engineRun(lammpsBiaxial(), 1);
  const std::map<int64_t, ThermoRow> lammps = readThermoRows(kCase + "thermo.txt");
  const std::map<int64_t, ThermoRow> newton_on = readThermoRows(kCase + "thermo_newton_on.txt");
  const std::vector<Frame> frames = readDump(kCase + "trajectory.dump");
  const std::vector<Frame> frames_on = readDump(kCase + "trajectory_newton_on.dump");
  ASSERT_EQ(lammps.rbegin()->first, 5000);
  for (const auto& [step, theirs] : lammps) {
    if (step == 0) continue;
    const double step_area = stepTo(*run.sim, step), nudged_area = stepTo(*nudged.sim, step);
    const ThermoRow ours = thermoRow(*run.sim, step_area);
    const ThermoDistance d = thermoDistance(theirs, ours);
    const ThermoDistance lammps_drift = thermoDistance(theirs, newton_on.at(step));
    const ThermoDistance engine_drift = thermoDistance(ours, thermoRow(*nudged.sim, nudged_area));
    EXPECT_LT(d.cell, roundOffBound(lammps_drift.cell, engine_drift.cell)) << "step " << step;
    // The kinetic energy of a packing at rest squares velocities that are
    // small differences of large contact forces: its seed is larger (32
    // times the larger drift at step 500), hence 100.
    EXPECT_LT(d.kinetic, roundOffBound(lammps_drift.kinetic, engine_drift.kinetic, 100.0)) << "step " << step;
    if (step % 2500 != 0) continue;
    const Frame reference = frameAt(frames, step);
    const Frame reference_on = frameAt(frames_on, step);
    const Distance dist = fromFrame(reference, run);
    const Distance lammps_state_drift = distance(reference, run.sim->cell().h, 2.0 * run.sim->grains().maxRadius(),
                                                 [&](int id) { return reference_on.atoms.at(id); });
    const Distance engine_state_drift =
        distance(engineFrame(*run.sim, run.index), run.sim->cell().h, 2.0 * run.sim->grains().maxRadius(),
                 [&](int id) { return row(nudged, id); });
    EXPECT_LT(dist.position, roundOffBound(lammps_state_drift.position, engine_state_drift.position))
        << "step " << step;
    EXPECT_LT(dist.velocity, roundOffBound(lammps_state_drift.velocity, engine_state_drift.velocity))
        << "step " << step;
    EXPECT_LT(dist.spin, roundOffBound(lammps_state_drift.spin, engine_state_drift.spin)) << "step " << step;
    std::printf(
        "step %lld: engine vs LAMMPS cell %.2g ke %.2g velocity %.2g (LAMMPS newton on vs off: %.2g %.2g %.2g)\n",
        static_cast<long long>(step), d.cell, d.kinetic, dist.velocity, lammps_drift.cell, lammps_drift.kinetic,
        lammps_state_drift.velocity);
  }
}

TEST(LammpsBerendsen, TheInertialCellIsFarFromLammpsBerendsenRun) {
  EngineConfig inertial = lammpsBiaxial();
  inertial.cell.control = CellDynamics::kInertial;
  EngineRun berendsen = engineRun(lammpsBiaxial()), own = engineRun(inertial);
  const double berendsen_area = stepTo(*berendsen.sim, 5000), own_area = stepTo(*own.sim, 5000);
  const ThermoRow theirs = readThermoRows(kCase + "thermo.txt").at(5000);
  EXPECT_GT(thermoDistance(theirs, thermoRow(*own.sim, own_area)).cell,
            1e3 * thermoDistance(theirs, thermoRow(*berendsen.sim, berendsen_area)).cell);
}
