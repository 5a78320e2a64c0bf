// `collapse`: the paper's critical analysis over an ensemble of logs or
// their summaries (CollapseStudy): the options, the tables and the plots.
#include <cstdio>
#include <filesystem>

#include "arguments.h"
#include "grainlog/reanalysis/ensembles/collapse_study.h"
#include "multiscale_setup.h"
#include "option_ranges.h"
#include "output_paths.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze collapse LOG|SUMMARY... --out DIR [--deltas LIST] [--strain-windows LIST] [--measure "
    "raw|ratio]\n"
    "                                  [--bootstrap B] [--seed S]\n"
    "  Fits l* = L^d / (Delta^nu L^d + C) over the logs' sizes for the stress rate (window T) and the\n"
    "  strain (window d eps_p), and l*_gamma = L^d / (xi^alpha L^d + C), xi = (d eps1 - d eps_p)/d eps_p,\n"
    "  at the smallest Delta; rho_tau(q) is the decay exponent of <tau-dot^q>(L) there (--q, default 1,2).\n"
    "  --measure ratio fits l*/l*_null (l* over its null model's, which also grows as the field is\n"
    "  averaged). A crossover that reached an end of its curve is a bound and is fitted as one (censored:\n"
    "  no cost while the model respects it). Errors: bootstrap over the logs of each size.\n"
    "  Each input is a run log or its summary (grainlog-reanalyze summarize); a summary serves the\n"
    "  multi-scale options it was made with, and any Delta or strain window it holds.\n"
    "  DIR/collapse_readings.csv reads eq. 2 three ways (censored; bounds taken as values; d held at 1) and\n"
    "  fits the power law l* = A Delta^-nu at each size over the Delta whose samples are all values.\n"
    "  Writes DIR/collapse_points.csv, DIR/collapse_fit.csv, DIR/collapse_readings.csv, DIR/collapse.png.";

constexpr double kPlastic = 1e-5;  // d eps_p

struct Study {
  std::string measure = "raw";
  int64_t bootstrap = 200;  // 0 to 100000 (option_ranges.h): an int once checked
  int64_t seed = 1;  // 0 or more (a negative one is refused, not wrapped)
};

}  // namespace

int collapseCommand(const Arguments& args) {
  po::options_description options("collapse options");
  std::vector<std::string> inputs;
  std::string out;
  Study study;
  SummarySettings settings;
  options.add_options()("logs", po::value<std::vector<std::string>>(&inputs)->required()->multitoken(),
                        "run logs or their summaries")("out", po::value<std::string>(&out)->required(),
                                                       "output folder")(
      "deltas", po::value<std::string>(&settings.deltas)->default_value(settings.deltas), "states, as Delta values")(
      "strain-windows", po::value<std::string>(&settings.strain_windows)->default_value(settings.strain_windows),
      "strain windows above d eps_p for eq. 3 (at the smallest Delta)")(
      "measure", po::value<std::string>(&study.measure)->default_value(study.measure),
      "raw (l*) or ratio (l*/l*_null)")("bootstrap", rangedValue("bootstrap", &study.bootstrap)->default_value(study.bootstrap),
                                        "bootstrap resamples")(
      "seed", rangedValue("seed", &study.seed)->default_value(study.seed), "bootstrap seed");
  addMultiscaleOptions(options, settings.common);
  EnsembleOptions ensemble;
  addEnsembleOptions(options, ensemble);
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  const std::filesystem::path folder = outputs.folder(out);
  CollapseRequest request;
  request.deltas = parseStates("delta:" + settings.deltas).values;
  request.measure = study.measure;
  for (const WindowRequest& w : parseStrainWindows(settings.strain_windows)) {
    if (!(w.size > kPlastic))
      throw std::invalid_argument("--strain-windows: " + w.text + " is not above d eps_p = 1e-5");
    request.xis.push_back((w.size - kPlastic) / kPlastic);
  }
  checkSummarySettings(settings);

  CollapseStudy collapse(request);
  Notes notes = notesOnStderr("collapse");
  const std::vector<log::RunSummary> members =
      loadSummaries(inputs, settings, kCrossoverSection | kStrainWindowUse, ensembleRules(ensemble), notes);
  noteBuilds(notes, members);
  for (const log::RunSummary& run : members) {
    if (!run.crossovers_done) {
      std::fprintf(stderr, "grainlog-reanalyze collapse: %s: skipped (%s)\n", run.source.c_str(),
                   run.crossovers_skipped.c_str());
      continue;
    }
    collapse.add(run);
  }
  if (collapse.logs() == 0) throw std::invalid_argument("no log could be analysed");

  const std::string points = collapse.pointsTable();
  const CollapseStudy::Tables fits = collapse.fitTables(static_cast<int>(study.bootstrap), static_cast<uint64_t>(study.seed));
  std::filesystem::create_directories(folder);
  writeOutputFile(folder / "collapse_points.csv", points);
  writeOutputFile(folder / "collapse_fit.csv", fits.fit);
  writeOutputFile(folder / "collapse_readings.csv", fits.readings);
  runPlotScript("collapse_figure", {out, study.measure});
  std::printf("grainlog-reanalyze collapse: %zu logs (measure %s) -> %s\n%s", collapse.logs(), study.measure.c_str(),
              out.c_str(), fits.fit.c_str());
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
