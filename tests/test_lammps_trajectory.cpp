// The engine against LAMMPS, step for step, where the laws are the same: a
// 300-disk frictional, undamped packing in a fixed periodic cell, stepped by
// LAMMPS's gran/hooke/history with nve/sphere (tests/lammps_reference,
// made by its make_reference.sh; the suite never runs LAMMPS), and by the
// engine from the same data file with contact.lever_arm = radius,
// contact.tangential_spring = project and both sides of the cell held.
//
// One step agrees to round-off. Later, round-off itself grows along a
// frictional trajectory, and two seeds of it show how fast: LAMMPS run again
// with newton on (only the order of its force sums changes) drifts from its
// newton-off run, and the engine drifts from itself when dt moves by one unit
// in the last place (the engine's and LAMMPS's dt differ by about that much).
// The engine's distance from LAMMPS grows at the rate of both drifts, from a
// seed 3-20 times larger than either (measured: at steps 1000 / 2000 / 3000,
// velocities 1.9e-9 / 4.2e-8 / 6.1e-7 of their rms against LAMMPS's own
// 5.5e-10 / 1.2e-8 / 1.2e-7): the two codes round differently in every
// formula (the kicks, the drift in reduced coordinates, the torque's cross
// product), not only in the order of sums. So the bound is 30 times the
// larger drift, never below 1e-9; a rigidly rotated spring or mid-overlap
// lever arms land far outside it (the last two tests).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine_frames.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/protocols/protocols.h"
#include "lammps_dump.h"

using namespace grainlog;
using namespace lammps_dump;

namespace {

const std::string kReference = std::string(GRAINLOG_SOURCE_DIR) + "/tests/lammps_reference/";

// LAMMPS's virial: sum over pairs of del (x) f_i with del = x_i - x_j, i.e.
// l (x) f_j with l from i to j; xy unsymmetrised, over the cell's area.
std::array<double, 3> engineVirial(const Simulation& sim) {
  const ContactStore& c = sim.contacts();
  const GrainState& s = sim.grains().state;
  const std::array<double, 2> h = sim.cell().h;
  std::array<double, 3> v{0, 0, 0};
  for (size_t p = 0; p < c.size(); ++p) {
    if (!(c.flags[p] & contact_flag::kTouching)) continue;
    double dx = s.sx[c.j[p]] - s.sx[c.i[p]], dy = s.sy[c.j[p]] - s.sy[c.i[p]];
    dx -= std::rint(dx);
    dy -= std::rint(dy);
    v[0] += h[0] * dx * c.force_x[p];
    v[1] += h[1] * dy * c.force_y[p];
    v[2] += h[0] * dx * c.force_y[p];
  }
  for (double& x : v) x /= h[0] * h[1];
  return v;
}

std::map<int64_t, std::array<double, 3>> readVirials(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::map<int64_t, std::array<double, 3>> rows;
  int64_t step;
  double v[7];
  while (in >> step >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6]) rows[step] = {v[0], v[1], v[2]};
  return rows;
}

// LAMMPS's law in the engine's terms: kn = kt = 1000 (kappa with sigma3 = 1),
// mu = 1, no damping, lever arms at the radii, the spring projected, the
// cell held on both sides.
EngineConfig lammpsLaw() {
  EngineConfig c;
  c.run.protocol = Protocol::kBiaxial;
  c.grains.from_file = kReference + "initial.data";
  c.contact.kappa = 1000.0;
  c.contact.stiffness_ratio = 1.0;
  c.contact.mu = 1.0;
  c.contact.damping_ratio = 0.0;
  c.contact.lever_arm = LeverArm::kRadius;
  c.contact.tangential_spring = TangentialSpring::kProject;
  c.biaxial.control = AxisControl::kStrainRate;
  c.biaxial.lateral_control = AxisControl::kStrainRate;
  return c;
}

