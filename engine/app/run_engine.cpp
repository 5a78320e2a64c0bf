#include "run_engine.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "grainlog/engine/log_bridge/log_records.h"
#include "grainlog/engine/log_bridge/state_capture.h"
#include "grainlog/engine/packings/packing.h"
#include "grainlog/engine/packings/packing_generation.h"
#include "grainlog/engine/protocols/protocols.h"
#include "grainlog/log_format/state_file.h"
#include "grainlog/log_format/text_file.h"
#include "grainlog/log_format/writer_lock.h"
#include "grainlog/vocabulary/input_error.h"
#include "interruption.h"
#include "program_version.h"
#include "run_recorder.h"

namespace fs = std::filesystem;

namespace grainlog::app {
namespace {

// Files a run writes; an output.dir holding any of them is an earlier run.
const char* const kRunFiles[] = {"macro.csv", "run.ini",   "result.ini",  "prepared.h5",
                                 "final.h5",  "header.h5", "stream.glog", "snapshots"};

Packing initialPacking(const EngineConfig& config) {
  if (!config.grains.from_file.empty()) return loadPacking(config.grains.from_file);
  Packing p;
  p.grains = Grains(
      polydisperseRadii(config.grains.count, config.grains.size_ratio, static_cast<uint64_t>(config.grains.seed)), 1.0);
  p.cell = placeRandomGas(p.grains, config.prepare.phi_initial, static_cast<uint64_t>(config.grains.seed));
  return p;
}

// The run directory's single-writer lock, or InputError naming the
// process that holds it (`what` says how the directory was named).
log::WriterLock lockRunDirectory(const std::string& dir, const std::string& what) {
  long holder = 0;
  std::optional<log::WriterLock> lock = log::WriterLock::acquire(dir, &holder);
  if (!lock)
    throw InputError(what + ": the run there is being written by another process (pid " + std::to_string(holder) +
                     "); wait for it to end, or choose another directory");
  return std::move(*lock);
}

// Creates the directory and takes its lock, then refuses to touch an
// earlier run unless --overwrite (which removes it under the lock).
log::WriterLock prepareOutputDirectory(const std::string& dir, bool overwrite) {
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(invalidValue("output.dir", dir, "exists and is not a directory"));
  fs::create_directories(dir);
  log::WriterLock lock = lockRunDirectory(dir, "output.dir = " + dir);
  for (const char* name : kRunFiles)
    if (fs::exists(fs::path(dir) / name) && !overwrite)
      throw InputError(invalidValue("output.dir", dir,
                                    std::string("already holds a run (") + name +
                                        "); pass --overwrite to replace it, or choose another directory"));
  if (overwrite)
    for (const char* name : kRunFiles) fs::remove_all(fs::path(dir) / name);
  return lock;
}

void writeText(const fs::path& path, const std::string& text) {
  log::writeTextFile(path.string(), text);
}

void saveState(const fs::path& path, const Simulation& sim, const PhaseReference& ref) {
  log::writeStateFile(path.string(), captureState(sim, ref), kProgramVersion);
}

struct PreparedStats {
  bool present = false;
  double phi = 0, z_star = 0, rattler_fraction = 0;
};

// The prepared packing's measures, of a simulation standing where its
// preparation ended (with the preparation's frictionless law, which
// decides the rattlers): what that run's result.ini gives.
PreparedStats preparedStatsNow(const Simulation& sim, const PhaseReference& ref) {
  const MacroRow s = measureMacro(sim, ref, nullptr);
  return {true, s.phi, s.z_star, s.rattler_fraction};
}

PhaseReference referenceOf(const log::StateRecord& state, RunPhase phase) {
  return {phase, state.reference_h_y0, state.reference_area0, kSigma3, state.phase_start_step};
}

// The state the preparation of the run in grains.from_run ended in: its
// prepared.h5, of the grains its log lists.
log::StateRecord preparedStateOf(const EngineConfig& config) {
  const std::string& dir = config.grains.from_run;
  std::error_code ec;
  if (fs::equivalent(dir, config.output.dir, ec))
    throw InputError(invalidValue("grains.from_run", dir, "is output.dir: the run would replace the log it continues"));
  const fs::path file = fs::path(dir) / "prepared.h5";
  if (!fs::exists(file))
    throw InputError("grains.from_run = " + dir +
                     ": no prepared.h5 there (the run's preparation has not reached equilibrium yet)");
  log::StateRecord state = log::readStateFile(file.string());
  const log::RunHeader header = log::readRunHeader((fs::path(dir) / "header.h5").string());
  if (state.phase != nameOf(kPhaseWords, RunPhase::kPrepare))
    throw log::FormatError(file.string() + ": a state of phase " + state.phase + ", not the preparation's end");
  if (state.radius != header.radius || state.mass != header.mass)
    throw log::FormatError(file.string() + ": its grains are not those of " + dir + "/header.h5");
  return state;
}

// A simulation continuing exactly from the end of a preparation, with its
// frictionless law (the biaxial test sets its own).
RestoredSimulation simulationFromPrepared(const log::StateRecord& state, const EngineConfig& config) {
  const SimulationSettings settings = simulationSettings(config, packingFromState(state).grains);
  return restoreSimulation(state, contactLaw(config, 0.0), settings);
}

std::string resultIni(StopReason stop_reason, const Simulation& sim, const PreparedStats& prepared,
                      const MacroRow& last) {
  std::string out = "# outcome of the run (deterministic: same config, same file)\n[result]\n";
  out += "stop_reason = " + std::string(nameOf(kStopReasonWords, stop_reason)) + "\n";
  out += "final_step = " + std::to_string(sim.stepCount()) + "\n";
  out += "dt = " + formatNumber(sim.dt()) + "\n";
  out += "grains = " + std::to_string(sim.grains().size()) + "\n";
  out += "mean_grain_mass = " + formatNumber(sim.grains().meanMass()) + "\n";
  out += "final_phase = " + std::string(nameOf(kPhaseWords, last.phase)) + "\n";
  out += "final_tau = " + formatNumber(last.tau) + "\n";
  out += "final_eps1 = " + formatNumber(last.eps1) + "\n";
  if (prepared.present) {
    out += "prepared_phi = " + formatNumber(prepared.phi) + "\n";
    out += "prepared_z_star = " + formatNumber(prepared.z_star) + "\n";
    out += "prepared_rattler_fraction = " + formatNumber(prepared.rattler_fraction) + "\n";
  }
  return out;
}

// What the run log cost: the steps' own time on it, and the snapshot
// thread's time beside them, wall and CPU (wall is CPU plus its waits for
// fsync and, beside other runs, for a core).
struct LogCost {
  double on_steps = 0.0, snapshot_wall = 0.0, snapshot_cpu = 0.0;
};

void printSummary(const Simulation& sim, int64_t steps, double seconds, StopReason stop_reason, const LogCost& log) {
  const double rate = seconds > 0 ? static_cast<double>(steps) * static_cast<double>(sim.grains().size()) / seconds : 0;
  std::printf("grainlog-sim: %lld steps of %zu grains in %.2f s (%.3g particle-steps/s, %d thread%s); stopped by %s\n",
              static_cast<long long>(steps), sim.grains().size(), seconds, rate, sim.settings().threads,
              sim.settings().threads == 1 ? "" : "s", nameOf(kStopReasonWords, stop_reason));
  const PhaseProfile& p = sim.profile();
  std::printf("grainlog-sim: time by phase:");
  for (int k = 0; k < static_cast<int>(Phase::kCount); ++k)
    std::printf(" %s %.1f%%", phaseName(static_cast<Phase>(k)),
                p.total() > 0 ? 100.0 * p.seconds(static_cast<Phase>(k)) / p.total() : 0.0);
  std::printf("; neighbour builds %ld; the phases are %.1f%% of the run\n", sim.neighbors().buildCount(),
              seconds > 0 ? 100.0 * p.total() / seconds : 0.0);
  if (sim.settings().threads > 1) {
    std::printf("grainlog-sim: the threads' shares of the pair pass at the end (they follow each thread's speed):");
    const WorkSplit& shares = sim.runtime().pairs().split();
    for (int t = 0; t < shares.parts(); ++t) std::printf(" %.0f%%", 100.0 * shares.share(t));
    std::printf("\n");
  }
  auto percent = [&](double part) { return seconds > 0 ? 100.0 * part / seconds : 0.0; };
  std::printf(
      "grainlog-sim: the run log cost the steps %.2f s (%.1f%% of the run); its snapshot thread wrote "
      "for %.2f s beside them (%.1f%%), %.2f s of it on a CPU (%.1f%%)\n",
      log.on_steps, percent(log.on_steps), log.snapshot_wall, percent(log.snapshot_wall), log.snapshot_cpu,
      percent(log.snapshot_cpu));
}

// What a run needs of the machine: its peak resident memory and the disk
// its folder holds at the end (before a campaign drops the snapshots).
void printFootprint(const fs::path& dir) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // ru_maxrss: kilobytes on Linux
  uintmax_t bytes = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) bytes += it->file_size(ec);
  std::printf("grainlog-sim: peak memory %.0f MB; the run's folder holds %ju bytes\n",
              static_cast<double>(usage.ru_maxrss) / 1024.0, bytes);
}

