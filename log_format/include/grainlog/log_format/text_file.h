// Small text files a run publishes (run.ini, result.ini): written to a
// temporary beside the final name, every write checked, flushed to disk,
// then renamed into place. A full disk or any other write error throws
// FormatError naming the file and the cause and leaves neither a partial
// file nor the temporary; an earlier file of that name stays as it was.
#pragma once

#include <string>

namespace grainlog::log {

void writeTextFile(const std::string& path, const std::string& text);

}  // namespace grainlog::log