class LammpsTrajectory : public ::testing::Test {
 protected:
  void SetUp() override { sim_ = engineRun(0); }
  // The law of the reference this fixture compares with.
  virtual EngineConfig referenceLaw() const { return lammpsLaw(); }

  // The run from the reference's start; `dt_ulps` moves dt by that many
  // units in the last place (a seed of round-off, as LAMMPS's own dt is).
  std::unique_ptr<Simulation> engineRun(int dt_ulps) { return engineRun(dt_ulps, referenceLaw()); }
  std::unique_ptr<Simulation> engineRun(int dt_ulps, const EngineConfig& config) {
    Packing packing = loadPacking(config.grains.from_file);
    index_.clear();
    for (size_t k = 0; k < packing.grains.size(); ++k) index_[packing.grains.props.id[k]] = k;
    SimulationSettings settings = simulationSettings(config, packing.grains);
    for (int k = 0; k < dt_ulps; ++k) settings.dt = std::nextafter(settings.dt, 1.0);
    auto sim =
        std::make_unique<Simulation>(packing.grains, packing.cell, contactLaw(config, config.contact.mu), settings);
    configureBiaxial(*sim, config);
    EXPECT_TRUE(sim->initialize(packing.history).ok());
    dmax_ = 2.0 * sim->grains().maxRadius();
    return sim;
  }

  static void stepTo(Simulation& sim, int64_t step) {
    while (sim.stepCount() < step) ASSERT_TRUE(sim.step().ok()) << "step " << sim.stepCount();
  }
  void stepTo(int64_t step) { stepTo(*sim_, step); }

  Distance fromLammps(const Frame& frame) const {
    return distance(frame, sim_->cell().h, dmax_, [&](int id) { return engineRow(*sim_, index_, id); });
  }

  std::unique_ptr<Simulation> sim_;
  std::map<uint32_t, size_t> index_;
  double dmax_ = 1.0;
};

}  // namespace

TEST_F(LammpsTrajectory, TheTimeStepIsLammpsOwn) {
  // The same formula; the masses LAMMPS derives from the data file's
  // densities may round differently in the last bit.
  EXPECT_DOUBLE_EQ(sim_->dt(), readNumber(kReference + "dt.txt"));
  EXPECT_EQ(sim_->grains().size(), readDump(kReference + "step1.dump").front().atoms.size());
}

