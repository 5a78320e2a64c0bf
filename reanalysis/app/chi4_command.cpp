// `chi4`: the self-overlap Q and the four-point susceptibility chi4 of the
// contact network over an ensemble of logs (paper, Figure 6). Reads the
// slip-onset streams and the snapshots at eps1_init only (and, with
// --opened slid, the last snapshot before each window's end).
#include <cstdio>
#include <filesystem>
#include <map>

#include "arguments.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/ensembles/chi4_ensemble.h"
#include "grainlog/reanalysis/timeline/run_timeline.h"
#include "grainlog/reanalysis/common/text_values.h"
#include "grainlog/reanalysis/timeline/window_selection.h"
#include "multiscale_setup.h"
#include "output_paths.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze chi4 LOG|SUMMARY... --out DIR [--windows LIST] [--init-spacing D] [--opened "
    "not-slid|slid]\n"
    "                               [--count-to tau_c|end] [--networks fn|force] [--deltas LIST]\n"
    "  From snapshots at eps1_init in the quasi-static region (tau < tau_c, the whole window before it),\n"
    "  spaced by at least D in eps1 (default: the largest window), the contacts not sliding there;\n"
    "  Q(d eps1) = fraction with no slip onset in the window, over all (log, eps1_init) samples:\n"
    "  <Q>, chi4 = <Nc> var(Q), for all contacts and the major (fn > mean) and minor networks, two ways:\n"
    "  by Delta (the paper's: at each initial state Delta of --deltas, each log's snapshot nearest to it\n"
    "  within a factor 1.25, var Q from sample to sample, then averaged over the Deltas served by two\n"
    "  logs or more) and pooled over every (log, eps1_init) sample.\n"
    "  A contact that opens in the window without sliding keeps w = 1 (not slid); --opened slid counts\n"
    "  it as slid (w = 0), judged from the last snapshot before the window's end.\n"
    "  Writes DIR/chi4.csv (pooled), DIR/chi4_by_delta.csv, DIR/chi4_summary.csv (for both: beta and\n"
    "  d eps_p from a power law turning into a plateau, the fractions never slid from eps1_init to tau_c\n"
    "  and to the end of the run, and slid by d eps_p, with bootstrap errors over the logs) and\n"
    "  DIR/fig6_chi4.png. Logs of different grain counts are never pooled: each size\n"
    "  goes to DIR/grains_N. Each input is a run log or its summary (grainlog-reanalyze summarize),\n"
    "  which serves the windows, --init-spacing, --opened, --count-to and --networks it was made with.\n"
    "  --count-to end counts the never-slid fraction to the end of the run instead of tau_c (the\n"
    "  column keeps its name); --networks force splits the networks by |f| = sqrt(fn^2 + ft^2).";

struct Chi4Options {
  std::vector<std::string> inputs;
  std::string out;
  SummarySettings settings;
};

// chi4.csv, chi4_summary.csv and Figure 6 of one ensemble in `out`.
void writeChi4(const Chi4Ensemble& ensemble, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  writeOutputFile(out / "chi4.csv", ensemble.table());
  writeOutputFile(out / "chi4_by_delta.csv", ensemble.byDeltaTable());
  const std::string summary = ensemble.summaryTable();
  writeOutputFile(out / "chi4_summary.csv", summary);
  runPlotScript("chi4_figure", {(out / "chi4.csv").string(), (out / "chi4_by_delta.csv").string(),
                                (out / "chi4_summary.csv").string(), (out / "fig6_chi4.png").string()});
  std::fputs(summary.c_str(), stdout);
}

}  // namespace

int chi4Command(const Arguments& args) {
  po::options_description options("chi4 options");
  Chi4Options o;
  SummarySettings& settings = o.settings;
  options.add_options()("logs", po::value<std::vector<std::string>>(&o.inputs)->required()->multitoken(),
                        "run logs or their summaries")("out", po::value<std::string>(&o.out)->required(),
                                                       "output folder")(
      "windows", po::value<std::string>(&settings.chi4_windows)->default_value(settings.chi4_windows),
      "d eps1 list (1e-6 or multiples of d eps_p = 1e-5 like 2p), ascending")(
      "deltas", po::value<std::string>(&settings.deltas)->default_value(settings.deltas),
      "initial states of the by-Delta chi4, as Delta values");
  addChi4CountOptions(options, settings);
  EnsembleOptions ensemble;
  addEnsembleOptions(options, ensemble);
  options.add_options()("allow-unfinished", po::bool_switch(&settings.common.allow_unfinished),
                        "pool runs without an outcome (killed or failed: no result.ini), or their summaries");
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  outputs.folder(o.out);
  if (vm.count("init-spacing") && !(settings.init_spacing > 0.0))
    throw std::invalid_argument("--init-spacing " + showNumber(settings.init_spacing) + " must be positive");
  checkSummarySettings(settings);
  const std::vector<WindowRequest> windows = parseStrainWindows(settings.chi4_windows);
  const std::vector<double> deltas = parseStates("delta:" + settings.deltas).values;

  // Samples of different sizes are never pooled: var Q would then hold the
  // spread of Nc between sizes. One size writes to DIR; several, to
  // DIR/grains_N each.
  std::map<size_t, std::vector<log::RunSummary>> by_size;
  Notes notes = notesOnStderr("chi4");
  std::vector<log::RunSummary> members =
      loadSummaries(o.inputs, settings, kOverlapSection, ensembleRules(ensemble), notes);
  noteBuilds(notes, members);
  for (log::RunSummary& run : members) by_size[static_cast<size_t>(run.grains)].push_back(std::move(run));
  std::vector<double> window_sizes;
  for (const WindowRequest& w : windows) window_sizes.push_back(w.size);
  for (const auto& [grains, runs] : by_size) {
    Chi4Ensemble chi4(window_sizes, deltas);
    for (const log::RunSummary& run : runs) chi4.add(run);
    if (chi4.samples() == 0)
      throw std::invalid_argument("no log of " + std::to_string(grains) +
                                  " grains gave an initial snapshot in its quasi-static region");
    const std::filesystem::path out = by_size.size() == 1
                                          ? std::filesystem::path(o.out)
                                          : std::filesystem::path(o.out) / ("grains_" + std::to_string(grains));
    writeChi4(chi4, out);
    std::printf("grainlog-reanalyze chi4: %zu samples from %zu logs of %zu grains -> %s\n", chi4.samples(),
                runs.size(), grains, out.string().c_str());
  }
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
