// The one guard for every path a command writes. Each command claims its
// outputs before it computes anything, so a refusal costs nothing and
// changes no file:
//   - no output lies in a run log or is one: a run directory is the
//     engine's (a file there could replace the log's own, and a resumed run
//     would not know it);
//   - no two outputs of one command are the same path;
//   - a file is not an existing folder, a folder not an existing file.
// What a command writes is then written whole or not at all: a temporary
// beside the file, renamed over it (writeOutputFile).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grainlog::reanalysis::app {

class OutputPaths {
 public:
  // Claims the file `path` that `option` names ("-": standard output,
  // which one output may take; "": not asked for). Returns `path`.
  const std::string& file(const std::string& path, const char* option = "--out");
  // Claims the folder `path` that `option` names (the command creates it
  // when it has something to write there).
  std::filesystem::path folder(const std::string& path, const char* option = "--out");

 private:
  void claim(const std::string& path, const char* option);
  struct Claimed {
    std::filesystem::path resolved;  // empty: standard output
    std::string option;
  };
  std::vector<Claimed> claimed_;
};

// `text` into `path`, whole or not at all; throws naming the file when it
// cannot be written.
void writeOutputFile(const std::filesystem::path& path, const std::string& text);

}  // namespace grainlog::reanalysis::app
