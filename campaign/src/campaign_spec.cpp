#include "grainlog/campaign/campaign_spec.h"

#include <algorithm>
#include <boost/lexical_cast.hpp>
#include <boost/program_options.hpp>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include "grainlog/campaign/campaign_numbers.h"
#include "grainlog/vocabulary/assertions.h"
#include "grainlog/vocabulary/config_keys.h"
#include "grainlog/vocabulary/input_error.h"

namespace grainlog::campaign {

namespace po = boost::program_options;

namespace {

bool isPlainName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

template <typename T>
T parseValue(const std::string& key, const std::string& text, const char* kind) {
  try {
    return boost::lexical_cast<T>(text);
  } catch (const boost::bad_lexical_cast&) {
    throw InputError(invalidValue(key, text, std::string("not ") + kind));
  }
}

}  // namespace

double numberOf(const std::string& row, const std::string& key, const std::string& text) {
  const auto it = std::find_if(kCampaignNumbers.begin(), kCampaignNumbers.end(),
                               [&](const CampaignNumber& n) { return row == n.name; });
  GRAINLOG_ASSERT(it != kCampaignNumbers.end(), "every campaign number has its row");
  const double value = it->kind == KeyKind::kInteger ? static_cast<double>(parseValue<int64_t>(key, text, "an integer"))
                                                     : parseValue<double>(key, text, "a number");
  if (const std::optional<std::string> why = numberProblem(it->kind, it->check, value))
    throw InputError(invalidValue(key, text, *why));
  return value;
}

namespace {

// "group.NAME.key" -> (NAME, key); key may hold a dot (an engine section.key).
void addGroupEntry(std::vector<RunGroup>& groups, const std::string& full_key, const std::string& value) {
  const size_t dot = full_key.find('.', 6);
  if (dot == std::string::npos || dot == 6)
    throw InputError(invalidValue(full_key, value, "expected [group.NAME] then key = value"));
  const std::string name = full_key.substr(6, dot - 6);
  const std::string key = full_key.substr(dot + 1);
  if (!isPlainName(name))
    throw InputError(invalidValue("[group." + name + "]", name, "a group name is letters, digits, '_' and '-'"));
  auto group = std::find_if(groups.begin(), groups.end(), [&](const RunGroup& g) { return g.name == name; });
  if (group == groups.end()) group = groups.insert(groups.end(), RunGroup{name, 0, 0.0, 0, {}, {}});
  if (key == "grains") {
    group->grains = static_cast<int64_t>(numberOf("group.grains", full_key, value));
  } else if (key == "dsigma1") {
    group->dsigma1 = numberOf("group.dsigma1", full_key, value);
  } else if (key == "samples") {
    group->samples = static_cast<int64_t>(numberOf("group.samples", full_key, value));
  } else if (key == "prepared_by") {
    if (!isPlainName(value)) throw InputError(invalidValue(full_key, value, "the name of another group"));
    group->prepared_by = value;
  } else if (key.find('.') != std::string::npos) {
    if (key == "grains.from_run")
      throw InputError(invalidValue(full_key, value,
                                    "the campaign sets this key itself: prepared_by = GROUP continues the "
                                    "preparations of that group's runs"));
    if (const ConfigKey* engine_key = findConfigKey(key); engine_key && engine_key->has(kCampaignSets))
      throw InputError(invalidValue(full_key, value,
                                    "the campaign sets this key itself (use grains, dsigma1, "
                                    "samples, [campaign] first_seed and threads_per_run)"));
    group->overrides.emplace_back(key, value);
  } else {
    throw InputError(invalidValue(full_key, value,
                                  "unknown group key (grains, dsigma1, samples, prepared_by, or an engine "
                                  "key as section.key)"));
  }
}

// prepared_by: seed s of the group continues the preparation of seed s of
// another group of the same grains that prepares its own packings.
void checkPreparedBy(const std::vector<RunGroup>& groups, const RunGroup& g) {
  if (g.prepared_by.empty()) return;
  const std::string key = "group." + g.name + ".prepared_by";
  const auto source =
      std::find_if(groups.begin(), groups.end(), [&](const RunGroup& other) { return other.name == g.prepared_by; });
  if (source == groups.end() || &*source == &g)
    throw InputError(invalidValue(key, g.prepared_by, "names no other group of this file"));
  if (!source->prepared_by.empty())
    throw InputError(invalidValue(key, g.prepared_by, "that group continues the preparations of another itself"));
  if (source->grains != g.grains)
    throw InputError(invalidValue(key, g.prepared_by,
                                  "that group's runs have " + std::to_string(source->grains) + " grains, this one's " +
                                      std::to_string(g.grains)));
  if (source->samples < g.samples)
    throw InputError(invalidValue(key, g.prepared_by,
                                  "that group has " + std::to_string(source->samples) + " samples, fewer than the " +
                                      std::to_string(g.samples) + " whose preparations this one continues"));
}

}  // namespace

CampaignSpec parseCampaign(std::istream& in, const std::filesystem::path& campaign_dir) {
  po::options_description known;
  known.add_options()("campaign.name", po::value<std::string>())("campaign.base", po::value<std::string>())(
      "campaign.output", po::value<std::string>())("campaign.first_seed", po::value<std::string>())(
      "campaign.threads_per_run", po::value<std::string>())("campaign.summaries", po::value<std::string>())(
      "campaign.drop_snapshots", po::value<std::string>());
  po::parsed_options parsed(&known);
  try {
    parsed = po::parse_config_file(in, known, true);
  } catch (const po::error& e) {
    throw InputError(std::string("campaign file: ") + e.what());
  }
  CampaignSpec spec;
  std::map<std::string, std::string> seen;
  for (const po::option& o : parsed.options) {
    const std::string value = o.value.empty() ? std::string() : o.value.front();
    if (seen.count(o.string_key)) throw InputError(invalidValue(o.string_key, value, "given twice"));
    seen[o.string_key] = value;
    if (o.string_key.rfind("group.", 0) == 0) {
      addGroupEntry(spec.groups, o.string_key, value);
    } else if (o.string_key.rfind("slurm.", 0) == 0) {
      static const char* const allowed[] = {"time", "partition", "account", "qos", "mem"};
      const std::string key = o.string_key.substr(6);
      if (std::find(std::begin(allowed), std::end(allowed), key) == std::end(allowed))
        throw InputError(invalidValue(o.string_key, value, "not one of time, partition, account, qos, mem"));
      if (value.empty() || value.find_first_of(" \t\n'\"") != std::string::npos)
        throw InputError(invalidValue(o.string_key, value, "must be one word"));
      spec.slurm.emplace_back(key, value);
    } else if (o.string_key == "campaign.name") {
      if (!isPlainName(value)) throw InputError(invalidValue(o.string_key, value, "letters, digits, '_' and '-'"));
      spec.name = value;
    } else if (o.string_key == "campaign.base") {
      spec.base_config = campaign_dir / value;
    } else if (o.string_key == "campaign.output") {
      spec.output = value;
    } else if (o.string_key == "campaign.summaries") {
      if (value.empty()) throw InputError(invalidValue(o.string_key, value, "a folder"));
      spec.summaries = value;
    } else if (o.string_key == "campaign.drop_snapshots") {
      if (value != "true" && value != "false") throw InputError(invalidValue(o.string_key, value, "true or false"));
      spec.drop_snapshots = value == "true";
    } else if (o.string_key == "campaign.first_seed") {
      spec.first_seed = static_cast<int64_t>(numberOf("campaign.first_seed", o.string_key, value));
    } else if (o.string_key == "campaign.threads_per_run") {
      spec.threads_per_run = static_cast<int>(numberOf("campaign.threads_per_run", o.string_key, value));
    } else {
      throw InputError(invalidValue(o.string_key, value, "unknown key (sections: [campaign], [group.NAME], [slurm])"));
    }
  }
  if (spec.name.empty()) throw InputError(invalidValue("campaign.name", "", "required"));
  if (spec.base_config.empty()) throw InputError(invalidValue("campaign.base", "", "required"));
  if (!std::filesystem::is_regular_file(spec.base_config))
    throw InputError(invalidValue("campaign.base", spec.base_config.string(), "no such file"));
  if (spec.output.empty()) throw InputError(invalidValue("campaign.output", "", "required"));
  if (spec.drop_snapshots && spec.summaries.empty())
    throw InputError(invalidValue("campaign.drop_snapshots", "true", "needs campaign.summaries (what replaces them)"));
  if (spec.groups.empty()) throw InputError("campaign file: no [group.NAME] section: nothing to run");
  for (const RunGroup& g : spec.groups) {
    const std::string prefix = "group." + g.name + ".";
    if (g.grains == 0) throw InputError(invalidValue(prefix + "grains", "", "required"));
    if (g.dsigma1 == 0.0) throw InputError(invalidValue(prefix + "dsigma1", "", "required"));
    if (g.samples == 0) throw InputError(invalidValue(prefix + "samples", "", "required"));
    checkPreparedBy(spec.groups, g);
  }
  return spec;
}

CampaignSpec readCampaign(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(invalidValue("CAMPAIGN.ini", file.string(), "cannot be read"));
  return parseCampaign(in, file.parent_path());
}

}  // namespace grainlog::campaign
