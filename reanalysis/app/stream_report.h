// How a read of the stream ended, told to the user on stderr: a clean end
// says nothing, an incomplete last block (a log being written, or a killed
// writer) is a note, corruption is an error with its byte offset.
#pragma once

#include <cstdio>

#include "commands.h"
#include "grainlog/log_format/block_stream.h"

namespace grainlog::reanalysis::app {

inline int reportStreamEnd(const log::StreamEnd& end, const char* command) {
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
