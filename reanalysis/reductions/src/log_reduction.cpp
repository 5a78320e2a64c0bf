// A log's summary as a whole: its macro section here, the others in
// crossover_reduction.cpp and overlap_reduction.cpp; and which summaries
// serve which settings.
#include "grainlog/reanalysis/reductions/log_reduction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/common/text_values.h"
#include "grainlog/vocabulary/assertions.h"
#include "grainlog/vocabulary/config_keys.h"

namespace grainlog::reanalysis {

namespace {

using Keys = std::map<std::string, std::string>;

// Per macro row, the slip onsets after the previous row up to this one
// (the first row: those up to it since the biaxial test began).
std::vector<int64_t> slipEventsPerRow(const std::vector<log::SlipEvent>& events, const std::vector<MacroRow>& macro) {
  std::vector<int64_t> counts(macro.size(), 0);
  if (macro.empty()) return counts;
  for (const log::SlipEvent& e : events) {
    const auto row = std::lower_bound(macro.begin(), macro.end(), e.step,
                                      [](const MacroRow& m, int64_t step) { return m.step < step; });
    if (row != macro.end()) ++counts[static_cast<size_t>(row - macro.begin())];
  }
  return counts;
}

// The macro series, the critical point (--tau-c, or detected) and the
// median inertial number before it.
void summarizeMacro(const MultiscaleSession& session, const MultiscaleOptions& common, log::RunSummary& s) {
  s.macro = session.timeline().macro();
  if (common.tau_c) {
    s.tau_c = *common.tau_c;  // the open log checked it lies in the test
    s.critical_point = "given (--tau-c)";
  } else if (session.tauC()) {
    s.tau_c = *session.tauC();
  } else {
    s.critical_point = session.missingTauC();
    std::replace(s.critical_point.begin(), s.critical_point.end(), ',', ';');
  }
  std::vector<double> before;
  for (const MacroRow& m : s.macro)
    if (std::isnan(s.tau_c) || m.tau < s.tau_c) before.push_back(m.inertial_number);
  std::sort(before.begin(), before.end());
  if (!before.empty()) s.median_inertial_number_before_tau_c = before[before.size() / 2];
}

using log::settingKeys;

const char* const kCommonKeys[] = {"q",         "tau-c",       "quasi-static-I", "null-seed", "smallest-box",
                                   "box-ratio", "fluctuations"};
const char* const kOverlapKeys[] = {"chi4-windows", "opened", "init-spacing", "count-to", "networks"};

// Settings that summaries made before them lack: those were made with the default.
const char* const kLaterKeys[] = {"count-to", "networks"};

std::string madeWith(const Keys& made, const std::string& key) {
  if (made.count(key)) return made.at(key);
  if (std::find(std::begin(kLaterKeys), std::end(kLaterKeys), key) == std::end(kLaterKeys)) return "?";
  const SummarySettings defaults;
  return settingKeys(settingsText(defaults)).at(key);
}

void requireSame(const std::string& file, const Keys& made, const Keys& asked, const std::string& key) {
  const std::string m = madeWith(made, key), a = asked.at(key);
  if (m != a)
    throw std::invalid_argument(file + ": summarized with " + key + " = " + m + ", but this analysis asks " + key +
                                " = " + a + "; summarize the log again with these settings, or give the log");
}

// Every item of the list `asked` (by its value) is in `made`.
template <typename Parse>
void requireSubset(const std::string& file, const Keys& made, const Keys& asked, const std::string& key, Parse parse) {
  const std::vector<double> have = parse(made.count(key) ? made.at(key) : "");
  for (double v : parse(asked.at(key)))
    if (std::find(have.begin(), have.end(), v) == have.end())
      throw std::invalid_argument(file + ": summarized with " + key + " = " + made.at(key) + ", which lacks " +
                                  showNumber(v) + " of this analysis's " + asked.at(key) +
                                  "; summarize the log again with these settings, or give the log");
}

std::vector<double> deltaValues(const std::string& text) {
  return text.empty() ? std::vector<double>{} : parseStates("delta:" + text).values;
}
std::vector<double> windowSizes(const std::string& text) {
  std::vector<double> sizes;
  if (!text.empty())
    for (const WindowRequest& w : parseStrainWindows(text)) sizes.push_back(w.size);
  return sizes;
}

void checkServes(const std::string& file, const log::RunSummary& s, const SummarySettings& requested, int sections) {
  const Keys made = settingKeys(s.options), asked = settingKeys(settingsText(requested));
  if (sections & (kMacroSection | kCrossoverSection))
    for (const char* key : kCommonKeys) requireSame(file, made, asked, key);
  if (sections & kCrossoverSection) {
    requireSubset(file, made, asked, "deltas", deltaValues);
  }
  if (sections & kStrainWindowUse) {
    requireSubset(file, made, asked, "strain-windows", windowSizes);
    const std::vector<double> have = deltaValues(made.count("deltas") ? made.at("deltas") : "");
    const std::vector<double> want = deltaValues(asked.at("deltas"));
    if (have.empty() || *std::min_element(have.begin(), have.end()) != *std::min_element(want.begin(), want.end()))
      throw std::invalid_argument(file + ": its strain windows are at the smallest of deltas = " +
                                  (made.count("deltas") ? made.at("deltas") : "?") +
                                  ", this analysis's at the smallest of " + asked.at("deltas") +
                                  "; summarize the log again with these settings, or give the log");
  }
  if (sections & kOverlapSection)
    for (const char* key : kOverlapKeys) requireSame(file, made, asked, key);
}

}  // namespace

void checkSummarySettings(const SummarySettings& v) {
  parseStates("delta:" + v.deltas);
  parseStrainWindows(v.strain_windows);
  const std::vector<WindowRequest> windows = parseStrainWindows(v.chi4_windows);
  for (size_t w = 1; w < windows.size(); ++w)
    if (!(windows[w].size > windows[w - 1].size))
      throw std::invalid_argument("--windows '" + v.chi4_windows + "': give the windows in ascending order");
  if (v.opened != "not-slid" && v.opened != "slid")
    throw std::invalid_argument("--opened '" + v.opened + "': not-slid or slid");
  if (v.count_to != "tau_c" && v.count_to != "end")
    throw std::invalid_argument("--count-to '" + v.count_to + "': tau_c or end");
  if (v.networks != "fn" && v.networks != "force")
    throw std::invalid_argument("--networks '" + v.networks + "': fn or force");
  GRAINLOG_ASSERT(v.init_spacing >= 0.0 && std::isfinite(v.init_spacing), "a checked --init-spacing");
  sweepRequest(v.common, FieldKind::kStressRate, "delta:" + v.deltas);  // the common options' checks
}

std::string settingsText(const SummarySettings& v) {
  std::ostringstream out;
  out << "q = " << v.common.q << "\ntau-c = " << (v.common.tau_c ? showNumber(*v.common.tau_c) : "detected")
      << "\nquasi-static-I = " << showNumber(v.common.quasi_static_inertial_number)
      << "\nnull-seed = " << v.common.null_seed << "\nsmallest-box = " << showNumber(v.common.ladder.smallest_box)
      << "\nbox-ratio = " << showNumber(v.common.ladder.ratio) << "\nfluctuations = " << v.common.fluctuations
      << "\ndeltas = " << v.deltas << "\nstrain-windows = " << v.strain_windows << "\nchi4-windows = " << v.chi4_windows
      << "\nopened = " << v.opened
      << "\ninit-spacing = " << (v.init_spacing > 0.0 ? showNumber(v.init_spacing) : "largest window")
      << "\ncount-to = " << v.count_to << "\nnetworks = " << v.networks << '\n';
  return out.str();
}

log::RunSummary summarizeLog(const std::string& dir, const SummarySettings& settings, int sections, Notes& notes) {
  // The log is opened, checked and its stream scanned once; the slip onsets
  // the counts per row and chi4 need are taken in that scan.
  std::vector<log::SlipEvent> events;
  const bool keep_events = (sections & (kSlipEventSection | kOverlapSection)) != 0;
  MultiscaleSession session(dir, settings.common, MissingTauC::kKept, notes, [&](const log::IntervalRecord& block) {
    if (keep_events) events.insert(events.end(), block.events.begin(), block.events.end());
  });
  const log::RunLogReader& reader = session.reader();
  log::RunSummary s;
  s.log_program_version = reader.header().program_version;
  s.source = dir;
  s.run_id = reader.header().run_id;
  s.config_ini = reader.header().config_ini;
  std::ifstream result(dir + "/result.ini");
  s.result_ini.assign(std::istreambuf_iterator<char>(result), std::istreambuf_iterator<char>());
  s.options = settingsText(settings);
  s.grains = static_cast<int64_t>(reader.header().radius.size());
  summarizeMacro(session, settings.common, s);
  if (sections & kSlipEventSection) s.slip_events = slipEventsPerRow(events, s.macro);
  if (sections & kCrossoverSection) summarizeCrossovers(session, settings, s, notes);
  if (sections & kOverlapSection) summarizeOverlaps(session, events, settings, s, notes);
  return s;
}

namespace {

// A config's keys as the experiment it describes: a key the engine writes
// only away from its default at that default where the config lacks it,
// and a biaxial test continuing another run's preparation (grains.from_run)
// as the prepare+biaxial run it is step for step.
Keys experimentKeys(const std::string& config_ini) {
  Keys keys = log::settingKeysInEffect(config_ini);
  if (!keys["grains.from_run"].empty()) keys["run.protocol"] = "prepare+biaxial";
  return keys;
}

// The members' configs may differ in their samples only (and the keys
// allowed): compareExperiments over the key table, a key that one config
// lacks (an engine older than the key, whose behaviour was the key's
// default) at its default. A key the table does not know, which one
// config lacks, cannot be compared, and is said so.
void requireSameExperiment(const std::vector<std::string>& inputs, const std::vector<log::RunSummary>& runs,
                           const EnsembleRules& rules, Notes& notes) {
  if (runs.empty()) return;
  std::vector<Keys> configs;
  for (const log::RunSummary& r : runs) configs.push_back(experimentKeys(r.config_ini));
  for (const std::string& key : rules.allow_mixed)
    if (!findConfigKey(key) &&
        std::none_of(configs.begin(), configs.end(), [&](const Keys& c) { return c.count(key) > 0; }))
      throw std::invalid_argument("--allow-mixed " + key +
                                  ": no member's config has this key (a key is section.key, as biaxial.dsigma1)");
  std::map<std::string, size_t> unmatched_sets;  // keys that cannot be compared -> members
  std::set<std::string> mixed;                   // allowed keys in which members do differ
  for (size_t k = 1; k < runs.size(); ++k) {
    const ExperimentComparison comparison = compareExperiments(configs.front(), configs[k]);
    std::string listed, unmatched;
    for (const KeyDifference& d : comparison.differences) {
      if (std::find(rules.allow_mixed.begin(), rules.allow_mixed.end(), d.key) != rules.allow_mixed.end()) {
        mixed.insert(d.key);
        continue;
      }
      listed += (listed.empty() ? "" : ", ") + d.key + " = " + d.first + " and " + d.second;
    }
    for (const std::string& key : comparison.not_comparable) unmatched += (unmatched.empty() ? "" : ", ") + key;
    if (!listed.empty())
      throw std::invalid_argument(inputs.front() + " and " + inputs[k] + " are different experiments (" + listed +
                                  "); pool them only if you mean to, with --allow-mixed KEY,...");
    if (!unmatched.empty()) ++unmatched_sets[unmatched];
  }
  std::string pooled;
  for (const std::string& key : mixed) pooled += (pooled.empty() ? "" : ", ") + key;
  if (!pooled.empty()) notes.add("note: pooled members that differ in " + pooled + " (--allow-mixed)");
  for (const auto& [keys, members] : unmatched_sets)
    notes.add("note: " + std::to_string(members) + " members and " + inputs.front() +
              " differ in which keys their configs have (" + keys + ": engines of different ages), not compared");
}

struct SeenRun {
  std::string input;
  std::string id;  // its run id, empty where it cannot tell runs apart
  bool continued;  // it continues another run's preparation
};

// A config's run identity (log::runIdentity) as the experiment it
// describes: a continued run's reads as the prepare+biaxial run it is, and
// the folder it continued is not part of it.
struct Experiment {
  std::string identity;
  bool continued;
};
Experiment experimentOf(const std::string& config_ini) {
  Keys keys = experimentKeys(config_ini);
  const bool continued = !keys["grains.from_run"].empty();
  keys.erase("grains.from_run");
  return {log::runIdentityOfKeys(keys), continued};
}

}  // namespace

namespace {

bool isDirtyBuild(const std::string& version) {
  const std::string mark = "-dirty";
  return version.size() >= mark.size() && version.compare(version.size() - mark.size(), mark.size(), mark) == 0;
}

void refuseDirtyBuild(const std::string& input, const log::RunSummary& member, const std::string& own_build) {
  for (const auto& [who, version] : {std::pair<const char*, const std::string&>{"its run", member.log_program_version},
                                     {"its summary", member.program_version}})
    if (isDirtyBuild(version) && version != own_build)
      throw std::invalid_argument(input + ": " + who + " was made by a build of an uncommitted tree (" + version +
                                  "), whose numbers git cannot rebuild; give --allow-dirty to pool it");
}

// "A (3 members), B (1 member)" for the distinct values of one build field.
std::string countedBuilds(const std::vector<log::RunSummary>& members, std::string log::RunSummary::*field) {
  std::map<std::string, size_t> counts;
  for (const log::RunSummary& m : members) ++counts[m.*field];
  if (counts.size() < 2) return "";
  std::string text;
  for (const auto& [version, n] : counts)
    text += (text.empty() ? "" : ", ") + (version.empty() ? std::string("(none: a log read in place)") : version) +
            " (" + std::to_string(n) + (n == 1 ? " member)" : " members)");
  return text;
}

}  // namespace

std::string buildsNote(const std::vector<log::RunSummary>& members) {
  const std::string engines = countedBuilds(members, &log::RunSummary::log_program_version);
  const std::string summarizers = countedBuilds(members, &log::RunSummary::program_version);
  std::string note;
  if (!engines.empty()) note = "the members' runs come from different engine builds: " + engines;
  if (!summarizers.empty())
    note += (note.empty() ? "the members" : "; they") + std::string(" were summarized by different builds: ") +
            summarizers;
  return note;
}

std::vector<log::RunSummary> loadSummaries(const std::vector<std::string>& inputs, const SummarySettings& requested,
                                           int sections, const EnsembleRules& rules, Notes& notes) {
  std::vector<log::RunSummary> out;
  // experiment identity -> the inputs that gave it
  std::map<std::string, std::vector<SeenRun>> seen;
  std::map<std::string, std::string> run_ids, macro_series;  // id or digest -> the input that gave it
  for (const std::string& input : inputs) {
    if (std::filesystem::path(input).filename().string().find(".tmp-") != std::string::npos)
      throw std::invalid_argument(input + ": the temporary of an interrupted write, not a summary; remove it");
    if (!std::filesystem::exists(input)) throw std::invalid_argument(input + ": no such file or directory");
    if (std::filesystem::is_regular_file(input) && !log::looksLikeRunSummary(input))
      throw log::FormatError(input + ": not an HDF5 file: neither a run summary nor a run log (a run's folder)");
    if (!log::looksLikeRunSummary(input)) {
      out.push_back(summarizeLog(input, requested, sections | kMacroSection, notes));  // the macro series: its content
    } else {
      out.push_back(log::readRunSummary(input));
      checkServes(input, out.back(), requested, sections);
      if (out.back().result_ini.empty() && !requested.common.allow_unfinished)
        throw std::invalid_argument(input +
                                    ": the summary of an unfinished run (its log had no result.ini); give "
                                    "--allow-unfinished to pool what it holds");
    }
    if (rules.same_experiment && !rules.allow_dirty) refuseDirtyBuild(input, out.back(), rules.own_build);
    // Two ids tell apart runs of one config on different grains (a packing
    // file that changed). A continued run's id hashes the folder it
    // continued, so it tells nothing apart from a run of another config:
    // there, as without both ids, the experiment decides.
    const auto [identity, continued] = experimentOf(out.back().config_ini);
    const std::string id = continued ? "" : out.back().run_id;
    auto& same_experiment = seen[identity];
    for (const SeenRun& other : same_experiment) {
      if (!id.empty() && !other.id.empty() && id != other.id) continue;
      const std::string why = !id.empty() && !other.id.empty() ? "run id " + id
                              : continued || other.continued
                                  ? "one packing and one test, one of them continuing a preparation"
                                  : "the same config but for its output";
      throw std::invalid_argument(input + " and " + other.input + " are the same run (" + why +
                                  "): it would count twice");
    }
    same_experiment.push_back({input, id, continued});
    // One id is one run whatever the configs say (two tests of one packing
    // file under seeds they do not read have one).
    if (!out.back().run_id.empty()) {
      const auto [other, fresh] = run_ids.emplace(out.back().run_id, input);
      if (!fresh)
        throw std::invalid_argument(input + " and " + other->second + " are the same run (run id " +
                                    out.back().run_id + "): it would count twice");
    }
    // Whatever its id and config say, one macro series bit for bit is one
    // run (a copy with an edited id; one packing under two unused seeds).
    if (const std::string digest = log::macroSeriesDigest(out.back().macro); !digest.empty()) {
      const auto [other, fresh] = macro_series.emplace(digest, input);
      if (!fresh)
        throw std::invalid_argument(input + " and " + other->second +
                                    " are the same run (the same macro series, bit for bit): it would count twice");
    }
  }
  if (rules.same_experiment) requireSameExperiment(inputs, out, rules, notes);
  return out;
}

}  // namespace grainlog::reanalysis
