// The cell under stress control settles where the internal stress equals
// the imposed one; a strain-rate-controlled axis follows its rate exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "builders.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "grainlog/engine/packings/packing_generation.h"
#include "grainlog/engine/protocols/observables.h"
#include "grainlog/engine/protocols/protocols.h"
#include "grainlog/vocabulary/input_error.h"

using namespace grainlog;

namespace {

class NullObserver : public RunObserver {
 public:
  void onMacroRow(const MacroRow& m) override { last = m; }
  MacroRow last;
};

EngineConfig smallConfig(int64_t n) {
  EngineConfig c;
  c.grains.count = n;
  c.output.macro_every = 1000;
  return c;
}

Simulation gasSimulation(const EngineConfig& config) {
  Grains g(polydisperseRadii(config.grains.count, config.grains.size_ratio, 5), 1.0);
  PeriodicCell cell = placeRandomGas(g, config.prepare.phi_initial, 5);
  applyCellInertia(config, g, cell);
  const SimulationSettings settings = simulationSettings(config, g);
  return Simulation(std::move(g), cell, contactLaw(config, 0.0), settings);
}

// One preparation, shared by the tests: its outcome and the packing it left.
struct Prepared {
  PhaseOutcome outcome;
  StressTensor stress;
  Packing packing;
};

const Prepared& prepared() {
  static const Prepared result = [] {
    const EngineConfig config = smallConfig(150);
    Simulation sim = gasSimulation(config);
    configurePreparation(sim, config);
    EXPECT_TRUE(sim.initialize().ok());
    NullObserver observer;
    StepBudget budget{3000000};
    PhaseOutcome outcome = runPreparation(sim, config, phaseReferenceNow(sim, RunPhase::kPrepare), budget, observer);
    return Prepared{outcome, sim.internalStress(), packingFromSimulation(sim)};
  }();
  return result;
}

// A frictional system from the prepared packing, its cell as left by the preparation.
Simulation preparedSimulation(const EngineConfig& config) {
  const Packing& p = prepared().packing;
  Simulation sim(p.grains, p.cell, contactLaw(config, 1.0), simulationSettings(config, p.grains));
  EXPECT_TRUE(sim.initialize(p.history).ok());
  return sim;
}

}  // namespace

TEST(CellControl, PreparationConvergesToImposedStressOnEachAxis) {
  const PhaseOutcome& out = prepared().outcome;
  ASSERT_TRUE(out.status.ok()) << out.status.message;
  EXPECT_EQ(out.stop_reason, StopReason::kEquilibrium);
  EXPECT_NEAR(prepared().stress.xx, kSigma3, 1e-4);
  EXPECT_NEAR(prepared().stress.yy, kSigma3, 1e-4);
  EXPECT_GT(out.last.phi, 0.80);
  EXPECT_LT(out.last.phi, 0.88);
}

TEST(CellControl, FrictionalPackingFollowsAnisotropicTarget) {
  Simulation sim = preparedSimulation(smallConfig(150));
  // mu = 1 and a deviatoric target: sigma_xx = 1, sigma_yy = 1.3.
  sim.cell().axis[1].stress_start = 1.3;
  double worst_late = 0.0;
  for (int k = 0; k < 150000; ++k) {
    ASSERT_TRUE(sim.step().ok());
    if (k > 100000)
      worst_late =
          std::max({worst_late, std::fabs(sim.internalStress().xx - 1.0), std::fabs(sim.internalStress().yy - 1.3)});
  }
  EXPECT_LT(worst_late, 1e-4);
  EXPECT_LT(sim.cell().h[1], sim.cell().h[0] * 1.2) << "sanity: the cell did not run away";
}

// Steps for the internal stress to come within 1% of a sudden jump of the
// target and stay there for 500 steps, in a prepared frictional packing.
// (A later stress spike, a rattler hitting the backbone of this small
// packing, is not the cell ringing.)
long settlingSteps(double mass_ratio) {
  EngineConfig config = smallConfig(150);
  config.cell.mass_ratio = mass_ratio;
  Simulation sim = preparedSimulation(config);
  applyCellInertia(config, sim.grains(), sim.cell());
  const double jump = 1e-2;
  sim.cell().axis[1].stress_start += jump;
  constexpr long kLimit = 40000, kStayInside = 500;
  long inside_since = 1;
  for (long k = 1; k <= kLimit; ++k) {
    EXPECT_TRUE(sim.step().ok());
    if (std::fabs(sim.internalStress().yy - sim.cell().axis[1].targetStress()) > 0.01 * jump) inside_since = k + 1;
    if (k - inside_since >= kStayInside) return inside_since;
  }
  return kLimit;
}

