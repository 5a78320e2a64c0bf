#include "output_paths.h"

#include <stdexcept>
#include <system_error>

#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/text_file.h"

namespace grainlog::reanalysis::app {

namespace fs = std::filesystem;

namespace {

// The path as it resolves (.., links), not as it is spelt.
fs::path resolved(const std::string& path) {
  std::error_code ignored;
  return fs::weakly_canonical(fs::absolute(path), ignored);
}

// Throws std::invalid_argument when `path` lies in a run log or is one.
void refuseOutputInRunLog(const std::string& path, const char* option) {
  if (path.empty() || path == "-") return;
  for (fs::path dir = resolved(path); !dir.empty(); dir = dir.parent_path()) {
    if (log::isRunLog(dir.string()))
      throw std::invalid_argument(std::string(option) + " " + path + " lies in the run log " + dir.string() +
                                  ", which only the engine writes; write the outputs beside it");
    if (dir == dir.parent_path()) break;
  }
}

}  // namespace

void OutputPaths::claim(const std::string& path, const char* option) {
  refuseOutputInRunLog(path, option);
  const fs::path where = resolved(path);
  for (const Claimed& c : claimed_)
    if (c.resolved == where)
      throw std::invalid_argument(std::string(option) + " " + path + " is also " + c.option +
                                  ": name a different path for each output");
  claimed_.push_back({where, option});
}

const std::string& OutputPaths::file(const std::string& path, const char* option) {
  if (path.empty()) return path;
  if (path == "-") {
    for (const Claimed& c : claimed_)
      if (c.resolved.empty())
        throw std::invalid_argument(std::string(option) + " - is also " + c.option +
                                    ": standard output takes one of them");
    claimed_.push_back({fs::path(), option});
    return path;
  }
  claim(path, option);
  if (fs::is_directory(path))
    throw std::invalid_argument(std::string(option) + " " + path + " is a folder; name the file to write");
  return path;
}

fs::path OutputPaths::folder(const std::string& path, const char* option) {
  claim(path, option);
  if (fs::exists(path) && !fs::is_directory(path))
    throw std::invalid_argument(std::string(option) + " " + path +
                                " exists and is not a folder; it is left alone (name a folder for the outputs)");
  return path;
}

void writeOutputFile(const fs::path& path, const std::string& text) {
  log::writeTextFile(path.string(), text);
}

}  // namespace grainlog::reanalysis::app
