#include "grainlog/campaign/config_drift.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>

#include "grainlog/log_format/run_id.h"
#include "grainlog/vocabulary/config_keys.h"
#include "grainlog/vocabulary/input_error.h"

namespace grainlog::campaign {

namespace fs = std::filesystem;

namespace {

using Keys = std::map<std::string, std::string>;

// "section.key" -> value of an INI file, every key kept.
Keys iniKeys(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read it");
  return log::settingKeys(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

bool sameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char *end_a = nullptr, *end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  return end_a != a.c_str() && *end_a == '\0' && end_b != b.c_str() && *end_b == '\0' && x == y;
}

// A key whose change makes another run: one the run reads
// (vocabulary/config_keys.h), or one of the grains' keys that say which
// grains it starts from (kGrainSource: the run id holds the state they
// make) and that the run uses.
bool makesAnotherRun(const std::string& key, const Keys& planned) {
  if (const ConfigKey* known = findConfigKey(key); known && known->has(kGrainSource))
    return !runIgnoresKey(key, planned);
  return runReadsKey(key, planned);
}

// A packing file may be named relative to the base config's folder in the
// plan and as the engine resolved it in run.ini: the same file by name.
bool sameSetting(const std::string& key, const std::string& logged, const std::string& planned) {
  if (key == "grains.from_file") return fs::path(logged).filename() == fs::path(planned).filename();
  return sameValue(logged, planned);
}

}  // namespace

std::vector<ConfigDrift> configDrift(const CampaignSpec& spec, const PlannedRun& run) {
  const fs::path logged_ini = run.dir / "run.ini";
  if (!fs::exists(logged_ini)) return {};
  Keys planned = iniKeys(spec.base_config);
  planned["grains.count"] = std::to_string(run.group->grains);
  planned["grains.seed"] = std::to_string(run.seed);
  planned["biaxial.dsigma1"] = formatNumber(run.group->dsigma1);
  for (const EngineOverride& o : run.group->overrides) planned[o.first] = o.second;
  const Keys logged = iniKeys(logged_ini);
  // A run that continued its source's preparation (prepared_by) ran the
  // biaxial test alone, the one its own preparation would have led to.
  const bool continued = logged.count("grains.from_run") > 0;
  std::vector<ConfigDrift> drift;
  for (const auto& [key, value] : planned) {
    if (!makesAnotherRun(key, planned) || (continued && key == "run.protocol")) continue;
    const auto it = logged.find(key);
    const std::string was = it == logged.end() ? "(absent)" : it->second;
    if (!sameSetting(key, was, value)) drift.push_back({key, value, was});
  }
  return drift;
}

std::string describeDrift(const std::vector<ConfigDrift>& drift) {
  std::string text;
  for (const ConfigDrift& d : drift)
    text +=
        (text.empty() ? "" : "; ") + d.key + " = " + d.logged + " in the log, " + d.planned + " in the campaign file";
  return text;
}

}  // namespace grainlog::campaign
