// Two threads against one in the same moments of the host:
//   build/bench/grainlog_paired_threads PACKING.h5 [CYCLES=10] [BLOCK=200] [OTHER_PACKING.h5]
// A one-thread and a two-thread simulation of the same packing step in
// turn, BLOCK steps at a time, in one process, so that the host's
// minute-to-minute swings fall on both alike (alternating whole processes
// cannot get closer than seconds). The VM's vCPUs need not run at the same
// speed (docs/performance.md), so the main thread is pinned to one core for
// a cycle and to the other for the next: the one thread runs on each core in
// turn, and the two-thread simulation's caller with it, its worker on the
// core left free. CYCLES counts pairs of such cycles.
//
// Prints the medians of microseconds per step and, paired by pair of
// cycles, the two threads' rate against the mean of the one thread's on the
// two cores. With OTHER_PACKING (the same scene another way, e.g. the same
// seed prepared by another build, its grains in another order) its two
// simulations join the same cycles, and the other's rates against the
// first's are printed too.
#include <algorithm>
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
using bench::allowedCores;
using bench::pinTo;

namespace {

double microsecondsPerStep(Simulation& sim, int steps) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) bench::requireOk(sim.step());
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / steps;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  char text[80];
  std::snprintf(text, sizeof text, "all %.2f-%.2f, quartiles %.2f-%.2f", v.front(), v.back(), v[v.size() / 4],
                v[3 * v.size() / 4]);
  return text;
}

// One packing's one-thread and two-thread simulations and their timings.
struct Contender {
  std::string name;
  std::unique_ptr<Simulation> one, two;
  std::vector<double> one_on[2], two_threads, scaling;
  double rates[2][2] = {};  // [core of the main thread][one thread, two threads], steps per microsecond

  // Built unpinned: a team's worker keeps the affinity it was started with.
  Contender(const std::string& path, int block) : name(path) {
    const Packing packing = loadPacking(path);
    one = bench::initializedSimulation(packing, 1);
    two = bench::initializedSimulation(packing, 2);
    microsecondsPerStep(*one, block);
    microsecondsPerStep(*two, block);
  }

  // The two-thread block first: its worker, spinning a while before it
  // sleeps, does so on the other core while the one thread runs here.
  void cycle(int k, int block) {
    const double t2 = microsecondsPerStep(*two, block);
    const double t1 = microsecondsPerStep(*one, block);
    one_on[k].push_back(t1);
    two_threads.push_back(t2);
    rates[k][0] = 1.0 / t1;
    rates[k][1] = 1.0 / t2;
    if (k == 1) scaling.push_back(rate(2) / rate(1));
  }
  // The sum over the two cores of this pair of cycles' rates on `threads` (1 or 2).
  double rate(int threads) const { return rates[0][threads - 1] + rates[1][threads - 1]; }

  void print(const int core[2]) const {
    std::printf("%s, microseconds per step, medians:\n", name.c_str());
    for (int k = 0; k < 2; ++k) std::printf("  one thread on core %d: %.1f\n", core[k], median(one_on[k]));
    std::printf("  two threads (shares following their speed): %.1f\n", median(two_threads));
    std::printf("  two threads against one thread (the mean of the two cores), paired: %.2fx (%s)\n", median(scaling),
                spread(scaling).c_str());
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: grainlog_paired_threads PACKING.h5 [CYCLES=10] [BLOCK=200] [OTHER_PACKING.h5]\n");
    return 2;
  }
  const int cycles = argc > 2 ? std::atoi(argv[2]) : 10;
  const int block = argc > 3 ? std::atoi(argv[3]) : 200;
  const std::vector<int> cores = allowedCores();
  if (cores.size() < 2 || cycles < 1 || block < 1) {
    std::fprintf(stderr, "grainlog_paired_threads: needs two cores (has %zu), CYCLES >= 1 and BLOCK >= 1\n",
                 cores.size());
    return 2;
  }
  const int core[2] = {cores[0], cores[1]};

  std::vector<std::unique_ptr<Contender>> contenders;
  contenders.push_back(std::make_unique<Contender>(argv[1], block));
  if (argc > 4) contenders.push_back(std::make_unique<Contender>(argv[4], block));
  if (contenders.back()->one->grains().size() != contenders[0]->one->grains().size()) {
    std::fprintf(stderr,
                 "grainlog_paired_threads: OTHER_PACKING %s has %zu grains, PACKING %s has %zu: not the same scene\n",
                 argv[4], contenders.back()->one->grains().size(), argv[1], contenders[0]->one->grains().size());
    return 2;
  }

  std::vector<double> other_one, other_two;  // the other packing's rates against the first's, paired
  for (int cycle = 0; cycle < 2 * cycles; ++cycle) {
    const int k = cycle % 2;
    pinTo({core[k]});
    for (auto& c : contenders) c->cycle(k, block);
    if (k == 1 && contenders.size() == 2) {
      other_one.push_back(contenders[1]->rate(1) / contenders[0]->rate(1));
      other_two.push_back(contenders[1]->rate(2) / contenders[0]->rate(2));
    }
  }
  pinTo(cores);
  std::printf("%zu grains, %d pairs of cycles of %d steps each\n", contenders[0]->one->grains().size(), cycles, block);
  for (const auto& c : contenders) c->print(core);
  if (contenders.size() == 2) {
    std::printf("the second packing's rate against the first's, paired:\n");
    std::printf("  one thread (the mean of the two cores): %.3fx (%s)\n", median(other_one), spread(other_one).c_str());
    std::printf("  two threads: %.3fx (%s)\n", median(other_two), spread(other_two).c_str());
  }
}
