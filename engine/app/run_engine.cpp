#include "run_engine.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "grainlog/engine/errors.h"
#include "grainlog/engine/packing.h"
#include "grainlog/engine/packing_generation.h"
#include "grainlog/engine/protocols.h"
#include "grainlog/engine/state_capture.h"
#include "grainlog/log_format/state_file.h"
#include "macro_csv.h"
#include "progress_line.h"

#ifndef GRAINLOG_VERSION
#define GRAINLOG_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace grainlog::app {
namespace {

const std::string kProgramVersion = std::string("grainlog ") + GRAINLOG_VERSION;

// Files a run writes; an output.dir holding any of them is an earlier run.
const char* const kRunFiles[] = {"macro.csv", "run.ini", "result.ini", "prepared.h5", "final.h5"};

class FileObserver : public RunObserver {
 public:
  FileObserver(const std::string& macro_path, bool progress) : macro_(macro_path), progress_(progress) {}
  void onMacroSample(const MacroSample& sample) override { macro_.write(sample); }
  void onProgress(const ProgressState& state) override { progress_.update(state); }
  void endPhase() { progress_.finish(); }

 private:
  MacroCsvWriter macro_;
  ProgressLine progress_;
};

Packing initialPacking(const EngineConfig& config) {
  if (!config.grains.from_file.empty()) return loadPacking(config.grains.from_file);
  Packing p;
  p.grains = Grains(polydisperseRadii(config.grains.count, config.grains.size_ratio,
                                      static_cast<uint64_t>(config.grains.seed)),
                    1.0);
  p.cell = placeRandomGas(p.grains, config.prepare.phi_initial, static_cast<uint64_t>(config.grains.seed));
  return p;
}

// Refuses to touch an earlier run unless --overwrite; then creates the directory.
void prepareOutputDirectory(const std::string& dir, bool overwrite) {
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(invalidValue("output.dir", dir, "exists and is not a directory"));
  if (fs::is_directory(dir)) {
    for (const char* name : kRunFiles)
      if (fs::exists(fs::path(dir) / name) && !overwrite)
        throw InputError(invalidValue("output.dir", dir,
                                      std::string("already holds a run (") + name +
                                          "); pass --overwrite to replace it, or choose another directory"));
  }
  fs::create_directories(dir);
  if (overwrite)
    for (const char* name : kRunFiles) fs::remove(fs::path(dir) / name);
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

void saveState(const fs::path& path, const Simulation& sim, const PhaseReference& ref) {
  log::writeStateFile(path.string(), captureState(sim, ref), kProgramVersion);
}

struct PreparedStats {
  bool present = false;
  double phi = 0, z_star = 0, rattler_fraction = 0;
};

std::string resultIni(const std::string& stop_reason, const Simulation& sim, const PreparedStats& prepared,
                      const MacroSample& last) {
  std::string out = "# outcome of the run (deterministic: same config, same file)\n[result]\n";
  out += "stop_reason = " + stop_reason + "\n";
  out += "final_step = " + std::to_string(sim.stepCount()) + "\n";
  out += "dt = " + formatNumber(sim.dt()) + "\n";
  out += "grains = " + std::to_string(sim.grains().size()) + "\n";
  out += "mean_grain_mass = " + formatNumber(sim.grains().meanMass()) + "\n";
  out += "final_phase = " + last.phase + "\n";
  out += "final_tau = " + formatNumber(last.tau) + "\n";
  out += "final_eps1 = " + formatNumber(last.eps1) + "\n";
  if (prepared.present) {
    out += "prepared_phi = " + formatNumber(prepared.phi) + "\n";
    out += "prepared_z_star = " + formatNumber(prepared.z_star) + "\n";
    out += "prepared_rattler_fraction = " + formatNumber(prepared.rattler_fraction) + "\n";
  }
  return out;
}

void printSummary(const Simulation& sim, int64_t steps, double seconds, const std::string& stop_reason) {
  const double rate = seconds > 0 ? static_cast<double>(steps) * static_cast<double>(sim.grains().size()) / seconds : 0;
  std::printf("grainlog-sim: %lld steps of %zu grains in %.2f s (%.3g particle-steps/s, %d thread%s); stopped by %s\n",
              static_cast<long long>(steps), sim.grains().size(), seconds, rate, sim.settings().threads,
              sim.settings().threads == 1 ? "" : "s", stop_reason.c_str());
  const PhaseProfile& p = sim.profile();
  std::printf("grainlog-sim: time by phase:");
  for (int k = 0; k < static_cast<int>(Phase::kCount); ++k)
    std::printf(" %s %.1f%%", phaseName(static_cast<Phase>(k)),
                p.total() > 0 ? 100.0 * p.seconds(static_cast<Phase>(k)) / p.total() : 0.0);
  std::printf("; neighbour builds %ld\n", sim.neighbors().buildCount());
}

int failRun(const StepStatus& status, const std::string& dir) {
  std::fprintf(stderr, "grainlog-sim: run stopped: %s\ngrainlog-sim: outputs so far are kept in %s\n",
               status.message.c_str(), dir.c_str());
  return kExitRunError;
}

}  // namespace

int runEngine(const CommandLine& cl) {
  const EngineConfig& config = cl.config;
  validate(config);
  Packing packing = initialPacking(config);  // may throw InputError: nothing is written yet
  prepareOutputDirectory(config.output.dir, cl.overwrite);
  const fs::path dir(config.output.dir);
  writeText(dir / "run.ini", "# grainlog-sim configuration in effect (" + kProgramVersion + ")\n" + cl.resolved_ini);

  applyCellInertia(config, packing.grains, packing.cell);
  const SimulationSettings settings = simulationSettings(config, packing.grains);
  Simulation sim(std::move(packing.grains), packing.cell, contactLaw(config, 0.0), settings);
  FileObserver observer((dir / "macro.csv").string(), stderrIsTerminal());
  StepBudget budget{config.run.max_steps};
  const auto start = std::chrono::steady_clock::now();
  const bool prepare = config.run.protocol != Protocol::kBiaxial;
  const bool biaxial = config.run.protocol != Protocol::kPrepare;

  PreparedStats prepared;
  PhaseOutcome outcome;
  PhaseReference ref = phaseReferenceNow(sim, "prepare");
  if (prepare) {
    configurePreparation(sim, config);
    if (StepStatus s = sim.initialize(packing.history); !s.ok()) return failRun(s, config.output.dir);
    outcome = runPreparation(sim, config, ref, budget, observer);
    observer.endPhase();
    if (!outcome.status.ok()) return failRun(outcome.status, config.output.dir);
    if (outcome.stop_reason == "equilibrium") {
      saveState(dir / "prepared.h5", sim, ref);
      prepared = {true, outcome.last.phi, outcome.last.z_star, outcome.last.rattler_fraction};
    }
  }
  if (biaxial && (!prepare || prepared.present)) {
    configureBiaxial(sim, config);
    if (!prepare)
      if (StepStatus s = sim.initialize(packing.history); !s.ok()) return failRun(s, config.output.dir);
    ref = phaseReferenceNow(sim, "biaxial");
    outcome = runBiaxial(sim, config, ref, budget, observer);
    observer.endPhase();
    if (!outcome.status.ok()) return failRun(outcome.status, config.output.dir);
  }
  saveState(dir / "final.h5", sim, ref);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeText(dir / "result.ini", resultIni(outcome.stop_reason, sim, prepared, outcome.last));
  printSummary(sim, sim.stepCount(), seconds, outcome.stop_reason);
  return kExitOk;
}

int convertPacking(const CommandLine& cl) {
  formatForOutput(cl.convert_to);  // refuse an unknown output format before reading
  const Packing packing = loadPacking(cl.convert_from);
  writePacking(cl.convert_to, packing, kProgramVersion);
  std::printf("grainlog-sim: wrote %zu grains to %s\n", packing.grains.size(), cl.convert_to.c_str());
  return kExitOk;
}

}  // namespace grainlog::app
