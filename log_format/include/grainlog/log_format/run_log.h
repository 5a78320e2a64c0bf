// A run log is a directory (the run's output.dir):
//
//   header.h5               what the run is: config, versions, seed, grain radii and masses
//   stream.glog             append-only blocks: slip onsets and macro samples (block_stream.h)
//   snapshots/step_N.h5     full states (state_file.h), one file each, written atomically
//
// The engine flushes a block at every snapshot (and after at most 64 macro
// samples without one), so a killed run loses at most the steps since its
// last snapshot, which --resume recomputes; a snapshot also forces the
// stream to disk. Resuming truncates the stream after the snapshot it
// restarts from and appends the same blocks an uninterrupted run would.
// Layout and versions: log_format/FORMAT.md.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/records.h"
#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/state_record.h"

namespace grainlog::log {

inline constexpr int kLogFormatMajor = 1;
inline constexpr int kLogFormatMinor = 2;  // 1.1: run_id; 1.2: run_id_definition 2, initial_state

struct RunHeader {
  std::string config_ini;        // every config key = value
  std::string config_reference;  // every key's default, unit and meaning (the engine's --help)
  std::string program_version;   // writer
  std::string run_id;            // run_id.h; set by the writer; empty in a log from before run ids
  int32_t run_id_definition = kRunIdDefinition;  // 1 in a run log 1.1
  std::string initial_state;                     // stateDigest of the state the run starts from (definition 2)
  std::array<int32_t, 2> format_version{kLogFormatMajor, kLogFormatMinor};  // as read from the file
  // The stream's format, which its blocks follow (a resumed log keeps it).
  std::array<int32_t, 2> stream_format_version{kStreamFormatMajor, kStreamFormatMinor};
  int64_t seed = 0;
  double dt = 0.0;
  double mu = 0.0;                         // friction of the biaxial test (slip events' cone)
  int event_force_bits = kExactForceBits;  // mantissa bits kept of slip events' forces
  std::vector<double> radius, mass;        // by grain id
};

class SnapshotWorker;

class RunLogWriter {
 public:
  // Starts a new log in `dir` (which must not hold one): writes header.h5,
  // with the run id of its config and grains (run_id.h).
  RunLogWriter(const std::string& dir, const RunHeader& header);
  // Continues the log in `dir` from a resume point (resumePoint()).
  RunLogWriter(const std::string& dir, const struct ResumePoint& from);
  ~RunLogWriter();  // writes the snapshots still queued
  RunLogWriter(const RunLogWriter&) = delete;
  RunLogWriter& operator=(const RunLogWriter&) = delete;

  // Slip onsets of one step (sorted by i, j), kept until the next flush.
  void addSlipEvents(const std::vector<SlipEvent>& events);
  void addMacro(const MacroRow& row);
  // Writes what is pending as one block ending at `through_step`.
  void flush(int64_t through_step);
  // Has the snapshot written on the writer's own thread, stamped with the
  // run id (the stream forced to disk first, the file published
  // atomically); flush_first: the pending records go to the stream first (a
  // block ends at the snapshot). HDF5 is not thread-safe: drainSnapshots()
  // before any other HDF5 call of this process.
  void writeSnapshot(StateRecord state, const std::string& program_version, bool flush_first);
  // Waits until every snapshot is on disk; throws if one could not be written.
  void drainSnapshots();
  // Seconds the snapshot thread spent writing (off the steps' path), and
  // of them the seconds it ran on a CPU.
  double snapshotSeconds() const;
  double snapshotCpuSeconds() const;

  uint64_t eventCount() const { return events_written_; }
  size_t pendingEvents() const { return pending_events_.size(); }
  size_t pendingMacroRows() const { return pending_macro_.size(); }
  const BlockWriter& stream() const { return *stream_; }
  const std::string& runId() const { return run_id_; }

 private:
  std::string dir_;
  std::string run_id_;
  std::unique_ptr<BlockWriter> stream_;
  std::unique_ptr<SnapshotWorker> snapshots_;
  std::vector<SlipEvent> pending_events_;
  std::vector<MacroRow> pending_macro_;
  int64_t block_start_step_ = 0;  // first step the next block covers
  double mu_ = 0.0;
  int event_force_bits_ = kExactForceBits;
  uint64_t events_written_ = 0;
};

struct SnapshotEntry {
  int64_t step = 0;
  std::string path;
};

// Reads a log, complete or still being written: what is complete is read,
// the rest reported (stream_end()).
class RunLogReader {
 public:
  explicit RunLogReader(const std::string& dir);

  const RunHeader& header() const { return header_; }
  // The last step of a finished run (its result.ini's final_step); none
  // for a run still being written, killed, or failed.
  std::optional<int64_t> finalStep() const { return final_step_; }
  const std::vector<SnapshotEntry>& snapshots() const { return snapshots_; }
  // The snapshot, checked to be this run's: it carries the header's run id
  // and the header's grains (radii and masses, bit for bit); throws
  // FormatError naming the file when it is another run's.
  StateRecord readSnapshot(const SnapshotEntry& entry) const;
  // Every snapshot's run id against the header's, from their attributes
  // alone (a resume, which reads one snapshot, checks the others so).
  void checkSnapshotRunIds() const;

