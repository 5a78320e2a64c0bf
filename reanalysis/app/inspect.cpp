// `inspect`: what a run log holds and what each part costs. With --follow
// it watches a log being written (reading only complete, checksummed
// blocks and atomically published snapshots, so the writer is undisturbed)
// and prints the full report when the run has finished.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <thread>

#include "arguments.h"
#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/state_file.h"
#include "grainlog/log_format/writer_lock.h"
#include "grainlog/vocabulary/run_phase.h"
#include "option_ranges.h"
#include "stream_report.h"

namespace fs = std::filesystem;

namespace grainlog::reanalysis::app {
namespace {

struct Range {
  double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    low = std::min(low, v);
    high = std::max(high, v);
  }
  bool empty() const { return low > high; }
};

struct LogSummary {
  uint64_t events = 0, macro_rows = 0, blocks = 0;
  // Stored bytes (headers included) of the stream, split between events
  // and macro rows in proportion to their decoded sizes in each block.
  double event_bytes = 0, macro_bytes = 0;
  Range steps, event_steps, eps1, tau;
  Range phase_steps[2];  // prepare, biaxial
  log::StreamEnd end;
  int64_t last_block_step = -1;
};

LogSummary summarize(const log::RunLogReader& reader) {
  LogSummary s;
  s.end = reader.scan([&](const log::BlockInfo& info, const log::IntervalRecord& block) {
    ++s.blocks;
    s.last_block_step = info.last_step;
    const double stored = static_cast<double>(log::blockHeaderBytes(info.format_major) + info.stored_bytes);
    const double raw = static_cast<double>(block.event_bytes + block.macro_bytes);
    const double event_share = block.macro.empty() ? 1.0 : block.events.empty() ? 0.0 : block.event_bytes / raw;
    s.event_bytes += stored * event_share;
    s.macro_bytes += stored * (1.0 - event_share);
    s.events += block.events.size();
    if (!block.events.empty()) {
      s.event_steps.add(static_cast<double>(block.events.front().step));
      s.event_steps.add(static_cast<double>(block.events.back().step));
    }
    s.macro_rows += block.macro.size();
    for (const MacroRow& m : block.macro) {
      s.steps.add(static_cast<double>(m.step));
      const bool biaxial = m.phase == RunPhase::kBiaxial;
      s.phase_steps[biaxial ? 1 : 0].add(static_cast<double>(m.step));
      if (biaxial) {
        s.eps1.add(m.eps1);
        s.tau.add(m.tau);
      }
    }
  });
  return s;
}

uint64_t sizeOf(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    uint64_t total = 0;
    for (const auto& e : fs::recursive_directory_iterator(p, ec))
      if (e.is_regular_file(ec)) total += e.file_size(ec);
    return total;
  }
  const auto size = fs::file_size(p, ec);
  return ec ? 0 : size;
}

std::string rangeText(const Range& r, const char* format) {
  if (r.empty()) return "none";
  char text[128];
  const std::string f = std::string(format) + " .. " + format;
  std::snprintf(text, sizeof text, f.c_str(), r.low, r.high);
  return text;
}

double per(uint64_t bytes, double count) {
  return count > 0 ? static_cast<double>(bytes) / count : 0.0;
}

