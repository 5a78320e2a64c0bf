#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/hdf5_lock.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/state_file.h"
#include "grainlog/vocabulary/units.h"
#include "hdf5_io.h"
#include "snapshot_worker.h"

namespace fs = std::filesystem;

namespace grainlog::log {
namespace {

constexpr const char* kHeaderFormat = "grainlog-run-log";

std::string streamPathOf(const std::string& dir) {
  return dir + "/stream.glog";
}
std::string headerPathOf(const std::string& dir) {
  return dir + "/header.h5";
}

// The step of a snapshot's file name: step_NNNNNNNNNNNN.h5 exactly;
// temporaries (.tmp-PID) are not snapshots yet.
bool snapshotStepOf(const std::string& name, int64_t& step) {
  long long parsed = 0;
  char tail = 0;
  if (name.size() != 20 || std::sscanf(name.c_str(), "step_%12lld.h%c", &parsed, &tail) != 2 || tail != '5' ||
      name.compare(name.size() - 3, 3, ".h5") != 0)
    return false;
  step = parsed;
  return true;
}

}  // namespace

std::string snapshotPath(const std::string& dir, int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "/snapshots/step_%012lld.h5", static_cast<long long>(step));
  return dir + name;
}

std::string hexTag(uint64_t tag, int stream_major) {
  char text[17];
  std::snprintf(text, sizeof text, stream_major >= 2 ? "%016llx" : "%08llx", static_cast<unsigned long long>(tag));
  return text;
}

RunIdInputs runIdInputsOf(const RunHeader& header) {
  return {header.run_id_definition, header.config_ini, header.initial_state, header.radius, header.mass};
}

bool isRunLog(const std::string& dir) {
  return fs::exists(headerPathOf(dir));
}

void writeRunHeader(const std::string& path, const RunHeader& h) {
  const auto hdf5 = lockHdf5();
  h5::writeFileAtomically(path, [&](hid_t root) {
    h5::writeStringAttribute(root, "format", kHeaderFormat);
    h5::writeAttribute(root, "format_version", std::array<int32_t, 2>{kLogFormatMajor, kLogFormatMinor});
    h5::writeAttribute(root, "stream_format_version", h.stream_format_version);
    h5::writeAttribute(root, "state_format_version", std::array<int32_t, 2>{kStateFormatMajor, kStateFormatMinor});
    h5::writeStringAttribute(root, "program_version", h.program_version);
    if (!h.run_id.empty()) {
      h5::writeStringAttribute(root, "run_id", h.run_id);
      h5::writeAttribute(root, "run_id_definition", h.run_id_definition);
      h5::writeStringAttribute(root, "initial_state", h.initial_state);
    }
    h5::writeStringAttribute(root, "units", unitsDescription(h.radius, h.mass));
    h5::writeStringAttribute(root, "config", h.config_ini);
    h5::writeStringAttribute(root, "config_reference", h.config_reference);
    h5::writeAttribute(root, "seed", h.seed);
    h5::writeAttribute(root, "dt", h.dt);
    h5::writeAttribute(root, "mu", h.mu);
    h5::writeAttribute(root, "event_force_mantissa_bits", static_cast<int32_t>(h.event_force_bits));
    h5::Handle grains = h5::createGroup(root, "grains");
    h5::writeArray(grains.id(), "radius", h.radius);
    h5::writeArray(grains.id(), "mass", h.mass);
  });
}

