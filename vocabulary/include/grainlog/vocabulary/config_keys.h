// The config keys of grainlog-sim as the programs that read a config as
// text see them (log_format's run id, the ensembles' checks, the campaign,
// the help text), without the engine: each key's name, default, unit,
// check, help and roles, from the one table config_keys.def declares. A
// run's identity is the keys it reads and the state it starts from
// (log_format/run_id.h).
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grainlog {

// "section.key" -> value, as a config's INI text gives them.
using ConfigValues = std::map<std::string, std::string>;

// What a key is to the programs around the engine; a key's roles are a
// union of these.
enum KeyRole : unsigned {
  kNoRole = 0,
  // The run reads it for its numbers: in the run's identity (run id
  // definition 2) and in what tells experiments apart. Not: the output's
  // keys but its macro interval (the inertial-number stop rule's), the
  // thread count, the step cap and the pair kernel (the same bits on any),
  // the grains' keys (the state the run starts from stands for them).
  kNumbers = 1u << 0,
  // The preparation reads it: a biaxial test that continues another run's
  // preparation (grains.from_run) must have that run's value.
  kPreparing = 1u << 1,
  // Read only while the run prepares (prepare.*), or only while it tests
  // (biaxial.*): a run without that phase neither reads nor identifies by it.
  kPreparationPhase = 1u << 2,
  kTestPhase = 1u << 3,
  // Makes or names the grains the run starts from (grains.*).
  kGrainSource = 1u << 4,
  // Generates the grains: unused by a run from a packing file.
  kGeneration = 1u << 5,
  // Tells the samples of one experiment apart: never compared across an
  // ensemble.
  kSample = 1u << 6,
  // May be changed when a run is resumed.
  kResumable = 1u << 7,
  // The campaign sets it for each of its runs; a campaign file may not.
  kCampaignSets = 1u << 8,
  // Written into a log's config only away from its default: a config at
  // every default keeps the bytes and run id it had before the key existed.
  kQuietAtDefault = 1u << 9,
  // Where or how fast the run runs, never what it computes or writes
  // (output.dir, the threads, the step cap, the pair kernel): not what
  // labels two runs apart when they are compared.
  kHowItRuns = 1u << 10,
};

// The values a key takes: a number within its bounds (always finite), or
// a text (one line, as an INI value is; a required one not empty). A word
// key's values are its enum's words, which the engine checks.
struct KeyCheck {
  bool numeric;
  double low, high;
  bool low_closed, high_closed;
  const char* why;  // what the bounds mean, said after them; nullptr: nothing
  bool required;    // a text that may not be empty
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// A number in [low, high], (low, high], ...: `closed` is "[]", "(]", "[)"
// or "()".
constexpr KeyCheck within(double low, double high, const char (&closed)[3], const char* why = nullptr) {
  return {true, low, high, closed[0] == '[', closed[1] == ']', why, false};
}
constexpr KeyCheck atLeast(double low, const char* why = nullptr) {
  return {true, low, kUnbounded, true, false, why, false};
}
inline constexpr KeyCheck kPositive{true, 0.0, kUnbounded, false, false, nullptr, false};
inline constexpr KeyCheck kNonNegative{true, 0.0, kUnbounded, true, false, nullptr, false};
inline constexpr KeyCheck kFinite{true, -kUnbounded, kUnbounded, false, false, nullptr, false};
inline constexpr KeyCheck kText{false, 0.0, 0.0, false, false, nullptr, false};
inline constexpr KeyCheck kRequiredText{false, 0.0, 0.0, false, false, nullptr, true};
inline constexpr KeyCheck kWord{false, 0.0, 0.0, false, false, nullptr, false};

// The setting of another key under which the run reads a key.
struct ReadUnder {
  const char* setting;  // "section.key"; nullptr: the key is always read
  const char* value;
};
inline constexpr ReadUnder kAlwaysRead{nullptr, nullptr};

enum class KeyKind { kReal, kInteger, kText, kWord };

struct ConfigKey {
  std::string name;          // "section.key"
  KeyKind kind;
  std::string default_text;  // the default as a config writes it
  const char* unit;          // "" for a ratio or a count
  KeyCheck check;
  unsigned roles;
  ReadUnder read_under;
  const char* help;

  bool has(KeyRole role) const { return (roles & role) != 0; }
};

// Every key, in the help text's order.
const std::vector<ConfigKey>& configKeys();

// The key named `name`, or nullptr.
const ConfigKey* findConfigKey(const std::string& name);

// A key's help line: its help and its unit.
std::string helpOf(const ConfigKey& key);

// Why `value` is not one of `key`'s values (invalidValue's "why"), or
// nothing. A number's check for a number key, a text's for a text key.
std::optional<std::string> numberProblem(const ConfigKey& key, double value);
std::optional<std::string> textProblem(const ConfigKey& key, const std::string& value);
// The same for any number of `kind` that `check` bounds (the analysis'
// options, the campaign's numbers).
std::optional<std::string> numberProblem(KeyKind kind, const KeyCheck& check, double value);

// Whether `text` holds a newline, tab or other control character (which
// an INI value, or an error message's line, cannot show).
bool holdsControlCharacter(const std::string& text);

// The setting that the run of `config` would need to read `key`, where it
// lacks it ("contact.damping_form = per_mass"), or nothing. A key missing
// from `config` is at its default.
std::optional<std::string> missingSetting(const std::string& key, const ConfigValues& config);

// Whether the run of `config` reads `key` for its numbers (kNumbers, in
// the phases the run has, under its setting). A key the table does not
// know (of another engine) counts as read, unless it is an output's or the
// grains' key.
bool runReadsKey(const std::string& key, const ConfigValues& config);

// Whether the run of `config` has no use for `key` at all, as a key given
// to it is then ignored (and said so): the generation's keys and the
// preparation's in a test from a packing file, the test's in a preparation
// alone. (A test continuing a run's preparation, grains.from_run, checks
// the preparation's keys against that run's instead.)
bool runIgnoresKey(const std::string& key, const ConfigValues& config);

// The kQuietAtDefault keys with their defaults' text.
ConfigValues quietKeyDefaults();

// How the configs of two runs differ as experiments: the keys that either
// run reads (and that are not the sample's) with different values, a key
// that one config lacks compared at its default; and the keys that one
// config has, the other lacks and the table does not know (an engine of
// another age), which cannot be compared.
struct KeyDifference {
  std::string key, first, second;
};
struct ExperimentComparison {
  std::vector<KeyDifference> differences;
  std::vector<std::string> not_comparable;
};
ExperimentComparison compareExperiments(const ConfigValues& first, const ConfigValues& second);

}  // namespace grainlog
