#include "grainlog/vocabulary/config_keys.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <type_traits>

#include "grainlog/vocabulary/input_error.h"

namespace grainlog {
namespace {

// What config_keys.def's types are to the table: a word key's enum is the
// engine's, so here it is only a word.
struct WordKey {};
#define GRAINLOG_WORDS(Enum) WordKey

template <typename T>
constexpr KeyKind kindOf() {
  if constexpr (std::is_same_v<T, WordKey>)
    return KeyKind::kWord;
  else if constexpr (std::is_same_v<T, std::string>)
    return KeyKind::kText;
  else if constexpr (std::is_integral_v<T>)
    return KeyKind::kInteger;
  else
    return KeyKind::kReal;
}

// A default as the engine writes its value (cli.cpp: the shortest exact
// text of a number).
template <typename T, typename Default>
std::string defaultText(const Default& value) {
  if constexpr (std::is_same_v<T, WordKey> || std::is_same_v<T, std::string>)
    return value;
  else if constexpr (std::is_integral_v<T>)
    return std::to_string(static_cast<int64_t>(value));
  else
    return formatNumber(static_cast<double>(value));
}

std::vector<ConfigKey> tableOfKeys() {
  std::vector<ConfigKey> keys;
#define GRAINLOG_CONFIG_SECTION(section, Struct)
#define GRAINLOG_CONFIG_SECTION_END(section)
#define GRAINLOG_CONFIG_KEY(section, name, Type, default_value, unit, check, roles, read_under, help) \
  keys.push_back({#section "." #name, kindOf<Type>(), defaultText<Type>(default_value), unit, check, roles,   \
                  read_under, help});
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
#undef GRAINLOG_CONFIG_SECTION
  return keys;
}

#undef GRAINLOG_WORDS

bool startsWith(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

std::string valueIn(const ConfigValues& config, const std::string& key) {
  const auto it = config.find(key);
  return it == config.end() ? std::string() : it->second;
}

// The bounds as a sentence: "must be a finite number > 0", "must be >= 1",
// "must be in (0, 0.6]".
std::string boundsText(KeyKind kind, const KeyCheck& c) {
  const bool integer = kind == KeyKind::kInteger;
  const auto shown = [&](double bound) {
    return integer ? std::to_string(static_cast<long long>(bound)) : formatNumber(bound);
  };
  if (c.low == -kUnbounded && c.high == kUnbounded) return "must be finite";
  if (c.high == kUnbounded)
    return std::string(integer ? "must be " : "must be a finite number ") + (c.low_closed ? ">= " : "> ") +
           shown(c.low);
  return std::string("must be in ") + (c.low_closed ? "[" : "(") + shown(c.low) + ", " + shown(c.high) +
         (c.high_closed ? "]" : ")");
}

}  // namespace

const std::vector<ConfigKey>& configKeys() {
  static const std::vector<ConfigKey> keys = tableOfKeys();
  return keys;
}

const ConfigKey* findConfigKey(const std::string& name) {
  const std::vector<ConfigKey>& keys = configKeys();
  const auto it = std::find_if(keys.begin(), keys.end(), [&](const ConfigKey& k) { return k.name == name; });
  return it == keys.end() ? nullptr : &*it;
}

std::string helpOf(const ConfigKey& key) {
  return std::string(key.help) + (*key.unit ? std::string(" [") + key.unit + "]" : std::string());
}

std::optional<std::string> numberProblem(KeyKind kind, const KeyCheck& c, double value) {
  if (!c.numeric) return std::nullopt;
  const bool above = c.low_closed ? value >= c.low : value > c.low;
  const bool below = c.high_closed ? value <= c.high : value < c.high;
  if (std::isfinite(value) && above && below) return std::nullopt;
  return boundsText(kind, c) + (c.why ? std::string(": ") + c.why : std::string());
}

std::optional<std::string> numberProblem(const ConfigKey& key, double value) {
  return numberProblem(key.kind, key.check, value);
}

bool holdsControlCharacter(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; });
}

std::optional<std::string> textProblem(const ConfigKey& key, const std::string& value) {
  if (key.kind != KeyKind::kText) return std::nullopt;
  if (key.check.required && value.empty()) return std::string("must not be empty");
  // The config is kept as INI text (run.ini, the log's header): a control
  // character would not read back, and the run could never be resumed.
  if (holdsControlCharacter(value))
    return std::string("must not hold a newline, tab or other control character (the config is kept as INI text)");
  return std::nullopt;
}

std::optional<std::string> missingSetting(const std::string& key, const ConfigValues& config) {
  const ConfigKey* k = findConfigKey(key);
  if (!k || !k->read_under.setting) return std::nullopt;
  const std::string setting_key = k->read_under.setting;
  std::string setting = valueIn(config, setting_key);
  if (!config.count(setting_key)) setting = findConfigKey(setting_key)->default_text;
  if (setting == k->read_under.value) return std::nullopt;
  return setting_key + " = " + k->read_under.value;
}

bool runReadsKey(const std::string& key, const ConfigValues& config) {
  const ConfigKey* k = findConfigKey(key);
  if (!k) return !startsWith(key, "output.") && !startsWith(key, "grains.");
  if (!k->has(kNumbers)) return false;
  const std::string protocol = valueIn(config, "run.protocol");
  if (protocol == "biaxial" && k->has(kPreparationPhase)) return false;
  if (protocol == "prepare" && k->has(kTestPhase)) return false;
  return !missingSetting(key, config);
}

bool runIgnoresKey(const std::string& key, const ConfigValues& config) {
  const ConfigKey* k = findConfigKey(key);
  if (!k) return false;
  const std::string protocol = valueIn(config, "run.protocol");
  if (protocol == "prepare") return k->has(kTestPhase);
  if (valueIn(config, "grains.from_file").empty()) return false;
  return k->has(kGeneration) || (protocol == "biaxial" && k->has(kPreparationPhase));
}

ConfigValues quietKeyDefaults() {
  ConfigValues quiet;
  for (const ConfigKey& k : configKeys())
    if (k.has(kQuietAtDefault)) quiet[k.name] = k.default_text;
  return quiet;
}

ExperimentComparison compareExperiments(const ConfigValues& first, const ConfigValues& second) {
  std::set<std::string> names;
  for (const ConfigValues* config : {&first, &second})
    for (const auto& entry : *config) names.insert(entry.first);
  ExperimentComparison out;
  for (const std::string& name : names) {
    const ConfigKey* k = findConfigKey(name);
    if ((k && k->has(kSample)) || !(runReadsKey(name, first) || runReadsKey(name, second))) continue;
    const bool in_first = first.count(name) > 0, in_second = second.count(name) > 0;
    if (!k && !(in_first && in_second)) {
      out.not_comparable.push_back(name);
      continue;
    }
    const std::string a = in_first ? first.at(name) : k->default_text;
    const std::string b = in_second ? second.at(name) : k->default_text;
    if (a != b) out.differences.push_back({name, a, b});
  }
  return out;
}

}  // namespace grainlog