RunHeader readRunHeader(const std::string& path) {
  const auto hdf5 = lockHdf5();
  const h5::OurFormat kind{kHeaderFormat, "a grainlog run-log header",
                           "missing or not an HDF5 file (is this a run log?)", "run-log format", kLogFormatMajor};
  RunHeader h;
  h5::Handle file = h5::openOurFile(path, kind, &h.format_version);
  const hid_t root = file.id();
  h.program_version = h5::readStringAttribute(root, "program_version", path);
  h.config_ini = h5::readStringAttribute(root, "config", path);
  if (h5::hasAttribute(root, "run_id")) {  // run log 1.1
    h.run_id = h5::readStringAttribute(root, "run_id", path);
    try {
      streamTagOf(h.run_id, kStreamFormatMajor);
    } catch (const FormatError& e) {
      throw FormatError(path + ": " + e.what());
    }
    h.run_id_definition = 1;
    if (h5::hasAttribute(root, "run_id_definition")) {  // run log 1.2
      h.run_id_definition = h5::readAttribute<int32_t>(root, "run_id_definition", path);
      h.initial_state = h5::readStringAttribute(root, "initial_state", path);
    }
    if (h.run_id_definition < 1 || h.run_id_definition > kRunIdDefinition)
      throw FormatError(path + ": run id definition " + std::to_string(h.run_id_definition) +
                        " is not one this reader knows (1 to " + std::to_string(kRunIdDefinition) + ")");
  }
  h.stream_format_version = {1, 0};
  if (h5::hasAttribute(root, "stream_format_version"))
    h5::readAttribute(root, "stream_format_version", path, h.stream_format_version);
  if (h.stream_format_version[0] < 1 || h.stream_format_version[0] > kStreamFormatMajor)
    throw FormatError(path + ": stream format " + std::to_string(h.stream_format_version[0]) +
                      ".x is not one this build reads (1.x to " + std::to_string(kStreamFormatMajor) + ".x)");
  if (h5::hasAttribute(root, "config_reference"))  // added in 1.0's development; optional
    h.config_reference = h5::readStringAttribute(root, "config_reference", path);
  h.seed = h5::readAttribute<int64_t>(root, "seed", path);
  h.dt = h5::readAttribute<double>(root, "dt", path);
  h.mu = h5::readAttribute<double>(root, "mu", path);
  h.event_force_bits = h5::readAttribute<int32_t>(root, "event_force_mantissa_bits", path);
  h5::Handle grains = h5::openGroup(root, "grains", path);
  h.radius = h5::readArray<double>(grains.id(), "radius", path, -1);
  h.mass = h5::readArray<double>(grains.id(), "mass", path, static_cast<long>(h.radius.size()));
  return h;
}

ResumePoint resumePoint(const std::string& stream_path, int64_t step,
                        const std::function<bool(const MacroRow&)>& drop_row) {
  ResumePoint point;
  point.step = step;
  point.covered = step < 0;
  if (!fs::exists(stream_path)) return point;
  BlockReader reader(stream_path);
  BlockInfo info;
  std::vector<uint8_t> payload;
  while (reader.next(info, payload)) {
    const IntervalRecord block = decodeInterval(payload, info.first_step, info.last_step, stream_path);
    const bool drops = drop_row && std::any_of(block.macro.begin(), block.macro.end(), drop_row);
    if (info.last_step < step || (info.last_step == step && !drops)) {
      point.keep_bytes = info.end();
      point.block_start_step = info.last_step + 1;
      point.covered = info.last_step == step;
      if (point.covered) break;
      continue;
    }
    // The block runs past the snapshot (or ends there with a closing row):
    // it is cut, and what it held up to the snapshot is pending again.
    point.block_start_step = info.first_step;
    for (const SlipEvent& e : block.events)
      if (e.step <= step) point.pending_events.push_back(e);
    for (const MacroRow& m : block.macro)
      if (m.step <= step && !(drop_row && drop_row(m))) point.pending_macro.push_back(m);
    point.covered = true;
    break;
  }
  return point;
}

