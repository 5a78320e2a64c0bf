// `collapse`: the paper's critical analysis over an ensemble of logs. Per
// log, l* at each Delta (stress rate over T, strain over d eps_p) and at
// each strain window near tau_c; then, over the logs, the finite-size
// collapse (eq. 2: nu, C, d) for both fields, the strain-window collapse
// (eq. 3: alpha), rho_tau of <tau-dot> ~ L^-rho at the smallest Delta, with
// bootstrap errors over samples; tables and the collapse plots.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "arguments.h"
#include "grainlog/reanalysis/collapse_fit.h"
#include "multiscale_setup.h"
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
    "  Writes DIR/collapse_points.csv, DIR/collapse_fit.csv, DIR/collapse.png.";

constexpr double kPlastic = 1e-5;  // d eps_p

struct Study {
  std::string measure = "raw";
  int bootstrap = 200;
  uint64_t seed = 1;
};

// One fit's input: a curve per log (with its grain count), and the rows
// of collapse_points.csv.
struct FitInput {
  std::vector<SampleCurve> curves;
  std::vector<size_t> grains;
  std::ostringstream rows;
};

// Samples of one N have cells of slightly different sides; the collapse
// takes them as one size, their mean L.
void poolSizesByGrainCount(FitInput& in) {
  std::map<size_t, std::pair<double, int>> sum;
  for (size_t k = 0; k < in.curves.size(); ++k) {
    sum[in.grains[k]].first += in.curves[k].size;
    sum[in.grains[k]].second += 1;
  }
  for (size_t k = 0; k < in.curves.size(); ++k) in.curves[k].size = sum[in.grains[k]].first / sum[in.grains[k]].second;
}

// The requested value nearest (in log) to the one a snapshot served.
double nearestRequested(const std::vector<double>& requested, double served) {
  double best = requested.front();
  for (double r : requested)
    if (std::fabs(std::log(r / served)) < std::fabs(std::log(best / served))) best = r;
  return best;
}

double measureOf(const log::CrossoverSample& c, const std::string& measure) {
  if (measure == "raw") return c.l_star;
  return c.l_star_null > 0.0 ? c.l_star / c.l_star_null : 0.0;
}

// What the measure is: l* bounded below makes l*/l*_null bounded below,
// l*_null bounded below makes it bounded above; bounds of both kinds at once
// leave nothing known (l* = 0: left out of the fit).
struct Measure {
  double value = 0.0;
  CrossoverBound bound = CrossoverBound::kValue;
};

Measure boundedMeasure(const log::CrossoverSample& c, const std::string& measure) {
  Measure m{measureOf(c, measure), static_cast<CrossoverBound>(c.bound)};
  if (measure == "raw") return m;
  const auto b = static_cast<CrossoverBound>(c.bound), b0 = static_cast<CrossoverBound>(c.bound_null);
  const bool lower = b == CrossoverBound::kLower || b0 == CrossoverBound::kUpper;
  const bool upper = b == CrossoverBound::kUpper || b0 == CrossoverBound::kLower;
  m.bound = lower ? CrossoverBound::kLower : upper ? CrossoverBound::kUpper : CrossoverBound::kValue;
  if (lower && upper) m.value = 0.0;
  return m;
}