TEST(CellControl, CellOscillationDiesOutWithinAnElasticWaveCrossing) {
  // The elastic wave crossing time is T ~ 100 sqrt(N) steps (the paper's
  // window); with the default cell mass the cell settles well within it, so
  // the loading (1e-6 sigma3 per step) changes the target by far less than
  // the cell's own transient in that time.
  const long steps = settlingSteps(EngineConfig{}.cell.mass_ratio);
  std::printf("settling steps: default mass %ld\n", steps);
  EXPECT_LT(steps, static_cast<long>(100 * std::sqrt(150.0)));
  // A cell as heavy as the grains rings much longer.
  const long heavy = settlingSteps(1.0);
  std::printf("settling steps: mass ratio 1: %ld\n", heavy);
  EXPECT_GT(heavy, 3 * steps);
}

TEST(CellControl, StrainRateAxisFollowsPrescribedRate) {
  Simulation sim = preparedSimulation(smallConfig(150));
  // x compressed at a true strain rate, y under stress control.
  PeriodicCell& cell = sim.cell();
  cell.axis[0].control = AxisControl::kStrainRate;
  cell.axis[0].strain_rate = -2e-3;
  const double hx0 = cell.h[0], t0 = sim.time();
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim.step().ok());
  const double expected = hx0 * std::exp(-2e-3 * (sim.time() - t0));
  EXPECT_NEAR(sim.cell().h[0], expected, 1e-12 * expected);
  EXPECT_GT(sim.internalStress().xx, 1.0) << "compressing x loads the packing along x";
}

// A packing at rest in a cell that compresses along x: with the cell's
// motion included, each contact's dashpot sees the approach hdot/h l_x and
// resists it (sigma_xx above its value at rest); excluded (LAMMPS's fix
// nph), the forces are those of the cell at rest, bit for bit.
TEST(CellControl, ContactsExcludingTheCellsMotionDoNotDampIt) {
  auto stressWhileCompressing = [](CellMotionInContacts seen, double rate) {
    const EngineConfig config = smallConfig(150);
    const Packing& p = prepared().packing;
    Grains grains = p.grains;
    for (std::vector<double>* u : {&grains.state.ux, &grains.state.uy, &grains.state.spin})
      std::fill(u->begin(), u->end(), 0.0);
    PeriodicCell cell = p.cell;
    cell.hdot = {rate * cell.h[0], 0.0};
    Simulation sim(grains, cell, contactLaw(config, 1.0), simulationSettings(config, grains));
    sim.setCellMotionInContacts(seen);
    EXPECT_TRUE(sim.initialize(p.history).ok());
    return sim.internalStress();
  };
  const StressTensor at_rest = stressWhileCompressing(CellMotionInContacts::kIncluded, 0.0);
  const StressTensor included = stressWhileCompressing(CellMotionInContacts::kIncluded, -1e-3);
  const StressTensor excluded = stressWhileCompressing(CellMotionInContacts::kExcluded, -1e-3);
  EXPECT_GT(included.xx, at_rest.xx + 1e-4) << "the dashpots resist the cell's compression";
  EXPECT_EQ(excluded.xx, at_rest.xx);
  EXPECT_EQ(excluded.yy, at_rest.yy);
  EXPECT_EQ(excluded.xy, at_rest.xy);
}

TEST(CellControl, PackingPushingHarderMakesCellGrow) {
  // Compression positive: internal stress above the target accelerates h outward.
  PeriodicCell cell;
  cell.mass = 2.0;
  cell.axis[0].stress_start = 1.0;
  cell.axis[1].stress_start = 1.0;
  cell.h = {4.0, 5.0};
  kickCellSecondHalf(cell, 0.01, StressTensor{1.5, 0.5, 0.0});
  EXPECT_GT(cell.hdot[0], 0.0);
  EXPECT_LT(cell.hdot[1], 0.0);
  // M hddot = (S / h_a)(sigma_int - sigma_ext): the force on a side is the stress times the other side.
  EXPECT_DOUBLE_EQ(cell.hddot[0], 5.0 * 0.5 / 2.0);
  EXPECT_DOUBLE_EQ(cell.hddot[1], 4.0 * -0.5 / 2.0);
}

TEST(CellControl, RampAddsExactIncrements) {
  AxisLoading axis;
  axis.stress_start = 1.0;
  axis.stress_increment = 1e-6;
  axis.ramp_step = 10000000;
  EXPECT_NEAR(axis.targetStress(), 11.0, 1e-12);
}

