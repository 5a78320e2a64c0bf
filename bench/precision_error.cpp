// What numerics.precision = mixed costs in accuracy, against double
// (docs/tradeoffs.md, "Arithmetic precision"):
//   1. an undamped frictionless gas: the energy's band and drift over STEPS
//      steps in each arithmetic;
//   2. a loaded packing (a snapshot of a run, strained at its own rates):
//      how far the mixed trajectory moves from the double one, beside how
//      far a double trajectory moves from it when one coordinate of one
//      grain is nudged by one ulp (the chaos any change of rounding meets).
//
//   build/bench/grainlog_precision_error SNAPSHOT.h5 [STEPS=100000]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_simulation.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/packings/packing_generation.h"
#include "grainlog/engine/physics/simulation.h"
#include "grainlog/engine/protocols/observables.h"
#include "grainlog/engine/protocols/protocols.h"

using namespace grainlog;

namespace {

void energyOfAnUndampedGas(long steps, Precision precision) {
  Grains g(polydisperseRadii(1000, 3.0, 7), 1.0);
  PeriodicCell cell = placeRandomGas(g, 0.6, 7);
  for (auto& axis : cell.axis) axis.control = AxisControl::kStrainRate;  // held fixed
  giveRandomVelocities(g, 0.05, 0.0, 24);
  const double kn = 1000.0;
  SimulationSettings settings;
  settings.dt = 0.04 * std::sqrt(g.minMass() / kn);
  settings.skin = 0.3 * 2.0 * g.minRadius();
  settings.precision = precision;
  Simulation sim(std::move(g), cell, ContactLaw(kn, kn, 0.0, 0.0), settings);
  bench::requireOk(sim.initialize());
  const double e0 = sim.kinetic().energy + elasticEnergy(sim);
  double worst = 0.0, first = 0.0, last = 0.0;
  const long tenth = steps / 10;
  for (long k = 0; k < steps; ++k) {
    bench::requireOk(sim.step());
    const double e = (sim.kinetic().energy + elasticEnergy(sim)) / e0 - 1.0;
    worst = std::max(worst, std::fabs(e));
    if (k < tenth) first += e / tenth;
    if (k >= steps - tenth) last += e / tenth;
  }
  std::printf("gas  %-6s N = 1000, %ld steps: |E/E0 - 1| <= %.2e, drift (last tenth - first) %+.2e\n",
              precision == Precision::kMixed ? "mixed" : "double", steps, worst, last - first);
}

Simulation loadedPacking(const Packing& p, Precision precision) {
  EngineConfig config;
  SimulationSettings settings = simulationSettings(config, p.grains);
  settings.precision = precision;
  PeriodicCell cell = p.cell;
  for (int a = 0; a < 2; ++a) {
    cell.axis[a].control = AxisControl::kStrainRate;
    cell.axis[a].strain_rate = p.cell.hdot[a] / p.cell.h[a];
  }
  Simulation sim(p.grains, cell, contactLaw(config, config.contact.mu), settings);
  bench::requireOk(sim.initialize(p.history));
  return sim;
}

// RMS distance between the grains of two simulations of the same grains, in Dmin.
double rmsDistance(const Simulation& a, const Simulation& b) {
  const auto& sa = a.grains().state;
  const auto& sb = b.grains().state;
  double sum = 0.0;
  for (size_t k = 0; k < sa.sx.size(); ++k) {
    const double dx = a.cell().h[0] * (sa.sx[k] + sa.image_x[k]) - b.cell().h[0] * (sb.sx[k] + sb.image_x[k]);
    const double dy = a.cell().h[1] * (sa.sy[k] + sa.image_y[k]) - b.cell().h[1] * (sb.sy[k] + sb.image_y[k]);
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum / static_cast<double>(sa.sx.size())) / (2.0 * a.grains().minRadius());
}

void divergenceFrom(const std::string& snapshot, long steps) {
  const Packing p = loadPacking(snapshot);
  Packing nudged = p;
  nudged.grains.state.sx[0] = std::nextafter(nudged.grains.state.sx[0], 1.0);
  Simulation in_double = loadedPacking(p, Precision::kDouble);
  Simulation in_mixed = loadedPacking(p, Precision::kMixed);
  Simulation one_ulp = loadedPacking(nudged, Precision::kDouble);
  std::printf("packing %s: %zu grains, %zu contacts touching\n", snapshot.c_str(), p.grains.size(),
              static_cast<size_t>(in_double.pairSums().touching));
  std::printf("%10s %22s %22s  (RMS distance from the double run, Dmin)\n", "step", "mixed", "double, one ulp");
  long next = 1;
  for (long k = 1; k <= steps; ++k) {
    bench::requireOk(in_double.step());
    bench::requireOk(in_mixed.step());
    bench::requireOk(one_ulp.step());
    if (k == next) {
      std::printf("%10ld %22.3e %22.3e\n", k, rmsDistance(in_double, in_mixed), rmsDistance(in_double, one_ulp));
      next *= 10;
    }
  }
  const auto& m = in_mixed.internalStress();
  const auto& d = in_double.internalStress();
  std::printf(
      "after %ld steps: sigma_xx %.6f (double) %.6f (mixed), sigma_yy %.6f %.6f, slip onsets in the step %ld %ld\n",
      steps, d.xx, m.xx, d.yy, m.yy, in_double.pairSums().slip_onsets, in_mixed.pairSums().slip_onsets);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: grainlog_precision_error SNAPSHOT.h5 [STEPS=100000]\n");
    return 2;
  }
  const long steps = argc > 2 ? std::atol(argv[2]) : 100000;
  if (steps < 10) {
    std::fprintf(stderr, "STEPS = %s: give at least 10\n", argv[2]);
    return 2;
  }
  energyOfAnUndampedGas(steps, Precision::kDouble);
  energyOfAnUndampedGas(steps, Precision::kMixed);
  divergenceFrom(argv[1], steps);
  return 0;
}