int failRun(const StepStatus& status, const std::string& dir) {
  std::fprintf(stderr, "grainlog-sim: run stopped: %s\ngrainlog-sim: outputs so far are kept in %s\n",
               status.message.c_str(), dir.c_str());
  return kExitRunError;
}

}  // namespace

namespace {

// Where the phases pick up: at the start of the run, or inside a phase from
// a snapshot.
struct PhaseEntry {
  bool resumed = false;          // the simulation is restored; no initialize()
  bool in_biaxial = false;       // resumed inside the biaxial test
  bool prepared_before = false;  // restored where another run's preparation ended (grains.from_run)
  PhaseReference reference;      // of the resumed phase
  MacroRow last_sample;       // the resumed phase's last logged sample
  ContactHistory history;        // for initialize() of a new run
  PeriodicCell restored_cell;    // loading state of the resumed phase
  PreparedStats prepared;
};

void continueLoading(Simulation& sim, const PhaseEntry& entry) {
  if (!entry.resumed) return;
  sim.cell().axis = entry.restored_cell.axis;
  sim.cell().max_strain_rate = entry.restored_cell.max_strain_rate;
}

// Runs what is left of the protocol, then writes final.h5 and result.ini.
int runPhases(const EngineConfig& config, Simulation& sim, RunRecorder& recorder, const PhaseEntry& entry) {
  const fs::path dir(config.output.dir);
  StepBudget budget{config.run.max_steps - sim.stepCount()};
  const auto start = std::chrono::steady_clock::now();
  const int64_t start_step = sim.stepCount();
  const bool prepare = config.run.protocol != Protocol::kBiaxial && !entry.in_biaxial;
  const bool biaxial = config.run.protocol != Protocol::kPrepare;

  PreparedStats prepared = entry.prepared;
  PhaseOutcome outcome;
  PhaseReference ref = entry.resumed ? entry.reference : phaseReferenceNow(sim, RunPhase::kPrepare);
  bool resuming = entry.resumed;
  if (prepare) {
    configurePreparation(sim, config);
    continueLoading(sim, entry);
    if (!resuming)
      if (StepStatus s = sim.initialize(entry.history); !s.ok()) return failRun(s, config.output.dir);
    outcome = runPreparation(sim, config, ref, budget, recorder, resuming ? &entry.last_sample : nullptr);
    resuming = false;
    recorder.endPhase();
    if (!outcome.status.ok()) return failRun(outcome.status, config.output.dir);
    if (outcome.stop_reason == StopReason::kEquilibrium) {
      recorder.drainSnapshots();  // the preparation's snapshots are on disk before its packing
      saveState(dir / "prepared.h5", sim, ref);
      prepared = {true, outcome.last.phi, outcome.last.z_star, outcome.last.rattler_fraction};
    }
  }
  if (biaxial && (!prepare || prepared.present)) {
    configureBiaxial(sim, config);
    if (resuming) {
      continueLoading(sim, entry);
    } else {
      if (!prepare && !entry.prepared_before)
        if (StepStatus s = sim.initialize(entry.history); !s.ok()) return failRun(s, config.output.dir);
      ref = phaseReferenceNow(sim, RunPhase::kBiaxial);
    }
    outcome = runBiaxial(sim, config, ref, budget, recorder, resuming ? &entry.last_sample : nullptr);
    recorder.endPhase();
    if (!outcome.status.ok()) return failRun(outcome.status, config.output.dir);
  }
  recorder.finish(sim.stepCount());
  recorder.drainSnapshots();
  saveState(dir / "final.h5", sim, ref);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeText(dir / "result.ini", resultIni(outcome.stop_reason, sim, prepared, outcome.last));
  printSummary(sim, sim.stepCount() - start_step, seconds, outcome.stop_reason,
               LogCost{recorder.secondsWritingLog(), recorder.secondsWritingSnapshots(),
                       recorder.cpuSecondsWritingSnapshots()});
  printFootprint(dir);
  return kExitOk;
}

// The state the run starts from, as its run id hashes it (log::stateDigest):
// the grains and the cell, and the contacts' springs, those of `history`
// where the packing brings them before the first neighbour build.
std::string initialStateDigest(const Simulation& sim, const ContactHistory& history) {
  log::StateRecord state = captureState(sim, phaseReferenceNow(sim, RunPhase::kPrepare));
  if (!history.key.empty()) {
    state.contact_key = history.key;
    state.contact_ft = history.ft;
    state.contact_flags = history.flags;
  }
  return log::stateDigest(state);
}

log::RunHeader runHeader(const EngineConfig& config, const std::string& resolved_ini, const Simulation& sim,
                         const ContactHistory& history) {
  log::RunHeader h;
  h.initial_state = initialStateDigest(sim, history);
  h.config_ini = resolved_ini;
  h.config_reference = helpText();
  h.program_version = kProgramVersion;
  h.seed = config.grains.seed;
  h.dt = sim.dt();
  h.mu = config.contact.mu;
  h.event_force_bits = config.output.event_force_bits;
  const GrainProperties& g = sim.grains().props;
  h.radius.resize(g.id.size());
  h.mass.resize(g.id.size());
  for (size_t k = 0; k < g.id.size(); ++k) {
    h.radius[g.id[k]] = g.radius[k];
    h.mass[g.id[k]] = g.mass[k];
  }
  return h;
}

SnapshotCadence snapshotCadence(const EngineConfig& config, size_t grain_count) {
  return {snapshotEverySteps(config, grain_count), snapshotEveryEps1(config),
          config.output.snapshot_max_inertial_number,
          config.output.strain_snapshot_precision == SnapshotPrecision::kFloat64};
}

// Rows an uninterrupted run would not have: the closing sample that a run
// stopped by run.max_steps adds off the macro cadence, at the step of the
// snapshot it is resumed from.
std::function<bool(const MacroRow&)> closingRowAt(const log::StateRecord& snapshot, int64_t macro_every) {
  return [=](const MacroRow& row) {
    return row.step == snapshot.step && isPhase(snapshot.phase, row.phase) && row.step % macro_every != 0 &&
           row.step != snapshot.phase_start_step;
  };
}

// Allowed, but not the paper's disorder: equal disks order.
void warnOfMonodisperseDisks(const EngineConfig& config) {
  if (config.grains.from_file.empty() && config.grains.size_ratio < 1.2)
    std::fprintf(stderr,
                 "grainlog-sim: note: grains.size_ratio = %g: disks this close in size crystallise into hexagonal "
                 "order; the paper's disordered packings use 3\n",
                 config.grains.size_ratio);
}

// A packing read from a file: the cell's dynamics checked with its own masses
// (validate() checks a generated packing's).
void checkCellAgainstPacking(const EngineConfig& config, const Grains& grains) {
  checkCellInertia(config, grains.meanMass() / grains.minMass());
  checkBerendsenRelaxation(config, grains.minMass());
}

// Keys given that this run has no use for (a packing file's run given a
// seed or a preparation's keys): ignored, kept out of the run id, said.
void noteIgnoredKeys(const CommandLine& cl) {
  if (cl.ignored_keys.empty()) return;
  std::string keys;
  for (const std::string& key : cl.ignored_keys) keys += (keys.empty() ? "" : ", ") + key;
  std::fprintf(stderr, "grainlog-sim: note: this run does not read %s (ignored, not in its run id)\n", keys.c_str());
}

// Allowed (the results are the same), but the step's threads meet several
// times per step, and a thread without a core holds the others up.
void warnOfMoreThreadsThanCores(const EngineConfig& config) {
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores > 0 && config.run.threads > static_cast<int>(cores))
    std::fprintf(stderr,
                 "grainlog-sim: note: run.threads = %d is more than the %u cores here; the same results, more "
                 "slowly than on %u threads\n",
                 config.run.threads, cores, cores);
}

}  // namespace