TEST(CellControl, AHeavilyDampedCellCreepsTowardsItsTerminalRateWithoutFlickering) {
  // c dt / 2M = 5: an explicit damping term in a half kick would overshoot
  // and flip the rate's sign every step. The packing pushes harder than the
  // target on x by a constant 0.1, so the cell must creep outwards with a
  // rate that rises monotonically to the terminal F / c.
  PeriodicCell cell;
  cell.mass = 1.0;
  cell.damping = 1e4;
  cell.h = {10.0, 10.0};
  cell.axis[0].stress_start = 1.0;
  cell.axis[1].control = AxisControl::kStrainRate;  // held fixed
  const double dt = 1e-3;
  const StressTensor pushing{1.1, 1.0, 0.0};
  double previous_h = cell.h[0], previous_rate = 0.0;
  for (int k = 0; k < 400; ++k) {
    kickCellFirstHalf(cell, dt);
    driftCell(cell, dt);
    kickCellSecondHalf(cell, dt, pushing);
    if (k > 0) {
      ASSERT_GT(cell.h[0], previous_h) << "step " << k;  // the first drift is at rate 0
    }
    ASSERT_GE(cell.hdot[0], previous_rate) << "step " << k;
    previous_h = cell.h[0];
    previous_rate = cell.hdot[0];
  }
  const double terminal = cell.h[1] * 0.1 / cell.damping;  // F / c, F = (S / h_x) (sigma_int - sigma_ext)
  EXPECT_NEAR(cell.hdot[0], terminal, 1e-3 * terminal);
  EXPECT_EQ(cell.h[1], 10.0);
}

// biaxial.control = strain: the axial side follows exp(-rate t) exactly while
// sigma3 is held on the other, and tau is the packing's own deviator.
TEST(CellControl, StrainControlledBiaxialCompressesAtItsRateWithSigma3Held) {
  EngineConfig config = smallConfig(150);
  config.biaxial.control = AxisControl::kStrainRate;
  config.biaxial.strain_rate = 2e-4;
  config.biaxial.stop_eps1 = 1.0;
  config.output.macro_every = 500;
  Simulation sim = preparedSimulation(config);
  configureBiaxial(sim, config);
  const double hy0 = sim.cell().h[1], t0 = sim.time();
  NullObserver observer;
  StepBudget budget{20000};
  const PhaseOutcome out = runBiaxial(sim, config, phaseReferenceNow(sim, RunPhase::kBiaxial), budget, observer);
  ASSERT_TRUE(out.status.ok()) << out.status.message;
  EXPECT_EQ(out.stop_reason, StopReason::kRunMaxSteps);
  const double expected = hy0 * std::exp(-2e-4 * (sim.time() - t0));
  EXPECT_NEAR(sim.cell().h[1], expected, 1e-12 * expected);
  const StressTensor& s = sim.internalStress();
  EXPECT_NEAR(s.xx, 1.0, 0.05) << "sigma3 held on the lateral side";
  EXPECT_DOUBLE_EQ(deviator(sim), s.yy - sim.cell().axis[0].targetStress()) << "tau from the packing's sigma_yy";
  EXPECT_GT(observer.last.tau, 0.2) << "compressing y loads the packing along y";
}

// Both sides strain-driven at rate 0: the cell is held fixed, exactly.
TEST(CellControl, BothSidesAtStrainRateZeroHoldTheCellFixed) {
  EngineConfig config = smallConfig(150);
  config.biaxial.control = AxisControl::kStrainRate;
  config.biaxial.lateral_control = AxisControl::kStrainRate;
  Simulation sim = preparedSimulation(config);
  configureBiaxial(sim, config);
  const std::array<double, 2> h0 = sim.cell().h;
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(sim.step().ok());
  EXPECT_EQ(sim.cell().h, h0);
  EXPECT_EQ(sim.cell().hdot[0], 0.0);
  EXPECT_EQ(sim.cell().hdot[1], 0.0);
}

// The cell's inertia is checked with the packing's own masses, and its heavy
// bound is the preparation's: a biaxial test alone may load through a heavy
// cell; a cell held fixed has no inertia to check.
TEST(CellControl, CellInertiaIsCheckedAgainstThePackingsOwnMasses) {
  EngineConfig config;
  config.cell.mass_ratio = 5.0;
  EXPECT_THROW(checkCellInertia(config, 5.0), InputError) << "preparing: too heavy";
  config.run.protocol = Protocol::kBiaxial;
  config.grains.from_file = "packing.h5";
  EXPECT_NO_THROW(checkCellInertia(config, 5.0)) << "a biaxial test alone may load a heavy cell";
  config.cell.mass_ratio = 1e-7;
  EXPECT_THROW(checkCellInertia(config, 5.0), InputError) << "an undamped feather-weight cell rings";
  config.biaxial.control = AxisControl::kStrainRate;
  config.biaxial.lateral_control = AxisControl::kStrainRate;
  EXPECT_NO_THROW(checkCellInertia(config, 5.0)) << "a fixed cell has no dynamics";
  config.cell.mass_ratio = 5.0;
  config.run.protocol = Protocol::kPrepareThenBiaxial;
  config.grains.from_file.clear();
  config.grains.size_ratio = 3.0;
  EXPECT_THROW(validate(config), InputError) << "a generated packing is checked by validate()";
}
