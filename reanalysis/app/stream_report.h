// How a read of the stream ended, told to the user on stderr: a clean end
// says nothing, an incomplete last block of a run without an outcome (a
// log being written, or a killed writer) is a note; corruption, and a
// finished run's stream that stops short of its final step, are errors
// with their byte offset.
#pragma once

#include <cstdio>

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
  switch (end.kind) {
    case log::StreamEnd::kClean: return kExitOk;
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