// A run continuing another run's preparation (grains.from_run): the
// biaxial test from that run's prepared.h5, whose state the new run's
// folder keeps as its own prepared.h5, so that the run stands alone.
int continuePreparedRun(const CommandLine& cl) {
  const EngineConfig& config = cl.config;
  const log::StateRecord prepared = preparedStateOf(config);  // nothing is written yet
  const log::WriterLock lock = prepareOutputDirectory(config.output.dir, cl.overwrite);
  announceResumeOnInterrupt(config.output.dir);
  const fs::path dir(config.output.dir);
  writeText(dir / "run.ini", "# grainlog-sim configuration in effect (" + kProgramVersion + ")\n" + cl.resolved_ini);
  log::writeStateFile((dir / "prepared.h5").string(), prepared, kProgramVersion);

  auto [sim, status] = simulationFromPrepared(prepared, config);
  if (!status.ok()) return failRun(status, config.output.dir);
  RunRecorder recorder(
      std::make_unique<log::RunLogWriter>(dir.string(), runHeader(config, cl.resolved_ini, sim, ContactHistory{})),
      (dir / "macro.csv").string(), stderrIsTerminal(), snapshotCadence(config, sim.grains().size()), 0.0);
  PhaseEntry entry;
  entry.prepared_before = true;
  entry.prepared = preparedStatsNow(sim, referenceOf(prepared, RunPhase::kPrepare));
  return runPhases(config, sim, recorder, entry);
}

