// The packing the kernel benchmarks step: the one GRAINLOG_BENCH_PACKING
// names, or else a packing of n grains prepared here once, with the paper's
// preparation settled by FIRE's steering (prepare.fire_alpha = 0.001,
// docs/model.md), and kept in the build folder (GRAINLOG_BENCH_CACHE_DIR)
// for every later run: about 3e5 steps, under a minute at N = 10000.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_simulation.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/packings/packing_generation.h"
#include "grainlog/engine/protocols/protocols.h"

namespace grainlog::bench {

class NoObserver : public RunObserver {
 public:
  void onMacroRow(const MacroRow&) override {}
};

inline Packing preparePacking(int64_t n) {
  EngineConfig config;
  config.grains.count = n;
  config.prepare.fire_alpha = 1e-3;
  Grains grains(polydisperseRadii(n, config.grains.size_ratio, 1), 1.0);
  PeriodicCell cell = placeRandomGas(grains, config.prepare.phi_initial, 1);
  applyCellInertia(config, grains, cell);
  const SimulationSettings settings = simulationSettings(config, grains);
  Simulation sim(std::move(grains), cell, contactLaw(config, 0.0), settings);
  configurePreparation(sim, config);
  requireOk(sim.initialize());
  NoObserver quiet;
  StepBudget budget{config.prepare.max_steps};
  const PhaseOutcome out = runPreparation(sim, config, phaseReferenceNow(sim, RunPhase::kPrepare), budget, quiet);
  requireOk(out.status);
  return packingFromSimulation(sim);
}

inline Packing benchPacking(int64_t n) {
  if (const char* path = std::getenv("GRAINLOG_BENCH_PACKING")) return loadPacking(path);
  namespace fs = std::filesystem;
  const fs::path cached = fs::path(GRAINLOG_BENCH_CACHE_DIR) / ("prepared_" + std::to_string(n) + ".h5");
  if (!fs::exists(cached)) {
    std::fprintf(stderr, "benchmark: preparing a packing of %lld grains once, into %s ...\n", static_cast<long long>(n),
                 cached.c_str());
    fs::create_directories(cached.parent_path());
    // Written beside and renamed: a benchmark stopped midway leaves no half file.
    fs::path partial = cached;
    partial.replace_extension(".partial.h5");
    writePacking(partial.string(), preparePacking(n), "grainlog benchmark");
    fs::rename(partial, cached);
  }
  return loadPacking(cached.string());
}

}  // namespace grainlog::bench
