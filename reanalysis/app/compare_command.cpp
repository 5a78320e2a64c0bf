// `compare`: several logs side by side, each labelled by the config keys in
// which the logs differ (e.g. biaxial.dsigma1 = 1e-06 vs 5e-06): their
// macro curves (Figure 2), critical points, and l*_tau(Delta) curves.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "arguments.h"
#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/vocabulary/config_keys.h"
#include "multiscale_setup.h"
#include "output_paths.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze compare LOG|SUMMARY... --out DIR [--deltas LIST] [--no-multiscale]\n"
    "  Labels each log by the config keys in which the logs differ; writes DIR/compare_macro.csv\n"
    "  (the biaxial macro series), DIR/compare_summary.csv (tau_c or why there is none, I before it)\n"
    "  and DIR/compare_multiscale.csv (l*_tau and its null at each Delta, window T), and draws\n"
    "  DIR/compare.png. Each input is a run log or its summary (grainlog-reanalyze summarize).";

// Keys that name what a run computed or wrote (its output settings too:
// the macro interval moves the I rule), not where or how fast it ran.
bool describesTheRun(const std::string& key) {
  const ConfigKey* known = findConfigKey(key);
  return !known || !known->has(kHowItRuns);
}

std::map<std::string, std::string> configKeys(const std::string& ini) {
  std::map<std::string, std::string> keys = log::settingKeysInEffect(ini);
  for (auto it = keys.begin(); it != keys.end();) it = describesTheRun(it->first) ? std::next(it) : keys.erase(it);
  return keys;
}

// The value of `key` in `config` (configKeys: a key written only away from
// its default is there at it); a key the config lacks did not exist when
// its log was written (nullopt).
std::optional<std::string> valueIn(const std::map<std::string, std::string>& config, const std::string& key) {
  if (const auto it = config.find(key); it != config.end()) return it->second;
  return std::nullopt;
}

// Whether the logs that know `key` hold more than one value of it (a key
// newer than some logs has the behaviour they ran with at its default, so
// only the logs that name it tell).
bool differs(const std::vector<std::map<std::string, std::string>>& configs, const std::string& key) {
  std::set<std::string> values;
  for (const auto& c : configs)
    if (const std::optional<std::string> v = valueIn(c, key)) values.insert(*v);
  return values.size() > 1;
}

// "key=value, key=value" over the keys that differ between logs; the
// folder name when none does.
std::vector<std::string> labels(const std::vector<std::string>& dirs,
                                const std::vector<std::map<std::string, std::string>>& configs) {
  std::set<std::string> keys, differing;
  for (const auto& c : configs)
    for (const auto& entry : c) keys.insert(entry.first);
  for (const std::string& key : keys)
    if (differs(configs, key)) differing.insert(key);
  std::vector<std::string> out;
  for (size_t k = 0; k < dirs.size(); ++k) {
    std::string label;
    for (const std::string& key : differing)
      label += (label.empty() ? "" : " ") + key + "=" + valueIn(configs[k], key).value_or("(none)");
    out.push_back(label.empty() ? std::filesystem::path(dirs[k]).filename().string() : label);
  }
  return out;
}

std::string quotedCsv(const std::string& s) {
  return "\"" + s + "\"";
}

}  // namespace

namespace {

// compare's members differ on purpose: the same run twice is all it refuses.
EnsembleRules compareRules() {
  EnsembleRules rules;
  rules.same_experiment = false;
  return rules;
}

}  // namespace

int compareCommand(const Arguments& args) {
  po::options_description options("compare options");
  std::vector<std::string> inputs;
  std::string out;
  bool no_multiscale = false;
  SummarySettings settings;
  settings.deltas = "0.42,0.2,0.1,0.05,0.02,0.005";
  options.add_options()("logs", po::value<std::vector<std::string>>(&inputs)->required()->multitoken(),
                        "run logs or their summaries")("out", po::value<std::string>(&out)->required(),
                                                       "output folder")(
      "deltas", po::value<std::string>(&settings.deltas)->default_value(settings.deltas),
      "states of the l*_tau curves")("no-multiscale", po::bool_switch(&no_multiscale),
                                     "macro curves and critical points only");
  addMultiscaleOptions(options, settings.common);
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  const std::filesystem::path folder = outputs.folder(out);
  const std::vector<double> deltas =
      parseStates("delta:" + settings.deltas).values;  // refuse a bad list before any work
  checkSummarySettings(settings);
  // The curves are the collapse's stress-rate samples, at the critical
  // point that compare reports (--tau-c, or detected).
  Notes notes = notesOnStderr("compare");
  const std::vector<log::RunSummary> runs =
      loadSummaries(inputs, settings, no_multiscale ? kMacroSection : kMacroSection | kCrossoverSection,
                    compareRules(), notes);
  noteBuilds(notes, runs);

  std::vector<std::string> sources;
  std::vector<std::map<std::string, std::string>> configs;
  for (const log::RunSummary& run : runs) {
    sources.push_back(run.source);
    configs.push_back(configKeys(run.config_ini));
  }
  const std::vector<std::string> names = labels(sources, configs);

  std::ostringstream macro, summary, curves;
  macro << "label,log,step,tau,eps1,inertial_number,phi,z_star,sliding_fraction\n";
  summary << "label,log,grains,tau_c,critical_point,median_I_before_tau_c\n";
  curves << "label,log,delta,l_star,l_star_null\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    const log::RunSummary& run = runs[k];
    const std::string label = quotedCsv(names[k]), dir = quotedCsv(run.source);
    for (const MacroRow& m : run.macro)
      macro << label << ',' << dir << ',' << m.step << ',' << showNumber(m.tau) << ',' << showNumber(m.eps1) << ','
            << showNumber(m.inertial_number) << ',' << showNumber(m.phi) << ',' << showNumber(m.z_star) << ','
            << showNumber(m.sliding_fraction) << '\n';
    const bool critical = !std::isnan(run.tau_c);
    summary << label << ',' << dir << ',' << run.grains << ',' << (critical ? showNumber(run.tau_c) : "") << ','
            << quotedCsv(run.critical_point) << ','
            << (std::isnan(run.median_inertial_number_before_tau_c)
                    ? ""
                    : showNumber(run.median_inertial_number_before_tau_c))
            << '\n';
    if (no_multiscale || !critical) continue;
    for (const log::CrossoverSample& c : run.crossovers)
      if (c.study == log::CrossoverStudy::kStressRate &&
          std::find(deltas.begin(), deltas.end(), c.state) != deltas.end())
        curves << label << ',' << dir << ',' << showNumber(c.delta) << ',' << showNumber(c.l_star) << ','
               << showNumber(c.l_star_null) << '\n';
  }
  std::filesystem::create_directories(folder);
  writeOutputFile(folder / "compare_macro.csv", macro.str());
  writeOutputFile(folder / "compare_summary.csv", summary.str());
  writeOutputFile(folder / "compare_multiscale.csv", curves.str());
  runPlotScript("compare_figure", {out});
  std::printf("grainlog-reanalyze compare: %zu logs -> %s\n", runs.size(), out.c_str());
  for (size_t k = 0; k < runs.size(); ++k) std::printf("  %s: %s\n", runs[k].source.c_str(), names[k].c_str());
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
