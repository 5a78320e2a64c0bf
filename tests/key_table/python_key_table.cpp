// Prints python/grainlog/_config_keys.py: the key table's facts that the
// Python reader needs to recompute a run's id (each key's default, its
// identity roles and the setting it is read under), from the one table
// (vocabulary/config_keys.def). KeyTable.ThePythonCopyIsCurrent holds the
// committed file to this output:
//   build/tests/grainlog_python_key_table > python/grainlog/_config_keys.py
#include <cstdio>
#include <string>

#include "grainlog/vocabulary/config_keys.h"

namespace {

// A Python string literal (the table's texts are plain ASCII).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

int main() {
  std::printf(
      "\"\"\"The config keys as a run's id reads them, from the engine's key table\n"
      "(vocabulary/include/grainlog/vocabulary/config_keys.def): made by\n"
      "``build/tests/grainlog_python_key_table``; a test holds this copy to it.\n"
      "Each key: (its default as a config writes it, whether a run reads it for\n"
      "its numbers, whether only while it prepares, whether only while it tests,\n"
      "whether it is written only away from its default, the setting under\n"
      "which it is read or None).\"\"\"\n\n"
      "KEYS = {\n");
  for (const grainlog::ConfigKey& k : grainlog::configKeys()) {
    const std::string under =
        k.read_under.setting ? "(" + quoted(k.read_under.setting) + ", " + quoted(k.read_under.value) + ")" : "None";
    std::printf("    %s: (%s, %s, %s, %s, %s, %s),\n", quoted(k.name).c_str(), quoted(k.default_text).c_str(),
                k.has(grainlog::kNumbers) ? "True" : "False", k.has(grainlog::kPreparationPhase) ? "True" : "False",
                k.has(grainlog::kTestPhase) ? "True" : "False", k.has(grainlog::kQuietAtDefault) ? "True" : "False",
                under.c_str());
  }
  std::printf("}\n");
  return 0;
}
