// The simulation the benchmarks step: a packing with the default
// configuration (or a given one) (the paper's contact law, cell inertia and time step) on
// `threads` threads, its forces evaluated.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/physics/simulation.h"
#include "grainlog/engine/protocols/config.h"
#include "grainlog/engine/protocols/protocols.h"

namespace grainlog::bench {

// A benchmark times sound steps only: a failed one ends it, saying why.
inline void requireOk(const StepStatus& status) {
  if (status.ok()) return;
  std::fprintf(stderr, "benchmark: the simulation failed: %s\n", status.message.c_str());
  std::exit(1);
}

// The packing under `config`'s law, cell and numerics.
inline std::unique_ptr<Simulation> initializedSimulation(Packing p, const EngineConfig& config) {
  applyCellInertia(config, p.grains, p.cell);
  auto sim = std::make_unique<Simulation>(p.grains, p.cell, contactLaw(config, config.contact.mu),
                                          simulationSettings(config, p.grains));
  requireOk(sim->initialize(p.history));
  return sim;
}

inline std::unique_ptr<Simulation> initializedSimulation(Packing p, int threads, NumericsConfig numerics = {}) {
  EngineConfig config;
  config.run.threads = threads;
  config.numerics = numerics;
  return initializedSimulation(std::move(p), config);
}

}  // namespace grainlog::bench