void printReport(const std::string& dir, const log::RunLogReader& reader, const LogSummary& s) {
  const log::RunHeader& h = reader.header();
  const double grains = static_cast<double>(h.radius.size());
  const size_t snapshots = reader.snapshots().size();
  std::printf("log            %s\n", dir.c_str());
  std::printf("format         run log %d.%d, written by %s\n", h.format_version[0], h.format_version[1],
              h.program_version.c_str());
  std::printf("run id         %s\n", h.run_id.empty() ? "none (a log from before run ids)" : h.run_id.c_str());
  std::printf("grains         %zu   seed %lld   dt %.10g   mu %.6g\n", h.radius.size(), static_cast<long long>(h.seed),
              h.dt, h.mu);
  std::printf("steps          %s (macro series)\n", rangeText(s.steps, "%.0f").c_str());
  const std::string prepared_by = log::settingKeys(h.config_ini)["grains.from_run"];
  if (prepared_by.empty() || !s.phase_steps[0].empty())
    std::printf("  prepare      %s\n", rangeText(s.phase_steps[0], "%.0f").c_str());
  else
    std::printf("  prepare      in %s (grains.from_run)\n", prepared_by.c_str());
  std::printf("  biaxial      %s\n", rangeText(s.phase_steps[1], "%.0f").c_str());
  std::printf("eps1           %s\n", rangeText(s.eps1, "%.6g").c_str());
  std::printf("tau/sigma3     %s\n", rangeText(s.tau, "%.6g").c_str());
  std::printf("slip events    %llu (steps %s)\n", static_cast<unsigned long long>(s.events),
              rangeText(s.event_steps, "%.0f").c_str());
  std::printf("macro rows     %llu\n", static_cast<unsigned long long>(s.macro_rows));
  std::printf("snapshots      %zu", snapshots);
  if (snapshots > 0)
    std::printf(" (steps %lld .. %lld)", static_cast<long long>(reader.snapshots().front().step),
                static_cast<long long>(reader.snapshots().back().step));
  size_t reduced = 0, unreadable = 0;  // float32: strain snapshots of output.strain_snapshot_precision
  for (const log::SnapshotEntry& e : reader.snapshots()) {
    try {
      reduced += !log::isExactStateFile(e.path);
    } catch (const log::FormatError&) {
      ++unreadable;  // reported, not fatal: the rest of the log still reads
    }
  }
  if (reduced > 0) std::printf(", %zu of them float32", reduced);
  if (unreadable > 0) std::printf(", %zu UNREADABLE", unreadable);
  std::printf("\n");
  // A finished run's stream must reach its final step (RunLogReader::damage).
  const bool short_of_final = reader.finalStep() && s.last_block_step < *reader.finalStep();
  const bool damaged = s.end.kind == log::StreamEnd::kCorrupt || s.end.kind == log::StreamEnd::kNewerVersion;
  const char* state = damaged                                    ? "DAMAGED"
                      : short_of_final                           ? "DAMAGED: short of the run's final step"
                      : s.end.kind == log::StreamEnd::kClean     ? "complete"
                      : s.end.kind == log::StreamEnd::kTruncated ? "ends in an incomplete block"
                                                                 : "DAMAGED";
  std::printf("stream         %s", state);
  if (s.end.kind != log::StreamEnd::kClean || short_of_final)
    std::printf(" at byte %llu", static_cast<unsigned long long>(s.end.offset));
  if (const long writer = log::runWriter(dir))
    std::printf(" so far: the run is being written (pid %ld)", writer);
  else if (!fs::exists(fs::path(dir) / "result.ini"))
    std::printf("\noutcome        none: no process writes the run and it has no result.ini (killed or failed); "
                "grainlog-sim --resume %s continues it", dir.c_str());
  std::printf("\n\nsizes (bytes)\n");
  const uint64_t header = sizeOf(reader.headerPath()), stream = sizeOf(reader.streamPath());
  const uint64_t snapshot_bytes = sizeOf(fs::path(dir) / "snapshots"), csv = sizeOf(fs::path(dir) / "macro.csv");
  std::printf("  header.h5         %12llu\n", static_cast<unsigned long long>(header));
  std::printf("  stream.glog       %12llu  %llu blocks, %.3f B/event all included\n",
              static_cast<unsigned long long>(stream), static_cast<unsigned long long>(s.blocks),
              per(stream, static_cast<double>(s.events)));
  std::printf("    slip events    ~%12.0f  %.3f B/event\n", s.event_bytes,
              s.events > 0 ? s.event_bytes / static_cast<double>(s.events) : 0.0);
  std::printf("    macro rows     ~%12.0f  %.1f B/row\n", s.macro_bytes,
              s.macro_rows > 0 ? s.macro_bytes / static_cast<double>(s.macro_rows) : 0.0);
  std::printf("  snapshots/        %12llu  %.0f B/snapshot, %.1f B/grain/snapshot\n",
              static_cast<unsigned long long>(snapshot_bytes), per(snapshot_bytes, static_cast<double>(snapshots)),
              per(snapshot_bytes, static_cast<double>(snapshots) * grains));
  std::printf("  macro.csv         %12llu\n", static_cast<unsigned long long>(csv));
  std::printf("  total             %12llu\n", static_cast<unsigned long long>(header + stream + snapshot_bytes + csv));
  std::printf("\nconfig\n");
  std::fputs(h.config_ini.c_str(), stdout);
}

