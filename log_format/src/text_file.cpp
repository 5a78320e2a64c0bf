#include "grainlog/log_format/text_file.h"

#include "atomic_file.h"

namespace grainlog::log {

void writeTextFile(const std::string& path, const std::string& text) {
  publishBytes(path, text.data(), text.size());
}

}  // namespace grainlog::log