TEST_F(LammpsTrajectory, OneStepAgreesToRoundOff) {
  stepTo(1);
  const Distance d = fromLammps(frameAt(readDump(kReference + "step1.dump"), 1));
  EXPECT_LT(d.position, 1e-14);
  EXPECT_LT(d.velocity, 1e-11);
  EXPECT_LT(d.spin, 1e-11);
  // Net forces of a packing near equilibrium are small differences of
  // large contact forces: their round-off is relative to the latter.
  EXPECT_LT(d.force, 1e-8);
  EXPECT_LT(d.torque, 1e-9);
  const std::array<double, 3> ours = engineVirial(*sim_), theirs = readVirials(kReference + "thermo.txt").at(1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(ours[k], theirs[k], 1e-12 * std::fabs(theirs[0])) << "virial " << k;
}

TEST_F(LammpsTrajectory, TheWholeRunStaysWithinRoundOffDrift) {
  const std::vector<Frame> lammps = readDump(kReference + "trajectory.dump");
  const std::vector<Frame> newton_on = readDump(kReference + "trajectory_newton_on.dump");
  const std::map<int64_t, std::array<double, 3>> virials = readVirials(kReference + "thermo.txt");
  std::unique_ptr<Simulation> nudged = engineRun(1);
  for (int64_t step : {1000, 2000, 3000}) {
    stepTo(step);
    stepTo(*nudged, step);
    const Frame reference = frameAt(lammps, step);
    const Distance lammps_drift =
        distance(reference, sim_->cell().h, dmax_, [&](int id) { return frameAt(newton_on, step).atoms.at(id); });
    const Frame ours = engineFrame(*sim_, index_);
    const Distance engine_drift =
        distance(ours, sim_->cell().h, dmax_, [&](int id) { return engineRow(*nudged, index_, id); });
    const Distance d = fromLammps(reference);
    const auto bound = [](double a, double b) { return roundOffBound(a, b); };
    EXPECT_LT(d.position, bound(lammps_drift.position, engine_drift.position)) << "step " << step;
    EXPECT_LT(d.velocity, bound(lammps_drift.velocity, engine_drift.velocity)) << "step " << step;
    EXPECT_LT(d.spin, bound(lammps_drift.spin, engine_drift.spin)) << "step " << step;
    EXPECT_LT(d.force, bound(lammps_drift.force, engine_drift.force)) << "step " << step;
    EXPECT_LT(d.torque, bound(lammps_drift.torque, engine_drift.torque)) << "step " << step;
    const std::array<double, 3> mine = engineVirial(*sim_), theirs = virials.at(step);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(mine[k], theirs[k], bound(lammps_drift.force, engine_drift.force) * std::fabs(theirs[0]))
          << "virial " << k << " at step " << step;
    std::printf(
        "step %lld: engine vs LAMMPS          position %.2g velocity %.2g spin %.2g force %.2g torque %.2g\n"
        "  LAMMPS newton on vs off         position %.2g velocity %.2g spin %.2g force %.2g torque %.2g\n"
        "  engine, dt one ulp apart        position %.2g velocity %.2g spin %.2g force %.2g torque %.2g\n",
        static_cast<long long>(step), d.position, d.velocity, d.spin, d.force, d.torque, lammps_drift.position,
        lammps_drift.velocity, lammps_drift.spin, lammps_drift.force, lammps_drift.torque, engine_drift.position,
        engine_drift.velocity, engine_drift.spin, engine_drift.force, engine_drift.torque);
  }
}

// The engine's own conventions are measurably not LAMMPS's: mid-overlap
// lever arms move a step's torques by about delta / 2R ...
TEST_F(LammpsTrajectory, MidOverlapLeverArmsAreNotLammpsAfterOneStep) {
  EngineConfig config = lammpsLaw();
  config.contact.lever_arm = LeverArm::kContactPoint;
  sim_->setContactLaw(contactLaw(config, config.contact.mu));
  stepTo(1);
  EXPECT_GT(fromLammps(frameAt(readDump(kReference + "step1.dump"), 1)).torque, 1e-4);
}

// ... and a rigidly rotated spring drifts away over the run, far beyond the
// projected one.
TEST_F(LammpsTrajectory, ARigidlyRotatedSpringDriftsFarFromLammps) {
  EngineConfig config = lammpsLaw();
  config.contact.tangential_spring = TangentialSpring::kRotate;
  std::unique_ptr<Simulation> rotating = engineRun(0);
  rotating->setContactLaw(contactLaw(config, config.contact.mu));
  stepTo(3000);
  stepTo(*rotating, 3000);
  const std::vector<Frame> lammps = readDump(kReference + "trajectory.dump");
  const Frame reference = frameAt(lammps, 3000);
  const Distance projected = fromLammps(reference);
  const Distance rotated =
      distance(reference, rotating->cell().h, dmax_, [&](int id) { return engineRow(*rotating, index_, id); });
  EXPECT_GT(rotated.velocity, 30.0 * projected.velocity);
  EXPECT_GT(rotated.spin, 30.0 * projected.spin);
}

// The damped law: LAMMPS's one damping rate for every pair (gamman = 100,
// m_ij gamman per pair: contact.damping_form = per_mass) from the same
// start, with its signed normal force (the dashpot may pull) and with its
// limit_damping (clamped). Each reference is followed to round-off by the
// engine's run of the same form, and not by the other form's. The damping
// is one more formula the two codes round differently, and its seed is
// larger: at step 3000 the engine is 36 (signed) and 9 (clamped) times the
// larger drift from LAMMPS, so the bound here is 100 times it, where the
// other form lands 1e6 times farther.
constexpr double kDampedSeeds = 100.0;
EngineConfig dampedLaw(NormalForceSign sign) {
  EngineConfig c = lammpsLaw();
  c.contact.damping_form = DampingForm::kPerMass;
  c.contact.damping_per_mass = 100.0;
  c.contact.normal_force = sign;
  return c;
}

class LammpsDampedTrajectory : public LammpsTrajectory, public ::testing::WithParamInterface<NormalForceSign> {
 protected:
  EngineConfig referenceLaw() const override { return dampedLaw(GetParam()); }
  std::string folder() const {
    return kReference + (GetParam() == NormalForceSign::kSigned ? "damped_signed/" : "damped_clamped/");
  }
};

TEST_P(LammpsDampedTrajectory, OneStepAgreesToRoundOff) {
  stepTo(1);
  const Distance d = fromLammps(frameAt(readDump(folder() + "step1.dump"), 1));
  EXPECT_LT(d.position, 1e-14);
  EXPECT_LT(d.velocity, 1e-11);
  EXPECT_LT(d.spin, 1e-11);
  EXPECT_LT(d.force, 1e-8);
  EXPECT_LT(d.torque, 1e-9);
}

TEST_P(LammpsDampedTrajectory, TheWholeRunStaysWithinRoundOffDrift) {
  const int64_t step = 3000;
  const Frame reference = frameAt(readDump(folder() + "trajectory.dump"), step);
  const Frame newton_on = frameAt(readDump(folder() + "trajectory_newton_on.dump"), step);
  std::unique_ptr<Simulation> nudged = engineRun(1);
  stepTo(step);
  stepTo(*nudged, step);
  const Distance lammps_drift =
      distance(reference, sim_->cell().h, dmax_, [&](int id) { return newton_on.atoms.at(id); });
  const Distance engine_drift = distance(engineFrame(*sim_, index_), sim_->cell().h, dmax_,
                                         [&](int id) { return engineRow(*nudged, index_, id); });
  const Distance d = fromLammps(reference);
  EXPECT_LT(d.position, roundOffBound(lammps_drift.position, engine_drift.position, kDampedSeeds));
  EXPECT_LT(d.velocity, roundOffBound(lammps_drift.velocity, engine_drift.velocity, kDampedSeeds));
  EXPECT_LT(d.spin, roundOffBound(lammps_drift.spin, engine_drift.spin, kDampedSeeds));
  EXPECT_LT(d.force, roundOffBound(lammps_drift.force, engine_drift.force, kDampedSeeds));
  EXPECT_LT(d.torque, roundOffBound(lammps_drift.torque, engine_drift.torque, kDampedSeeds));
  std::printf("step %lld: engine vs LAMMPS velocity %.2g spin %.2g (LAMMPS newton on vs off %.2g %.2g)\n",
              static_cast<long long>(step), d.velocity, d.spin, lammps_drift.velocity, lammps_drift.spin);
}

TEST_P(LammpsDampedTrajectory, TheOtherFormOfTheNormalForceIsFarFromThisReference) {
  const int64_t step = 3000;
  const NormalForceSign other =
      GetParam() == NormalForceSign::kSigned ? NormalForceSign::kClamped : NormalForceSign::kSigned;
  std::unique_ptr<Simulation> wrong = engineRun(0, dampedLaw(other));
  stepTo(step);
  stepTo(*wrong, step);
  const Frame reference = frameAt(readDump(folder() + "trajectory.dump"), step);
  const Distance right = fromLammps(reference);
  const Distance far =
      distance(reference, wrong->cell().h, dmax_, [&](int id) { return engineRow(*wrong, index_, id); });
  EXPECT_GT(far.velocity, 30.0 * right.velocity);
}

INSTANTIATE_TEST_SUITE_P(LammpsForms, LammpsDampedTrajectory,
                         ::testing::Values(NormalForceSign::kSigned, NormalForceSign::kClamped),
                         [](const auto& info) { return std::string(nameOf(kNormalForceWords, info.param)); });
