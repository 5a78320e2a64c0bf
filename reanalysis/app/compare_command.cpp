// `compare`: several logs side by side, each labelled by the config keys in
// which the logs differ (e.g. biaxial.dsigma1 = 1e-06 vs 5e-06): their
// macro curves (Figure 2), critical points, and l*_tau(Delta) curves.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "arguments.h"
#include "grainlog/log_format/run_log.h"
#include "multiscale_setup.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze compare LOG... --out DIR [--deltas LIST] [--no-multiscale]\n"
    "  Labels each log by the config keys in which the logs differ; writes DIR/compare_macro.csv\n"
    "  (the biaxial macro series), DIR/compare_summary.csv (tau_c or why there is none, I before it)\n"
    "  and DIR/compare_multiscale.csv (l*_tau and its null at each Delta, window T), and draws\n"
    "  DIR/compare.png.";

// Keys that name where or how fast a run was computed, not what it computed.
bool describesTheRun(const std::string& key) {
  return key != "output.dir" && key != "run.threads" && key != "run.max_steps";
}

std::map<std::string, std::string> configKeys(const std::string& ini) {
  std::istringstream in(ini);
  po::options_description none;
  std::map<std::string, std::string> keys;
  for (const po::option& o : po::parse_config_file(in, none, true).options)
    if (describesTheRun(o.string_key)) keys[o.string_key] = o.value.empty() ? "" : o.value.front();
  return keys;
}

// "key=value, key=value" over the keys that differ between logs; the folder
// name when none does.
std::vector<std::string> labels(const std::vector<std::string>& dirs,
                                const std::vector<std::map<std::string, std::string>>& configs) {
  std::set<std::string> differing;
  for (const auto& [key, value] : configs.front())
    for (const auto& c : configs)
      if (!c.count(key) || c.at(key) != value) differing.insert(key);
  std::vector<std::string> out;
  for (size_t k = 0; k < dirs.size(); ++k) {
    std::string label;
    for (const std::string& key : differing)
      label += (label.empty() ? "" : " ") + key + "=" + (configs[k].count(key) ? configs[k].at(key) : "?");
    out.push_back(label.empty() ? std::filesystem::path(dirs[k]).filename().string() : label);
  }
  return out;
}

std::string quotedCsv(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

int compareCommand(const Arguments& args) {
  po::options_description options("compare options");
  std::vector<std::string> logs;
  std::string out, deltas = "0.42,0.2,0.1,0.05,0.02,0.005";
  bool no_multiscale = false;
  MultiscaleOptions common;
  options.add_options()("logs", po::value<std::vector<std::string>>(&logs)->required()->multitoken(), "run logs")(
      "out", po::value<std::string>(&out)->required(), "output folder")(
      "deltas", po::value<std::string>(&deltas)->default_value(deltas), "states of the l*_tau curves")(
      "no-multiscale", po::bool_switch(&no_multiscale), "macro curves and critical points only");
  addMultiscaleOptions(options, common);
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  parseStates("delta:" + deltas);  // refuse a bad list before any work

  std::vector<std::map<std::string, std::string>> configs;
  for (const std::string& dir : logs) {
    requireFinishedRun(dir);
    configs.push_back(configKeys(log::RunLogReader(dir).header().config_ini));
  }
  const std::vector<std::string> names = labels(logs, configs);

  std::filesystem::create_directories(out);
  std::ofstream macro(std::filesystem::path(out) / "compare_macro.csv");
  std::ofstream summary(std::filesystem::path(out) / "compare_summary.csv");
  std::ofstream curves(std::filesystem::path(out) / "compare_multiscale.csv");
  macro << "label,log,step,tau,eps1,inertial_number,phi,z_star,sliding_fraction\n";
  summary << "label,log,grains,tau_c,critical_point,median_I_before_tau_c\n";
  curves << "label,log,delta,l_star,l_star_null\n";
  for (size_t k = 0; k < logs.size(); ++k) {
    const std::string label = quotedCsv(names[k]), dir = quotedCsv(logs[k]);
    const log::RunLogReader reader(logs[k]);
    const RunTimeline timeline(reader);
    for (const log::MacroRecord& m : timeline.macro())
      macro << label << ',' << dir << ',' << m.step << ',' << showNumber(m.tau) << ',' << showNumber(m.eps1) << ','
            << showNumber(m.inertial_number) << ',' << showNumber(m.phi) << ',' << showNumber(m.z_star) << ','
            << showNumber(m.sliding_fraction) << '\n';
    std::optional<double> tau_c;
    std::string why = "yes";
    try {
      tau_c = detectCriticalTau(timeline.macro(), common.quasi_static_inertial_number);
    } catch (const std::runtime_error& e) {
      why = e.what();
      std::replace(why.begin(), why.end(), ',', ';');
    }
    std::vector<double> before;
    for (const log::MacroRecord& m : timeline.macro())
      if (!tau_c || m.tau < *tau_c) before.push_back(m.inertial_number);
    std::sort(before.begin(), before.end());
    summary << label << ',' << dir << ',' << reader.header().radius.size() << ','
            << (tau_c ? showNumber(*tau_c) : "") << ',' << quotedCsv(why) << ','
            << (before.empty() ? "" : showNumber(before[before.size() / 2])) << '\n';
    if (no_multiscale || !tau_c) continue;
    MultiscaleOptions with_tau_c = common;
    with_tau_c.tau_c = *tau_c;
    MultiscaleSession session(logs[k], with_tau_c, true);
    SweepRequest request = sweepRequest(with_tau_c, FieldKind::kStressRate, "delta:" + deltas);
    request.q = {1.0};
    request.windows = session.parseWindows(FieldKind::kStressRate, "1T");
    const SweepResult result = runSweep(session.timeline(), session.cache(), request, session.tauC());
    for (size_t c = 0; c + 1 < result.curves.size(); c += 2)
      curves << label << ',' << dir << ',' << showNumber(result.curves[c].delta) << ','
             << showNumber(result.curves[c].crossover[0].l_star) << ','
             << showNumber(result.curves[c + 1].crossover[0].l_star) << '\n';
  }
  macro.close();
  summary.close();
  curves.close();
  runPlotScript("compare_figure.py", {out});
  std::printf("grainlog-reanalyze compare: %zu logs -> %s\n", logs.size(), out.c_str());
  for (size_t k = 0; k < logs.size(); ++k) std::printf("  %s: %s\n", logs[k].c_str(), names[k].c_str());
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