bool contains(const std::vector<double>& list, double value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

// One log's samples of one study as a SampleCurve, over the requested
// states and strain windows only (a summary may hold more). The control is
// the requested Delta nearest to the one served, or xi.
void addCurve(FitInput& in, const char* fit, const log::RunSummary& run, log::CrossoverStudy study,
              const std::vector<double>& deltas, const std::vector<double>& xis, const std::string& measure) {
  const bool windows = study == log::CrossoverStudy::kStrainWindow;
  const double smallest = *std::min_element(deltas.begin(), deltas.end());
  SampleCurve sample;
  for (const log::CrossoverSample& c : run.crossovers) {
    if (c.study != study) continue;
    if (windows ? !(c.state == smallest && contains(xis, c.xi)) : !contains(deltas, c.state)) continue;
    const double control = windows ? c.xi : nearestRequested(deltas, c.delta);
    sample.size = c.size;
    const Measure m = boundedMeasure(c, measure);
    sample.control.push_back(control);
    sample.l_star.push_back(m.value);
    sample.bound.push_back(m.bound);
    in.rows << fit << ',' << run.source << ',' << run.grains << ',' << showNumber(sample.size) << ','
            << showNumber(control) << ',' << showNumber(c.l_star) << ',' << showNumber(c.l_star_null) << ','
            << showNumber(m.value) << ',' << showNumber(c.decay_exponent) << ',' << boundName(m.bound) << '\n';
  }
  if (!sample.control.empty()) {
    in.curves.push_back(sample);
    in.grains.push_back(static_cast<size_t>(run.grains));
  }
}

std::string fitRows(const std::string& fit, const std::string& exponent_name, const CollapseEstimate& e, size_t logs,
                    size_t sizes, double fixed_d) {
  std::ostringstream out;
  const auto row = [&](const char* name, double value, double error) {
    out << fit << ',' << name << ',' << (e.fit.valid ? showNumber(value) : "nan") << ','
        << (e.fit.valid ? showNumber(error) : "nan") << ',' << logs << ',' << sizes << ',' << e.resamples << ','
        << e.fit.bounds << '\n';
  };
  row(exponent_name.c_str(), e.fit.exponent, e.exponent_err);
  row("C", e.fit.c, e.c_err);
  row(fixed_d > 0.0 ? "d_fixed" : "d", e.fit.d, e.d_err);
  row("rms_log_residual", e.fit.rms_log_residual, 0.0);
  return out.str();
}

size_t distinctSizes(const FitInput& in) {
  return std::set<size_t>(in.grains.begin(), in.grains.end()).size();
}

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
      "raw (l*) or ratio (l*/l*_null)")("bootstrap", po::value<int>(&study.bootstrap)->default_value(study.bootstrap),
                                        "bootstrap resamples")(
      "seed", po::value<uint64_t>(&study.seed)->default_value(study.seed), "bootstrap seed");
  addMultiscaleOptions(options, settings.common);
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  if (study.measure != "raw" && study.measure != "ratio")
    throw std::invalid_argument("--measure '" + study.measure + "': raw or ratio");
  if (study.bootstrap < 0 || study.bootstrap > 100000)
    throw std::invalid_argument("--bootstrap " + std::to_string(study.bootstrap) + ": 0 to 100000");
  const std::vector<double> delta_values = parseStates("delta:" + settings.deltas).values;
  const double smallest_delta = *std::min_element(delta_values.begin(), delta_values.end());
  std::vector<double> xi_values;
  for (const WindowRequest& w : parseStrainWindows(settings.strain_windows)) {
    if (!(w.size > kPlastic))
      throw std::invalid_argument("--strain-windows: " + w.text + " is not above d eps_p = 1e-5");
    xi_values.push_back((w.size - kPlastic) / kPlastic);
  }
  checkSummarySettings(settings);

  FitInput stress, strain, window;
  std::map<double, std::vector<double>> rho_by_q;  // decay exponent of <tau-dot^q>(L) at the smallest Delta, per log
  size_t used = 0;
  for (const log::RunSummary& run : loadSummaries(inputs, settings, kCrossoverSection | kStrainWindowUse)) {
    if (!run.crossovers_done) {
      std::fprintf(stderr, "grainlog-reanalyze collapse: %s: skipped (%s)\n", run.source.c_str(),
                   run.crossovers_skipped.c_str());
      continue;
    }
    addCurve(stress, "stress_rate", run, log::CrossoverStudy::kStressRate, delta_values, xi_values, study.measure);
    addCurve(strain, "strain", run, log::CrossoverStudy::kStrain, delta_values, xi_values, study.measure);
    addCurve(window, "strain_window", run, log::CrossoverStudy::kStrainWindow, delta_values, xi_values, study.measure);
    for (const log::DecaySample& d : run.decays)
      if (contains(delta_values, d.state) && nearestRequested(delta_values, d.delta) == smallest_delta)
        rho_by_q[d.q].push_back(d.exponent);
    ++used;
  }
  if (used == 0) throw std::invalid_argument("no log could be analysed");

  std::filesystem::create_directories(out);
  std::ofstream(std::filesystem::path(out) / "collapse_points.csv")
      << "fit,log,grains,L,control,l_star,l_star_null,measure,decay_exponent,l_star_bound\n"
      << stress.rows.str() << strain.rows.str() << window.rows.str();
  std::ostringstream fits;
  fits << "fit,parameter,value,error,n_logs,n_sizes,resamples,n_bounds\n";
  const struct {
    const char* name;
    const char* exponent;
    FitInput* input;
  } studies[] = {{"stress_rate", "nu", &stress}, {"strain", "nu", &strain}, {"strain_window", "alpha", &window}};
  for (const auto& s : studies) {
    poolSizesByGrainCount(*s.input);
    const size_t sizes = distinctSizes(*s.input);
    const double fixed_d = sizes < 2 ? 1.0 : 0.0;  // one size cannot tell d: the paper's d = 1
    const CollapseEstimate e = estimateCollapse(s.input->curves, study.bootstrap, study.seed, fixed_d);
    fits << fitRows(s.name, s.exponent, e, s.input->curves.size(), sizes, fixed_d);
  }
  for (const auto& [q, values] : rho_by_q) {
    double mean = 0.0, var = 0.0;
    for (double r : values) mean += r / values.size();
    for (double r : values) var += (r - mean) * (r - mean) / values.size();
    fits << "rho_tau," << (q == 1.0 ? std::string("rho") : "rho_q" + showNumber(q)) << ',' << showNumber(mean) << ','
         << showNumber(std::sqrt(var / values.size())) << ',' << values.size() << ",,0,0\n";
  }
  std::ofstream(std::filesystem::path(out) / "collapse_fit.csv") << fits.str();
  runPlotScript("collapse_figure.py", {out, study.measure});
  std::printf("grainlog-reanalyze collapse: %zu logs (measure %s) -> %s\n%s", used, study.measure.c_str(), out.c_str(),
              fits.str().c_str());
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
