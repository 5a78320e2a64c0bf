// Google Benchmark of the step's kernels on a prepared packing.
//
//   build/bench/grainlog_kernel_bench [--benchmark_filter=...]
//   GRAINLOG_BENCH_PACKING=runs/paper_10000/prepared.h5 build/bench/grainlog_kernel_bench
//
// With GRAINLOG_BENCH_PACKING the kernels run on that packing; otherwise on
// one of N = 10000 that the first run prepares and keeps in the build
// folder (bench_packing.h).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "bench_packing.h"
#include "bench_simulation.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/engine/physics/integrator.h"
#include "grainlog/engine/physics/simulation.h"

using namespace grainlog;

namespace {

using bench::benchPacking;

std::unique_ptr<Simulation> benchSimulation(int64_t n, int threads) {
  return bench::initializedSimulation(benchPacking(n), threads);
}

void setCounters(benchmark::State& state, const Simulation& sim) {
  state.counters["grains"] = static_cast<double>(sim.grains().size());
  state.counters["pairs"] = static_cast<double>(sim.contacts().size());
  state.counters["particle_steps/s"] = benchmark::Counter(
      static_cast<double>(sim.grains().size()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The pair kernel and arithmetic of a benchmark's last argument: 0 double
// on the vector kernel, 1 double on the scalar kernel, 2 mixed (scalar).
NumericsConfig numericsOf(int64_t choice) {
  NumericsConfig numerics;
  numerics.pair_kernel = choice == 0 ? PairKernel::kVector : PairKernel::kScalar;
  numerics.precision = choice == 2 ? Precision::kMixed : Precision::kDouble;
  return numerics;
}

void BM_PairForces(benchmark::State& state) {
  auto sim = benchSimulation(state.range(0), static_cast<int>(state.range(1)));
  ThreadTeam team(sim->settings().threads);  // the pass's own (the simulation's sleeps)
  ParallelPass pass(team, true);
  for (auto _ : state) {
    PairSums sums =
        computePairForces({sim->law(), sim->cell().h, {0.0, 0.0}, sim->dt()}, sim->grains(), sim->contacts(), pass);
    benchmark::DoNotOptimize(sums);
  }
  setCounters(state, *sim);
}

// The step's force phase: pair forces and each grain's sum in one pass.
// state.range(2): the arithmetic (0 double, 1 mixed).
void BM_PairForcesAndScatter(benchmark::State& state) {
  auto sim = bench::initializedSimulation(benchPacking(state.range(0)), static_cast<int>(state.range(1)),
                                          numericsOf(state.range(2)));
  ThreadTeam team(sim->settings().threads);  // the pass's own (the simulation's sleeps)
  ParallelPass even(team, true);
  ScatterPlan plan = planScatter(sim->contacts(), sim->grains().size(), even);
  const SimulationSettings& settings = sim->settings();
  const PairPassContext context{sim->law(), sim->cell().h,      {0.0, 0.0},
                                sim->dt(),  settings.precision, settings.pair_kernel};
  GrainRecordSet records;  // current for no step: every pass packs them (in a step, the drift writes them)
  for (auto _ : state) {
    PairSums sums = computePairForcesAndScatter(context, sim->grains(), sim->contacts(), plan, records, even);
    benchmark::DoNotOptimize(sums);
  }
  setCounters(state, *sim);
  state.counters["shared_grains"] = static_cast<double>(plan.shared_grains.size());
}

void BM_KickAndMeasure(benchmark::State& state) {
  auto sim = benchSimulation(state.range(0), static_cast<int>(state.range(1)));
  ThreadTeam team(sim->settings().threads);  // the pass's own (the simulation's sleeps)
  ParallelPass even(team, true);
  for (auto _ : state) benchmark::DoNotOptimize(kickGrainsAndMeasure(sim->grains(), 0.0, even));
  setCounters(state, *sim);
}

void BM_Gather(benchmark::State& state) {
  auto sim = benchSimulation(state.range(0), static_cast<int>(state.range(1)));
  ThreadTeam team(sim->settings().threads);  // the pass's own (the simulation's sleeps)
  ParallelPass even(team, true);
  for (auto _ : state) {
    gatherGrainForces(sim->law(), sim->contacts(), sim->grains(), even);
    benchmark::ClobberMemory();
  }
  setCounters(state, *sim);
}

void BM_NeighborBuild(benchmark::State& state) {
  auto sim = benchSimulation(state.range(0), 1);
  NeighborList list(sim->settings().skin);
  ContactStore store;
  for (auto _ : state) {
    list.build(sim->grains(), sim->cell(), store);
    benchmark::DoNotOptimize(store.key.data());
  }
  setCounters(state, *sim);
}

// A whole step. state.range(2) = 1 fixes every pass's split even, as the
// engine can also run them (the shares otherwise follow the threads' speed).
void BM_Step(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(1));
  auto sim = benchSimulation(state.range(0), threads);
  sim->cell().axis[0].control = AxisControl::kStrainRate;  // hold the cell: the squeezed gas would expand
  sim->cell().axis[1].control = AxisControl::kStrainRate;
  if (state.range(2) != 0) sim->runtime().fixShares(std::vector<double>(threads, 1.0 / threads));
  for (auto _ : state) benchmark::DoNotOptimize(sim->step());
  setCounters(state, *sim);
  const WorkSplit& pair_shares = sim->runtime().pairs().split();
  state.counters["pair_share_0"] = pair_shares.share(0);  // thread 0's share of the pairs at the end
  state.counters["pair_moves_per_1000_steps"] =
      1000.0 * static_cast<double>(pair_shares.moves()) / static_cast<double>(sim->stepCount());
}

// A whole step on one thread with each kernel and arithmetic
// (state.range(1), numericsOf), the cell held as in BM_Step.
void BM_StepKernel(benchmark::State& state) {
  auto sim = bench::initializedSimulation(benchPacking(state.range(0)), 1, numericsOf(state.range(1)));
  sim->cell().axis[0].control = AxisControl::kStrainRate;
  sim->cell().axis[1].control = AxisControl::kStrainRate;
  for (auto _ : state) benchmark::DoNotOptimize(sim->step());
  setCounters(state, *sim);
}

// A whole biaxial step on one thread (both sides at a stress, sigma1
// ramped) on a packing at rest at sigma3 (the anchors' 2500 disks that
// LAMMPS prepared, tests/lammps_reference), so that every option steps the
// same state, with each of the law's and the cell's options (state.range(0)):
// 0 the defaults, 1 contact.damping_form = per_mass, 2 contact.normal_force
// = signed, 3 cell.control = berendsen, 4 all of LAMMPS's scene
// (examples/lammps_biaxial.ini: those three, lever arms at the radii, the
// projected spring).
void BM_StepScene(benchmark::State& state) {
  EngineConfig config;
  const int64_t scene = state.range(0);
  if (scene == 1 || scene == 4) {
    config.contact.damping_form = DampingForm::kPerMass;
    config.contact.damping_per_mass = 132.7;
  }
  if (scene == 2 || scene == 4) config.contact.normal_force = NormalForceSign::kSigned;
  if (scene == 3 || scene == 4) config.cell.control = CellDynamics::kBerendsen;
  if (scene == 4) {
    config.contact.lever_arm = LeverArm::kRadius;
    config.contact.tangential_spring = TangentialSpring::kProject;
  }
  config.run.protocol = Protocol::kBiaxial;
  config.grains.from_file = GRAINLOG_SOURCE_DIR "/tests/lammps_reference/berendsen_2500/packing.data";
  config.cell.berendsen_time = 0.373787489589594;  // 1000 dt, as examples/lammps_biaxial.ini
  auto sim = bench::initializedSimulation(loadPacking(config.grains.from_file), config);
  configureBiaxial(*sim, config);
  const long builds = sim->neighbors().buildCount();
  for (auto _ : state) benchmark::DoNotOptimize(sim->step());
  setCounters(state, *sim);
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(sim->neighbors().buildCount() - builds) / static_cast<double>(state.iterations());
}

// The ceiling for two threads on this machine: two independent one-thread
// simulations stepping side by side in one process, sharing nothing but the
// caches and memory the machine gives two cores. particle_steps/s counts
// both; compare it with twice BM_Step's one-thread figure.
// state.range(1) = 1: the copies meet at a barrier after every step, so
// that their passes over memory and their pair passes coincide, as a
// two-thread step's do (a barrier costs 1.5 us of a 400 us step).
void BM_TwoIndependentSteps(benchmark::State& state) {
  constexpr int kStepsPerRound = 10;  // amortises the parallel region's start
  const bool lockstep = state.range(1) != 0;
  std::unique_ptr<Simulation> sims[2] = {benchSimulation(state.range(0), 1), benchSimulation(state.range(0), 1)};
  for (auto& sim : sims) {
    sim->cell().axis[0].control = AxisControl::kStrainRate;
    sim->cell().axis[1].control = AxisControl::kStrainRate;
  }
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    {
      Simulation& sim = *sims[omp_get_thread_num() % 2];
      for (int k = 0; k < kStepsPerRound; ++k) {
        benchmark::DoNotOptimize(sim.step());
        if (lockstep) {
#pragma omp barrier
        }
      }
    }
  }
  state.counters["particle_steps/s"] = benchmark::Counter(
      2.0 * kStepsPerRound * static_cast<double>(sims[0]->grains().size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

// The cores alone: arithmetic that stays in registers, on one thread or on
// two at once. 64 independent multiply-add chains keep a core's
// floating-point pipes full, so two threads that were two hardware threads
// of one core would do the blocks of one; two whole cores do twice them.
// Whatever a two-thread step (or BM_TwoIndependentSteps) lacks beyond this
// figure, it lacks in the memory system the cores share with the host.
double arithmeticBlock(double seed) {
  double chain[64];
  for (int k = 0; k < 64; ++k) chain[k] = seed + k;
  for (int i = 0; i < 250000; ++i)
    for (double& c : chain) c = c * 0.9999999 + 1e-7;
  double sum = 0.0;
  for (double c : chain) sum += c;
  return sum;
}

void BM_ArithmeticOnCores(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    double sums[2] = {0.0, 0.0};
#pragma omp parallel num_threads(threads)
    sums[omp_get_thread_num() % 2] = arithmeticBlock(omp_get_thread_num());
    benchmark::DoNotOptimize(sums);
  }
  state.counters["blocks/s"] = benchmark::Counter(
      static_cast<double>(threads) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// What OpenMP's synchronisation costs on two threads: an empty parallel
// region, and one barrier inside a region (a step on OpenMP would have
// three of each; it has its own team instead, ThreadTeam).
void BM_EmptyParallelRegion(benchmark::State& state) {
  int last = 0;
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    {
#pragma omp master
      last = omp_get_num_threads();
    }
  }
  benchmark::DoNotOptimize(last);
}

void BM_Barrier(benchmark::State& state) {
  constexpr int kBarriers = 1000;
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    for (int k = 0; k < kBarriers; ++k) {
#pragma omp barrier
    }
  }
  state.SetItemsProcessed(state.iterations() * kBarriers);
}

// The same for the engine's own team (ThreadTeam): a job that does nothing,
// and one barrier inside a job.
void BM_TeamEmptyJob(benchmark::State& state) {
  ThreadTeam team(2);
  int last = 0;
  auto part = [&](int member) {
    if (member == 0) ++last;
  };
  for (auto _ : state) team.run(part);
  benchmark::DoNotOptimize(last);
}

void BM_TeamBarrier(benchmark::State& state) {
  constexpr int kBarriers = 1000;
  ThreadTeam team(2);
  auto part = [&](int) {
    for (int k = 0; k < kBarriers; ++k) team.barrier();
  };
  for (auto _ : state) team.run(part);
  state.SetItemsProcessed(state.iterations() * kBarriers);
}

// What one cache line costs to move between the two cores: two threads
// hand a counter back and forth. Time per item is one hand-over (one way).
void BM_CacheLineHandOver(benchmark::State& state) {
  constexpr int kHandOvers = 100000;
  alignas(64) std::atomic<int> baton{0};
  for (auto _ : state) {
    baton.store(0);
#pragma omp parallel num_threads(2)
    {
      const int me = omp_get_thread_num();
      const bool pair = omp_get_num_threads() == 2;  // alone, there is no one to hand to
      for (int k = me; pair && k < kHandOvers; k += 2) {
        while (baton.load(std::memory_order_acquire) != k) {}
        baton.store(k + 1, std::memory_order_release);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kHandOvers);
}

}  // namespace

BENCHMARK(BM_PairForces)->Args({10000, 1})->Args({10000, 2})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairForcesAndScatter)
    ->Args({10000, 1, 0})
    ->Args({10000, 1, 1})
    ->Args({10000, 1, 2})
    ->Args({10000, 2, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KickAndMeasure)->Args({10000, 1})->Args({10000, 2})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Gather)->Args({10000, 1})->Args({10000, 2})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NeighborBuild)->Args({10000, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step)
    ->Args({2500, 1, 0})
    ->Args({2500, 2, 0})
    ->Args({10000, 1, 0})
    ->Args({10000, 2, 0})
    ->Args({10000, 2, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepKernel)->Args({10000, 0})->Args({10000, 1})->Args({10000, 2})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepScene)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TwoIndependentSteps)->Args({10000, 0})->Args({10000, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArithmeticOnCores)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmptyParallelRegion)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TeamEmptyJob)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TeamBarrier)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CacheLineHandOver)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Barrier)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