int runEngine(const CommandLine& cl) {
  if (!cl.resume_dir.empty()) return resumeEngine(cl);
  const EngineConfig& config = cl.config;
  validate(config);
  warnOfMoreThreadsThanCores(config);
  noteIgnoredKeys(cl);
  if (!config.grains.from_run.empty()) return continuePreparedRun(cl);
  warnOfMonodisperseDisks(config);
  Packing packing = initialPacking(config);  // may throw InputError: nothing is written yet
  if (!config.grains.from_file.empty()) checkCellAgainstPacking(config, packing.grains);
  const log::WriterLock lock = prepareOutputDirectory(config.output.dir, cl.overwrite);
  announceResumeOnInterrupt(config.output.dir);
  const fs::path dir(config.output.dir);
  writeText(dir / "run.ini", "# grainlog-sim configuration in effect (" + kProgramVersion + ")\n" + cl.resolved_ini);

  applyCellInertia(config, packing.grains, packing.cell);
  const SimulationSettings settings = simulationSettings(config, packing.grains);
  Simulation sim(std::move(packing.grains), packing.cell, contactLaw(config, 0.0), settings);
  RunRecorder recorder(
      std::make_unique<log::RunLogWriter>(dir.string(), runHeader(config, cl.resolved_ini, sim, packing.history)),
      (dir / "macro.csv").string(), stderrIsTerminal(), snapshotCadence(config, sim.grains().size()), 0.0);
  PhaseEntry entry;
  entry.history = std::move(packing.history);
  return runPhases(config, sim, recorder, entry);
}

