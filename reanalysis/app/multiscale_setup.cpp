#include "multiscale_setup.h"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "grainlog/reanalysis/common/text_values.h"
#include "grainlog_version.h"  // generated at build time: cmake/git_version.cmake
#include "option_ranges.h"
#include "output_paths.h"

namespace grainlog::reanalysis::app {

void addMultiscaleOptions(po::options_description& options, MultiscaleOptions& v) {
  options.add_options()("q", po::value<std::string>(&v.q)->default_value(v.q), "moments <x^q>, a list")(
      "tau-c", po::value<double>()->notifier([&v](double x) {
        requireInRange("tau-c", x);
        v.tau_c = x;
      }),
      "tau_c / sigma3 (default: detected from the macro series)")(
      "quasi-static-I", rangedValue("quasi-static-I", &v.quasi_static_inertial_number)->default_value(1e-4),
      "the detector's quasi-static range, I below this")(
      "null-seed",
      po::value<int64_t>()->default_value(1)->notifier([&v](int64_t seed) {
        requireInRange("null-seed", static_cast<double>(seed));
        v.null_seed = static_cast<uint64_t>(seed);
      }),
      "seed of the null model's permutations")(
      "smallest-box", rangedValue("smallest-box", &v.ladder.smallest_box)->default_value(v.ladder.smallest_box),
      "smallest box side, in Dmax")("box-ratio", rangedValue("box-ratio", &v.ladder.ratio)->default_value(v.ladder.ratio),
                                    "ratio of successive box sides (> 1)")(
      "fluctuations", po::bool_switch(&v.fluctuations),
      "analyse the field less the cell's mean (fields named *-fluctuation)")(
      "allow-unfinished", po::bool_switch(&v.allow_unfinished),
      "analyse a run without an outcome (killed or failed: no result.ini), or a summary of one");
}

void addSummaryOptions(po::options_description& options, SummarySettings& v) {
  options.add_options()("deltas", po::value<std::string>(&v.deltas)->default_value(v.deltas),
                        "the collapse's states, as Delta values")(
      "strain-windows", po::value<std::string>(&v.strain_windows)->default_value(v.strain_windows),
      "strain windows above d eps_p for eq. 3 (at the smallest Delta)")(
      "chi4-windows", po::value<std::string>(&v.chi4_windows)->default_value(v.chi4_windows),
      "chi4's d eps1 list, ascending");
  addChi4CountOptions(options, v);
  addMultiscaleOptions(options, v.common);
}

void addEnsembleOptions(po::options_description& options, EnsembleOptions& values) {
  options.add_options()("allow-mixed",
                        po::value<std::string>()->notifier([&values](const std::string& keys) {
                          values.allow_mixed = keys;
                        }),
                        "pool members whose configs differ in these keys (a list such as biaxial.dsigma1,contact.mu)")(
      "allow-dirty", po::bool_switch(&values.allow_dirty),
      "pool members whose run or summary was made by a build of an uncommitted tree (version ending -dirty)");
}

EnsembleRules ensembleRules(const EnsembleOptions& values) {
  EnsembleRules rules;
  if (values.allow_mixed) rules.allow_mixed = splitList(*values.allow_mixed, "--allow-mixed");
  rules.allow_dirty = values.allow_dirty;
  rules.own_build = std::string("grainlog ") + GRAINLOG_VERSION;
  return rules;
}

Notes notesOnStderr(const char* command) {
  return Notes([command](const std::string& line) {
    std::fprintf(stderr, "grainlog-reanalyze %s: %s\n", command, line.c_str());
  });
}

void noteBuilds(Notes& notes, const std::vector<log::RunSummary>& members) {
  if (const std::string note = buildsNote(members); !note.empty()) notes.add("note: " + note);
}

void addChi4CountOptions(po::options_description& options, SummarySettings& v) {
  options.add_options()("init-spacing", rangedValue("init-spacing", &v.init_spacing),
                        "chi4: eps1 between initial snapshots (default: the largest window)")(
      "opened", po::value<std::string>(&v.opened)->default_value(v.opened),
      "chi4: a contact that opens in the window: not-slid (w = 1) or slid (w = 0)")(
      "count-to", po::value<std::string>(&v.count_to)->default_value(v.count_to),
      "chi4: the never-slid count from eps1_init ends at tau_c, or at the end of the run (end)")(
      "networks", po::value<std::string>(&v.networks)->default_value(v.networks),
      "chi4: the major network has fn above the mean (fn, the paper's) or |f| above the mean (force)");
}

void writeTable(const std::string& path, const char* header, const SweepResult& result,
                void (*rows)(std::ostream&, const Curve&)) {
  std::ostringstream text;
  text << header << '\n';
  for (const Curve& c : result.curves) rows(text, c);
  if (path.empty() || path == "-") {
    std::cout << text.str();
    return;
  }
  writeOutputFile(path, text.str());
}

}  // namespace grainlog::reanalysis::app
