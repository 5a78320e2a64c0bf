// Where a step's time goes, on one thread and on two, on the same packing:
//   build/bench/grainlog_step_phases PACKING.h5 [ROUNDS] [STEPS]
// Each round steps a one-thread simulation on each of the first two cores in
// turn (pinned: the VM's vCPUs need not run at the same speed) and a
// two-thread one, STEPS steps each (default 3000, after 200 to settle), and
// prints microseconds per step: the whole step, each phase (PhaseProfile), and
// on two threads how long each thread's share of each pass (kick_drift, pair,
// kick) took, with the shares kept even and with the shares following the
// threads' speed (the engine's default). On equal cores the even shares finish
// together; a gap between them is the cores' speeds differing
// (docs/performance.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bench_simulation.h"
#include "cores.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/physics/simulation.h"

using namespace grainlog;

namespace {

// `where` names the core a pinned one-thread run is on ("" when unpinned).
void measure(const std::string& path, int threads, bool even_shares, int steps, const std::string& where = "") {
  auto sim = bench::initializedSimulation(loadPacking(path), threads);
  if (even_shares) sim->runtime().fixShares(std::vector<double>(threads, 1.0 / threads));
  for (int k = 0; k < 200; ++k) bench::requireOk(sim->step());
  const PhaseProfile before = sim->profile();
  // Per pass (kick_drift, pair_forces, kick), each thread's share's seconds.
  std::vector<std::vector<double>> share_seconds(3, std::vector<double>(static_cast<size_t>(threads), 0.0));
  const StepRuntime& runtime = sim->runtime();
  const WorkSplit* splits[3] = {&runtime.kickDrift().split(), &runtime.pairs().split(), &runtime.kick().split()};
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    bench::requireOk(sim->step());
    for (int pass = 0; pass < 3; ++pass)
      for (int t = 0; t < threads; ++t) share_seconds[pass][t] += splits[pass]->lastSeconds(t);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double us = 1e6 / steps;
  const std::string shares = even_shares ? ", even" : ", following";
  const std::string who = std::to_string(threads) + (threads == 1 ? " thread" + where : " threads" + shares);
  std::printf("%-22s step %6.1f |", who.c_str(), seconds * us);
  for (int p = 0; p < static_cast<int>(Phase::kCount); ++p)
    std::printf(" %s %6.1f", phaseName(static_cast<Phase>(p)),
                (sim->profile().seconds(static_cast<Phase>(p)) - before.seconds(static_cast<Phase>(p))) * us);
  if (threads > 1) {
    const char* pass_names[3] = {"kick_drift", "pair", "kick"};
    for (int pass = 0; pass < 3; ++pass) {
      std::printf(" | %s shares", pass_names[pass]);
      for (int t = 0; t < threads; ++t) std::printf(" %.1f", share_seconds[pass][t] * us);
      std::printf(" (at %.0f%%)", 100.0 * splits[pass]->share(0));
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: grainlog_step_phases PACKING.h5 [ROUNDS] [STEPS]\n");
    return 2;
  }
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 3000;
  const std::vector<int> cores = bench::allowedCores();
  for (int r = 0; r < rounds; ++r) {
    for (size_t k = 0; k < cores.size() && k < 2; ++k) {
      bench::pinTo({cores[k]});
      measure(argv[1], 1, false, steps, " on core " + std::to_string(cores[k]));
    }
    bench::pinTo(cores);  // the two-thread simulations start their worker unpinned
    measure(argv[1], 2, true, steps);
    measure(argv[1], 2, false, steps);
  }
}
