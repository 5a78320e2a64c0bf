// A long run's conservation laws, checked: 1e7 steps (by default) of an
// undamped frictionless gas of 120 polydisperse disks in a fixed periodic
// cell, where velocity Verlet must keep the total energy within a bounded
// band (its mean wanders, printed as the drift) and the total momentum at zero; plus the
// sigma1 ramp after 1e7 increments of 1e-6, which must be exact to 1e-12.
//
//   build/examples/grainlog_long_run_drift [STEPS [STEP_FACTOR [SKIN]]]
//   (20 s per 1e7 steps; defaults: factor 0.04, skin 0.3 Dmin as neighbor.skin)
//
// Exits 1 if a bound is crossed. Not part of the test suite (too long);
// tests/test_energy.cpp checks the same over 4000 steps.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "grainlog/engine/packings/packing_generation.h"
#include "grainlog/engine/physics/simulation.h"
#include "grainlog/engine/protocols/observables.h"

using namespace grainlog;

namespace {

Simulation undampedGas(size_t n, double phi, uint64_t seed, double step_factor, double skin_dmin) {
  Grains g(polydisperseRadii(static_cast<int64_t>(n), 3.0, seed), 1.0);
  PeriodicCell cell = placeRandomGas(g, phi, seed);
  for (auto& axis : cell.axis) {
    axis.control = AxisControl::kStrainRate;  // held fixed
    axis.strain_rate = 0.0;
  }
  giveRandomVelocities(g, 0.05, 0.0, seed + 17);  // no spins: a frictionless gas never turns them
  const double kn = 1000.0;
  SimulationSettings settings;
  settings.dt = step_factor * std::sqrt(g.minMass() / kn);
  settings.skin = skin_dmin * 2.0 * g.minRadius();
  return Simulation(std::move(g), cell, ContactLaw(kn, kn, 0.0, 0.0), settings);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 10000000;
  const double step_factor = argc > 2 ? std::atof(argv[2]) : 0.04;
  if (steps < 1000) {
    std::fprintf(stderr, "STEPS = %s: give at least 1000\n", argc > 1 ? argv[1] : "");
    return 2;
  }
  if (!(step_factor > 0.0 && step_factor <= 0.2)) {
    std::fprintf(stderr, "STEP_FACTOR = %s: give a number in (0, 0.2]\n", argv[2]);
    return 2;
  }
  const double skin = argc > 3 ? std::atof(argv[3]) : 0.3;
  if (!(skin > 0.0 && skin <= 2.0)) {
    std::fprintf(stderr, "SKIN = %s: give a number in (0, 2] (units of Dmin)\n", argv[3]);
    return 2;
  }
  Simulation sim = undampedGas(120, 0.6, 42, step_factor, skin);
  if (!sim.initialize().ok()) return 1;
  const double e0 = sim.kinetic().energy + elasticEnergy(sim);
  double worst_first_tenth = 0.0, worst = 0.0, worst_momentum = 0.0, momentum_scale = 0.0;
  double mean_first_tenth = 0.0, mean_last_tenth = 0.0;  // signed: a drift moves the mean
  long samples_tenth = 0;
  const GrainState& s = sim.grains().state;
  const auto& mass = sim.grains().props.mass;
  for (size_t k = 0; k < mass.size(); ++k) momentum_scale += mass[k] * std::hypot(s.ux[k], s.uy[k]);
  for (long k = 1; k <= steps; ++k) {
    const StepStatus status = sim.step();
    if (!status.ok()) {
      std::fprintf(stderr, "step %ld: %s\n", k, status.message.c_str());
      return 1;
    }
    if (k % 1000 != 0) continue;
    const double signed_error = (sim.kinetic().energy + elasticEnergy(sim) - e0) / e0;
    const double error = std::fabs(signed_error);
    worst = std::max(worst, error);
    if (k <= steps / 10) {
      worst_first_tenth = std::max(worst_first_tenth, error);
      mean_first_tenth += signed_error;
      ++samples_tenth;
    }
    if (k > steps - steps / 10) mean_last_tenth += signed_error;
    double px = 0, py = 0;
    for (size_t g = 0; g < mass.size(); ++g) {
      px += mass[g] * s.ux[g];
      py += mass[g] * s.uy[g];
    }
    worst_momentum = std::max(worst_momentum, std::hypot(px, py) / momentum_scale);
  }
  AxisLoading ramp;
  ramp.stress_start = 1.0;
  ramp.stress_increment = 1e-6;
  ramp.ramp_step = 10000000;
  const double ramp_error = std::fabs(ramp.targetStress() - 11.0);

  std::printf("%ld steps of 120 undamped frictionless disks (step factor %g, skin %g Dmin):\n", steps, step_factor,
              skin);
  mean_first_tenth /= samples_tenth;
  mean_last_tenth /= samples_tenth;
  const double drift = std::fabs(mean_last_tenth - mean_first_tenth);
  std::printf(
      "  energy: largest relative error %.3g (first tenth of the run: %.3g); mean error %.3g in the first "
      "tenth, %.3g in the last: drift %.3g\n",
      worst, worst_first_tenth, mean_first_tenth, mean_last_tenth, drift);
  std::printf("  momentum: largest |P| / sum m|u| = %.3g\n", worst_momentum);
  std::printf("  sigma1 after 1e7 increments of 1e-6: off by %.3g\n", ramp_error);
  // Bounded: the error stays in the band of tests/test_energy.cpp (2e-3 at
  // the paper's step, scaling as dt^2) over the whole run; the drift of
  // its mean is printed (it wanders: 1.7e-4 over 2e6 steps, 6.7e-5 over
  // 1e7, at factor 0.04); momentum at round-off; the ramp exact.
  const double band = 2e-3 * (step_factor / 0.04) * (step_factor / 0.04);
  const bool ok = worst < band && worst_momentum < 1e-10 && ramp_error < 1e-12;
  std::printf("%s\n", ok ? "within bounds" : "BOUND CROSSED");
  return ok ? 0 : 1;
}
