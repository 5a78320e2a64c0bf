#include "grainlog/vocabulary/config_keys.h"

#include <array>

namespace grainlog {
namespace {

bool startsWith(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

// A key read only while another key (the setting, whose default a config
// without it ran at) has a value.
struct ReadOnlyUnder {
  const char* key;
  const char* setting;
  const char* value;
  const char* setting_default;
};
constexpr std::array<ReadOnlyUnder, 6> kReadOnlyUnder{{
    {"contact.damping_per_mass", "contact.damping_form", "per_mass", "ratio"},
    {"contact.damping_ratio", "contact.damping_form", "ratio", "ratio"},
    {"cell.berendsen_time", "cell.control", "berendsen", "inertial"},
    {"cell.bulk_modulus", "cell.control", "berendsen", "inertial"},
    {"biaxial.strain_rate", "biaxial.control", "strain", "stress"},
    {"biaxial.lateral_strain_rate", "biaxial.lateral_control", "strain", "stress"},
}};

std::string valueOf(const ConfigValues& config, const std::string& key) {
  const auto it = config.find(key);
  return it == config.end() ? std::string() : it->second;
}

}  // namespace

bool runReadsKey(const std::string& key, const ConfigValues& config) {
  if (startsWith(key, "output.")) return key == "output.macro_every";
  if (key == "run.threads" || key == "run.max_steps" || key == "numerics.pair_kernel") return false;
  if (startsWith(key, "grains.")) return false;
  const std::string protocol = valueOf(config, "run.protocol");
  if (protocol == "biaxial" && startsWith(key, "prepare.")) return false;
  if (protocol == "prepare" && startsWith(key, "biaxial.")) return false;
  for (const ReadOnlyUnder& r : kReadOnlyUnder) {
    if (key != r.key) continue;
    const std::string setting = valueOf(config, r.setting);
    return (setting.empty() ? std::string(r.setting_default) : setting) == r.value;
  }
  return true;
}

bool runIgnoresKey(const std::string& key, const ConfigValues& config) {
  const std::string protocol = valueOf(config, "run.protocol");
  if (protocol == "prepare") return startsWith(key, "biaxial.");
  const bool from_file = !valueOf(config, "grains.from_file").empty();
  if (!from_file) return false;
  return key == "grains.count" || key == "grains.size_ratio" || key == "grains.seed" ||
         (protocol == "biaxial" && startsWith(key, "prepare."));
}

}  // namespace grainlog