// Prints a line whenever the log grows, until the run has ended (the engine
// writes result.ini last), its writer is gone without an outcome (killed or
// failed: no process holds the run's lock), or nothing changed for
// idle_timeout seconds. True when the run ended with its outcome.
bool follow(const std::string& dir, double interval, double idle_timeout) {
  using Clock = std::chrono::steady_clock;
  auto last_change = Clock::now();
  auto idle = [&] { return std::chrono::duration<double>(Clock::now() - last_change).count() > idle_timeout; };
  while (!log::isRunLog(dir)) {  // the run may not have started yet
    if (idle()) throw log::FormatError(dir + ": no run log appeared within --idle-timeout");
    std::this_thread::sleep_for(std::chrono::duration<double>(interval));
  }
  double last_step = -1;
  while (!fs::exists(fs::path(dir) / "result.ini")) {
    const log::RunLogReader reader(dir);
    const LogSummary s = summarize(reader);
    if (s.end.kind == log::StreamEnd::kCorrupt) return false;
    if (!s.steps.empty() && s.steps.high != last_step) {
      last_step = s.steps.high;
      last_change = Clock::now();
      std::printf("step %.0f  tau/sigma3 %s  events %llu  snapshots %zu\n", s.steps.high,
                  s.tau.empty() ? "-" : std::to_string(s.tau.high).c_str(), static_cast<unsigned long long>(s.events),
                  reader.snapshots().size());
      std::fflush(stdout);
    }
    if (!log::runWriter(dir) && !fs::exists(fs::path(dir) / "result.ini")) {
      std::printf(
          "(no process writes the run and it has no outcome: it was killed or failed; "
          "grainlog-sim --resume %s continues it)\n",
          dir.c_str());
      return false;
    }
    if (idle()) {
      std::printf("(no change for %.0f s: the writer has stopped)\n", idle_timeout);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(interval));
  }
  return true;
}

}  // namespace

int inspectCommand(const Arguments& args) {
  po::options_description options("inspect options");
  std::string dir;
  double interval = 2.0, idle_timeout = 600.0;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log")(
      "follow", "watch a log being written: a line per change, the report when the run ends")(
      "interval", rangedValue("interval", &interval), "seconds between looks with --follow (default 2)")(
      "idle-timeout", rangedValue("idle-timeout", &idle_timeout),
      "with --follow, give up after this many seconds without change (default 600)");
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, "Usage: grainlog-reanalyze inspect LOG [--follow [--interval S] [--idle-timeout S]]",
                      options, positional, vm))
    return kExitOk;
  const bool ended = !vm.count("follow") || follow(dir, interval, idle_timeout);
  const log::RunLogReader reader(dir);
  const LogSummary s = summarize(reader);
  printReport(dir, reader, s);
  const int status = reportStreamEnd(reader, s.end, s.last_block_step, "inspect");
  return status != kExitOk ? status : ended ? kExitOk : kExitFailure;  // --follow: the run did not finish
}

}  // namespace grainlog::reanalysis::app
