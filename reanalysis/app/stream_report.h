// How a read of the stream ended, told to the user on stderr: a clean end
// of a finished run, or a range read that stopped where it was asked,
// says nothing; the end of a run without an outcome (a log being written,
// or a killed writer: its last block whole or incomplete) is a note;
// corruption, and a finished run's stream that stops short of its final
// step, are errors with their byte offset.
#pragma once

#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "grainlog/log_format/block_stream.h"
#include "grainlog/log_format/run_log.h"

namespace grainlog::reanalysis::app {

inline int reportStreamEnd(const log::RunLogReader& reader, const log::StreamEnd& end, int64_t last_step,
                           const char* command) {
  if (const std::optional<std::string> wrong = reader.damage(end, last_step)) {
    std::fprintf(stderr, "grainlog-reanalyze %s: %s\n", command, wrong->c_str());
    return kExitFailure;
  }
  const bool outcome = std::filesystem::exists(std::filesystem::path(reader.dir()) / "result.ini");
  switch (end.kind) {
    case log::StreamEnd::kClean:
      if (!outcome && !end.stopped)
        std::fprintf(stderr,
                     "grainlog-reanalyze %s: note: %s: a run without an outcome (no result.ini): killed, failed or "
                     "being written; what was read ends at step %lld, at a whole block\n",
                     command, reader.dir().c_str(), static_cast<long long>(last_step));
      return kExitOk;
    case log::StreamEnd::kTruncated:
      std::fprintf(stderr, "grainlog-reanalyze %s: note: %s\n", command, end.message.c_str());
      return kExitOk;
    case log::StreamEnd::kCorrupt:
    case log::StreamEnd::kNewerVersion:
      std::fprintf(stderr, "grainlog-reanalyze %s: %s\n", command, end.message.c_str());
      return kExitFailure;
  }
  return kExitFailure;
}

}  // namespace grainlog::reanalysis::app