  // Calls on_block(const BlockInfo&, const IntervalRecord&) for each block
  // in order, up to the first unreadable byte; returns how the stream ended.
  // An on_block that returns bool stops the scan where it returns false
  // (a read of a step range that has what it asked for: `stopped`).
  // A block whose steps go back behind the previous one's (two writers on
  // one log) ends the stream as damaged, at that block's offset.
  template <typename OnBlock>
  StreamEnd scan(OnBlock on_block) const;
  // scan() for an analysis, which must not take a damaged stream's sound
  // prefix for the whole run: throws FormatError naming the file and the
  // byte offset on a damaged block, on a newer format, and on a finished
  // run whose stream stops short of its final step (cut mid-block or at a
  // block boundary, or a block length past the end of the file). Only a run
  // without an outcome may end early.
  template <typename OnBlock>
  void scanSound(OnBlock on_block) const;
  // What is wrong with a stream that ended as `end` after its last sound
  // block's `last_step` (-1: none): the damage scanSound throws for, or
  // none for a sound stream (or an unfinished run's incomplete last block).
  std::optional<std::string> damage(const StreamEnd& end, int64_t last_step) const;

  const std::string& dir() const { return dir_; }
  std::string streamPath() const { return dir_ + "/stream.glog"; }
  std::string headerPath() const { return dir_ + "/header.h5"; }

 private:
  std::string dir_;
  RunHeader header_;
  std::vector<SnapshotEntry> snapshots_;
  std::optional<int64_t> final_step_;
};

// What the header's run id is computed from.
RunIdInputs runIdInputsOf(const RunHeader& header);

// True when `dir` holds a run log (a header).
bool isRunLog(const std::string& dir);

// Where the stream continues when a run resumes from its snapshot at `step`:
// cut after the last block that ends at or before `step`, unless that block
// ends exactly there with a row `drop_row` names (a closing row that an
// uninterrupted run would not have); the records of the cut block that are
// at or before `step` are pending again, so the resumed run rebuilds that
// block exactly. `covered` is false when the readable stream stops before
// `step` (the snapshot's records were lost): resume from an earlier one.
struct ResumePoint {
  int64_t step = 0;
  uint64_t keep_bytes = 0;
  int64_t block_start_step = 0;
  std::vector<SlipEvent> pending_events;
  std::vector<MacroRow> pending_macro;
  bool covered = false;
};
ResumePoint resumePoint(const std::string& stream_path, int64_t step,
                        const std::function<bool(const MacroRow&)>& drop_row = {});

void writeRunHeader(const std::string& path, const RunHeader& header);
RunHeader readRunHeader(const std::string& path);

std::string snapshotPath(const std::string& dir, int64_t step);

// A stream tag as hex digits: 16 in stream format 2, 8 in format 1.
std::string hexTag(uint64_t tag, int stream_major);

template <typename OnBlock>
StreamEnd RunLogReader::scan(OnBlock on_block) const {
  BlockReader reader(streamPath());
  BlockInfo info;
  std::vector<uint8_t> payload;
  BlockInfo previous;
  bool first_block = true;
  while (reader.next(info, payload)) {
    const std::string where = streamPath() + " block at byte " + std::to_string(info.offset);
    if (info.type != RecordType::kInterval) continue;
    const uint64_t run_tag = streamTagOf(header_.run_id, info.format_major);
    if (info.run_tag != run_tag) {
      StreamEnd foreign;
      foreign.kind = StreamEnd::kCorrupt;
      foreign.offset = info.offset;
      foreign.message = where + ": of another run than " + headerPath() + " (stream tag " + hexTag(info.run_tag, info.format_major) +
                        ", the header's " + hexTag(run_tag, info.format_major) +
                        "): the header or the stream is another run's";
      return foreign;
    }
    if (!first_block && (info.first_step < previous.first_step || info.last_step < previous.last_step)) {
      StreamEnd backwards;
      backwards.kind = StreamEnd::kCorrupt;
      backwards.offset = info.offset;
      backwards.message = where + ": steps " + std::to_string(info.first_step) + ".." + std::to_string(info.last_step) +
                          " go back behind the previous block's " + std::to_string(previous.first_step) + ".." +
                          std::to_string(previous.last_step) + " (two writers on one log?)";
      return backwards;
    }
    const IntervalRecord block = decodeInterval(payload, info.first_step, info.last_step, where);
    if constexpr (std::is_same_v<std::invoke_result_t<OnBlock&, const BlockInfo&, const IntervalRecord&>, bool>) {
      if (!on_block(info, block)) {
        StreamEnd stopped;
        stopped.offset = info.end();
        stopped.stopped = true;
        return stopped;
      }
    } else {
      on_block(info, block);
    }
    previous = info;
    first_block = false;
  }
  return reader.end();
}

template <typename OnBlock>
void RunLogReader::scanSound(OnBlock on_block) const {
  int64_t last_step = -1;
  const StreamEnd end = scan([&](const BlockInfo& info, const IntervalRecord& block) {
    last_step = info.last_step;
    on_block(info, block);
  });
  if (const std::optional<std::string> wrong = damage(end, last_step)) throw FormatError(*wrong);
}

}  // namespace grainlog::log