RunLogWriter::RunLogWriter(const std::string& dir, const RunHeader& header)
    : dir_(dir),
      run_id_(runIdOf(runIdInputsOf(header))),
      mu_(header.mu),
      event_force_bits_(header.event_force_bits) {
  if (isRunLog(dir)) throw FormatError(dir + ": already holds a run log");
  fs::create_directories(dir + "/snapshots");
  RunHeader stamped = header;
  stamped.run_id = run_id_;
  stamped.stream_format_version = {kStreamFormatMajor, kStreamFormatMinor};
  writeRunHeader(headerPathOf(dir), stamped);
  stream_ = std::make_unique<BlockWriter>(streamPathOf(dir), streamTagOf(run_id_, kStreamFormatMajor),
                                          kStreamFormatMajor, 0);
  snapshots_ = std::make_unique<SnapshotWorker>([this] { stream_->sync(); });
}

RunLogWriter::~RunLogWriter() = default;  // the worker joins after writing its queue

RunLogWriter::RunLogWriter(const std::string& dir, const ResumePoint& from) : dir_(dir) {
  if (!from.covered) throw FormatError(dir + ": the stream does not reach step " + std::to_string(from.step));
  const RunHeader header = readRunHeader(headerPathOf(dir));
  run_id_ = header.run_id;
  mu_ = header.mu;
  event_force_bits_ = header.event_force_bits;
  // Snapshot temporaries of the killed writer are not snapshots.
  // Snapshots past the resume point (float32 strain snapshots, or one whose
  // block was lost) go too: the resumed run writes them again, the same
  // bytes, and a log never holds snapshots its stream does not reach.
  for (const auto& entry : fs::directory_iterator(dir + "/snapshots")) {
    const std::string name = entry.path().filename().string();
    int64_t step = 0;
    if (name.find(".tmp") != std::string::npos || (snapshotStepOf(name, step) && step > from.step))
      fs::remove(entry.path());
  }
  // A log goes on in its own stream format.
  const int stream_major = header.stream_format_version[0];
  stream_ = std::make_unique<BlockWriter>(streamPathOf(dir), streamTagOf(run_id_, stream_major), stream_major,
                                          static_cast<int64_t>(from.keep_bytes));
  snapshots_ = std::make_unique<SnapshotWorker>([this] { stream_->sync(); });
  block_start_step_ = from.block_start_step;
  pending_events_ = from.pending_events;
  pending_macro_ = from.pending_macro;
}

void RunLogWriter::addSlipEvents(const std::vector<SlipEvent>& events) {
  pending_events_.insert(pending_events_.end(), events.begin(), events.end());
}

void RunLogWriter::addMacro(const MacroRow& row) {
  pending_macro_.push_back(row);
}

void RunLogWriter::flush(int64_t through_step) {
  if (!pending_events_.empty() || !pending_macro_.empty()) {
    // A block may hold only the phase-start sample of a step it already
    // covered; its step range still starts after the previous block's.
    const int64_t first = std::min(block_start_step_, through_step);
    // Its sections are compressed apart (records.h): the block is not again.
    stream_->append(RecordType::kInterval, first, through_step,
                    encodeInterval(pending_events_, first, mu_, event_force_bits_, pending_macro_), false);
    events_written_ += pending_events_.size();
    pending_events_.clear();
    pending_macro_.clear();
  }
  block_start_step_ = through_step + 1;
}

void RunLogWriter::writeSnapshot(StateRecord state, const std::string& program_version, bool flush_first) {
  if (flush_first) flush(state.step);
  const std::string path = snapshotPath(dir_, state.step);
  state.run_id = run_id_;
  snapshots_->submit(std::move(state), path, program_version);
}

void RunLogWriter::drainSnapshots() {
  snapshots_->drain();
}

double RunLogWriter::snapshotSeconds() const {
  return snapshots_->busySeconds();
}

double RunLogWriter::snapshotCpuSeconds() const {
  return snapshots_->cpuSeconds();
}