int checkRun(const CommandLine& cl) {
  validate(cl.config);
  noteIgnoredKeys(cl);
  if (!cl.config.grains.from_run.empty()) preparedStateOf(cl.config);
  if (!cl.config.grains.from_file.empty()) {
    const Packing packing = loadPacking(cl.config.grains.from_file);
    checkCellAgainstPacking(cl.config, packing.grains);
  }
  std::printf("grainlog-sim: the config is valid\n");
  return kExitOk;
}

int resumeEngine(const CommandLine& cl) {
  const EngineConfig& config = cl.config;
  validate(config);
  warnOfMoreThreadsThanCores(config);
  const std::string& dir = config.output.dir;
  if (!fs::is_directory(dir)) throw InputError("--resume " + dir + ": no such directory");
  const log::WriterLock lock = lockRunDirectory(dir, "--resume " + dir);
  // Killed between writing header.h5 and stream.glog: nothing to resume.
  if (fs::exists(fs::path(dir) / "header.h5") && !fs::exists(fs::path(dir) / "stream.glog"))
    throw InputError("--resume " + dir +
                     ": the log has no stream yet (the run was stopped while starting); start "
                     "the run again with --overwrite");
  const log::RunLogReader reader(dir);
  announceResumeOnInterrupt(dir);
  std::vector<MacroRow> series;
  const log::StreamEnd end = reader.scan([&](const log::BlockInfo&, const log::IntervalRecord& block) {
    series.insert(series.end(), block.macro.begin(), block.macro.end());
  });
  // Resuming cuts the stream after a snapshot: past damage that would
  // silently drop good records, so the user decides.
  if (end.kind == log::StreamEnd::kCorrupt || end.kind == log::StreamEnd::kNewerVersion)
    throw log::FormatError(end.message + "; not resuming (it would discard the log from there on)");

  // The header, the stream and the snapshots must be one run's: the
  // stream's blocks carry the header's run id (scan() above stops at a
  // block that does not), and so does every snapshot (readSnapshot checks
  // the grains of the one it reads as well), so that no snapshot of
  // another run stays in the log for an analysis to read.
  reader.checkSnapshotRunIds();
  // The latest exact snapshot whose records reached the stream (a killed
  // run may have written a snapshot whose block it never wrote; float32
  // strain snapshots cannot restart a run bit for bit).
  log::StateRecord snapshot;
  log::ResumePoint point;
  std::function<bool(const MacroRow&)> drop;
  for (auto s = reader.snapshots().rbegin(); s != reader.snapshots().rend() && !point.covered; ++s) {
    if (!log::isExactStateFile(s->path)) continue;
    snapshot = reader.readSnapshot(*s);
    drop = closingRowAt(snapshot, config.output.macro_every);
    point = log::resumePoint(reader.streamPath(), snapshot.step, drop);
  }
  if (!point.covered)
    throw InputError("--resume " + dir +
                     ": the log has no snapshot to resume from yet; start the run again with "
                     "--overwrite");
  const RunPhase phase = log::phaseNamed(snapshot.phase, dir + ": snapshot at step " + std::to_string(snapshot.step));
  if (snapshot.step >= config.run.max_steps)
    throw InputError(invalidValue("run.max_steps", std::to_string(config.run.max_steps),
                                  "the log's last snapshot is at step " + std::to_string(snapshot.step) +
                                      "; give a larger run.max_steps to continue"));

  PhaseEntry entry;
  entry.resumed = true;
  entry.in_biaxial = phase == RunPhase::kBiaxial;
  entry.reference = referenceOf(snapshot, phase);
  std::vector<MacroRow> kept;
  for (const MacroRow& row : series)
    if (row.step <= snapshot.step && !drop(row)) kept.push_back(row);
  for (const MacroRow& row : kept) {
    if (row.phase == phase) entry.last_sample = row;
    if (row.phase == RunPhase::kPrepare && entry.in_biaxial)
      entry.prepared = {true, row.phi, row.z_star, row.rattler_fraction};
  }
  if (kept.empty() || entry.last_sample.phase != phase)
    throw log::FormatError(dir + ": the log holds no macro sample of the snapshot's phase before step " +
                           std::to_string(snapshot.step));

  if (!entry.prepared.present && !config.grains.from_run.empty()) {
    // Its log starts with the biaxial test: the packing's measures come
    // from the prepared.h5 it keeps.
    const log::StateRecord prepared = log::readStateFile((fs::path(dir) / "prepared.h5").string());
    const auto [at_preparation, status] = simulationFromPrepared(prepared, config);
    if (!status.ok()) return failRun(status, dir);
    entry.prepared = preparedStatsNow(at_preparation, referenceOf(prepared, RunPhase::kPrepare));
  }
  const SimulationSettings settings = simulationSettings(config, packingFromState(snapshot).grains);
  auto [sim, status] =
      restoreSimulation(snapshot, contactLaw(config, entry.in_biaxial ? config.contact.mu : 0.0), settings);
  if (!status.ok()) return failRun(status, dir);
  entry.restored_cell = sim.cell();

  RunRecorder recorder(std::make_unique<log::RunLogWriter>(dir, point), (fs::path(dir) / "macro.csv").string(),
                       stderrIsTerminal(), snapshotCadence(config, sim.grains().size()), snapshot.next_snapshot_eps1);
  for (const MacroRow& row : kept) recorder.replayMacroRow(row);
  return runPhases(config, sim, recorder, entry);
}

int convertPacking(const CommandLine& cl) {
  formatForOutput(cl.convert_to);  // refuse an unknown output format before reading
  const Packing packing = loadPacking(cl.convert_from);
  writePacking(cl.convert_to, packing, kProgramVersion);
  std::printf("grainlog-sim: wrote %zu grains to %s\n", packing.grains.size(), cl.convert_to.c_str());
  return kExitOk;
}

}  // namespace grainlog::app