namespace {

// final_step of a run's result.ini (written by grainlog-sim when the run
// ends), or none when there is no such file.
std::optional<int64_t> finalStepOf(const fs::path& result_ini) {
  std::ifstream in(result_ini);
  if (!in) return std::nullopt;
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key != "final_step") continue;
    try {
      size_t used = 0;
      const std::string value = line.substr(eq + 1);
      const long long step = std::stoll(value, &used);
      if (value.find_first_not_of(" \t\r", used) == std::string::npos && step >= 0) return step;
    } catch (const std::exception&) {}
    throw FormatError(result_ini.string() + ": final_step is not a step count: '" + line + "'");
  }
  throw FormatError(result_ini.string() + ": no final_step (a result.ini that grainlog-sim did not write?)");
}

}  // namespace

RunLogReader::RunLogReader(const std::string& dir) : dir_(dir) {
  header_ = readRunHeader(headerPathOf(dir));
  // The id names the config and grains beside it: recomputed, it catches a
  // header edited by hand (a setting changed, the id kept) or cut short.
  if (!header_.run_id.empty() && !runIdNames(header_.run_id, runIdInputsOf(header_)))
    throw FormatError(headerPathOf(dir) + ": its run id " + header_.run_id +
                      " is not the id of the config and grains it holds (" + runIdOf(runIdInputsOf(header_)) +
                      "): the header was edited or is damaged");
  const fs::path snapshots = fs::path(dir) / "snapshots";
  if (fs::is_directory(snapshots)) {
    for (const auto& entry : fs::directory_iterator(snapshots)) {
      int64_t step = 0;
      if (snapshotStepOf(entry.path().filename().string(), step)) snapshots_.push_back({step, entry.path().string()});
    }
  }
  std::sort(snapshots_.begin(), snapshots_.end(),
            [](const SnapshotEntry& a, const SnapshotEntry& b) { return a.step < b.step; });
  final_step_ = finalStepOf(fs::path(dir) / "result.ini");
}

std::optional<std::string> RunLogReader::damage(const StreamEnd& end, int64_t last_step) const {
  if (end.stopped) return std::nullopt;  // a range read that ended where it was asked to
  if (end.kind == StreamEnd::kCorrupt || end.kind == StreamEnd::kNewerVersion)
    return end.message.empty() ? streamPath() + ": damaged at byte " + std::to_string(end.offset) : end.message;
  if (final_step_ && last_step < *final_step_)
    return streamPath() + ": the stream stops at byte " + std::to_string(end.offset) +
           (last_step < 0 ? " before its first block" : ", after step " + std::to_string(last_step)) +
           ", short of the finished run's final step " + std::to_string(*final_step_) +
           (end.kind == StreamEnd::kTruncated ? " (cut inside a block)" : " (cut at a block boundary)") +
           "; the log is damaged";
  return std::nullopt;
}

namespace {

std::string runNamed(const std::string& id) {
  return id.empty() ? "(none)" : id;
}

// A snapshot at `path` carrying run `id`, not the header's.
FormatError anotherRunsSnapshot(const std::string& path, const std::string& id, const RunLogReader& reader) {
  return FormatError(path + ": of run " + runNamed(id) + ", not of " + reader.headerPath() + "'s run " +
                     runNamed(reader.header().run_id) + ": the snapshot or the header is another run's");
}

}  // namespace

StateRecord RunLogReader::readSnapshot(const SnapshotEntry& entry) const {
  StateRecord state = readStateFile(entry.path);
  if (state.run_id != header_.run_id)
    throw anotherRunsSnapshot(entry.path, state.run_id, *this);
  if (state.radius != header_.radius || state.mass != header_.mass)
    throw FormatError(headerPath() + ": its " + std::to_string(header_.radius.size()) + " grains are not those of " +
                      entry.path + " (" + std::to_string(state.radius.size()) +
                      " grains): the snapshot or the header is another run's");
  return state;
}

void RunLogReader::checkSnapshotRunIds() const {
  for (const SnapshotEntry& entry : snapshots_)
    if (const std::string id = stateFileRunId(entry.path); id != header_.run_id)
      throw anotherRunsSnapshot(entry.path, id, *this);
}

}  // namespace grainlog::log
