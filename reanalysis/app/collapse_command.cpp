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
    "Usage: grainlog-reanalyze collapse LOG... --out DIR [--deltas LIST] [--strain-windows LIST] [--measure raw|ratio]\n"
    "                                  [--bootstrap B] [--seed S]\n"
    "  Fits l* = L^d / (Delta^nu L^d + C) over the logs' sizes for the stress rate (window T) and the\n"
    "  strain (window d eps_p), and l*_gamma = L^d / (xi^alpha L^d + C), xi = (d eps1 - d eps_p)/d eps_p,\n"
    "  at the smallest Delta; rho_tau(q) is the decay exponent of <tau-dot^q>(L) there (--q, default 1,2).\n"
    "  --measure ratio fits l*/l*_null (l* over its null model's, which also grows as the field is\n"
    "  averaged). A crossover that reached an end of its curve is a bound and is fitted as one (censored:\n"
    "  no cost while the model respects it). Errors: bootstrap over the logs of each size.\n"
    "  Writes DIR/collapse_points.csv, DIR/collapse_fit.csv, DIR/collapse.png.";

constexpr double kPlastic = 1e-5;  // d eps_p

struct Study {
  std::string deltas = "0.42,0.3,0.2,0.1,0.05,0.02,0.01,0.005";
  std::string strain_windows = "2p,4p,8p,16p,32p";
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
  for (size_t k = 0; k < in.curves.size(); ++k)
    in.curves[k].size = sum[in.grains[k]].first / sum[in.grains[k]].second;
}

// The requested value nearest (in log) to the one a snapshot served.
double nearestRequested(const std::vector<double>& requested, double served) {
  double best = requested.front();
  for (double r : requested)
    if (std::fabs(std::log(r / served)) < std::fabs(std::log(best / served))) best = r;
  return best;
}

double measureOf(const Curve& data, const Curve& null_curve, const std::string& measure) {
  const double l = data.crossover.empty() ? 0.0 : data.crossover[0].l_star;
  if (measure == "raw") return l;
  const double l0 = null_curve.crossover.empty() ? 0.0 : null_curve.crossover[0].l_star;
  return l0 > 0.0 ? l / l0 : 0.0;
}

// What the measure is: l* bounded below makes l*/l*_null bounded below,
// l*_null bounded below makes it bounded above; bounds of both kinds at once
// leave nothing known (l* = 0: left out of the fit).
struct Measure {
  double value = 0.0;
  CrossoverBound bound = CrossoverBound::kValue;
};

Measure boundedMeasure(const Curve& data, const Curve& null_curve, const std::string& measure) {
  Measure m{measureOf(data, null_curve, measure), data.crossover[0].bound};
  if (measure == "raw") return m;
  const CrossoverBound b = data.crossover[0].bound, b0 = null_curve.crossover[0].bound;
  const bool lower = b == CrossoverBound::kLower || b0 == CrossoverBound::kUpper;
  const bool upper = b == CrossoverBound::kUpper || b0 == CrossoverBound::kLower;
  m.bound = lower ? CrossoverBound::kLower : upper ? CrossoverBound::kUpper : CrossoverBound::kValue;
  if (lower && upper) m.value = 0.0;
  return m;
}

// The sweep's curves as one SampleCurve: control(curve) is Delta or xi.
template <typename Control>
void addCurve(FitInput& in, const std::string& fit, const std::string& log, size_t grains, const SweepResult& result,
              const std::string& measure, Control control) {
  SampleCurve sample;
  for (size_t k = 0; k + 1 < result.curves.size(); k += 2) {
    const Curve& data = result.curves[k];
    const Curve& null_curve = result.curves[k + 1];
    if (data.crossover.empty() || null_curve.crossover.empty() || data.points.empty()) continue;
    sample.size = data.points.back().L;  // the whole cell, Dmax
    const Measure m = boundedMeasure(data, null_curve, measure);
    sample.control.push_back(control(data));
    sample.l_star.push_back(m.value);
    sample.bound.push_back(m.bound);
    in.rows << fit << ',' << log << ',' << grains << ',' << showNumber(sample.size) << ','
            << showNumber(sample.control.back()) << ',' << showNumber(data.crossover[0].l_star) << ','
            << showNumber(null_curve.crossover[0].l_star) << ',' << showNumber(m.value) << ','
            << showNumber(data.crossover[0].decay_exponent) << ',' << boundName(m.bound) << '\n';
  }
  if (!sample.control.empty()) {
    in.curves.push_back(sample);
    in.grains.push_back(grains);
  }
}

std::string fitRows(const std::string& fit, const std::string& exponent_name, const CollapseEstimate& e,
                    size_t logs, size_t sizes, double fixed_d) {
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

size_t distinctSizes(const FitInput& in) { return std::set<size_t>(in.grains.begin(), in.grains.end()).size(); }

}  // namespace

int collapseCommand(const Arguments& args) {
  po::options_description options("collapse options");
  std::vector<std::string> logs;
  std::string out;
  Study study;
  MultiscaleOptions common;
  options.add_options()("logs", po::value<std::vector<std::string>>(&logs)->required()->multitoken(), "run logs")(
      "out", po::value<std::string>(&out)->required(), "output folder")(
      "deltas", po::value<std::string>(&study.deltas)->default_value(study.deltas), "states, as Delta values")(
      "strain-windows", po::value<std::string>(&study.strain_windows)->default_value(study.strain_windows),
      "strain windows above d eps_p for eq. 3 (at the smallest Delta)")(
      "measure", po::value<std::string>(&study.measure)->default_value(study.measure), "raw (l*) or ratio (l*/l*_null)")(
      "bootstrap", po::value<int>(&study.bootstrap)->default_value(study.bootstrap), "bootstrap resamples")(
      "seed", po::value<uint64_t>(&study.seed)->default_value(study.seed), "bootstrap seed");
  addMultiscaleOptions(options, common);
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  if (study.measure != "raw" && study.measure != "ratio")
    throw std::invalid_argument("--measure '" + study.measure + "': raw or ratio");
  if (study.bootstrap < 0 || study.bootstrap > 100000)
    throw std::invalid_argument("--bootstrap " + std::to_string(study.bootstrap) + ": 0 to 100000");
  const std::vector<double> delta_values = parseStates("delta:" + study.deltas).values;
  const double smallest_delta = *std::min_element(delta_values.begin(), delta_values.end());
  const std::string smallest = "delta:" + showNumber(smallest_delta);
  for (const WindowRequest& w : parseStrainWindows(study.strain_windows))
    if (!(w.size > kPlastic)) throw std::invalid_argument("--strain-windows: " + w.text + " is not above d eps_p = 1e-5");

  FitInput stress, strain, window;
  std::map<double, std::vector<double>> rho_by_q;  // decay exponent of <tau-dot^q>(L) at the smallest Delta, per log
  size_t used = 0;
  for (const std::string& dir : logs) {
    std::optional<MultiscaleSession> session;
    try {
      requireFinishedRun(dir);
      session.emplace(dir, common, true);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "grainlog-reanalyze collapse: %s: skipped (%s)\n", dir.c_str(), e.what());
      continue;
    }
    const size_t grains = session->timeline().snapshots().empty()
                              ? 0 : session->cache().at(session->timeline().snapshots().front()).state().radius.size();
    const auto by_delta = [&](const Curve& c) { return nearestRequested(delta_values, c.delta); };
    SweepRequest request = sweepRequest(common, FieldKind::kStressRate, "delta:" + study.deltas);
    // q = 1 first: l* is read off it; the other moments give rho(q).
    request.q.erase(std::remove(request.q.begin(), request.q.end(), 1.0), request.q.end());
    request.q.insert(request.q.begin(), 1.0);
    request.windows = session->parseWindows(FieldKind::kStressRate, "1T");
    const SweepResult stress_result = runSweep(session->timeline(), session->cache(), request, session->tauC());
    addCurve(stress, "stress_rate", dir, grains, stress_result, study.measure, by_delta);
    request.field = FieldKind::kStrain;
    request.q = {1.0};
    request.windows = session->parseWindows(FieldKind::kStrain, "1p");
    addCurve(strain, "strain", dir, grains, runSweep(session->timeline(), session->cache(), request, session->tauC()),
             study.measure, by_delta);
    SweepRequest windows = sweepRequest(common, FieldKind::kStrain, smallest);
    windows.q = {1.0};
    windows.windows = session->parseWindows(FieldKind::kStrain, study.strain_windows);
    addCurve(window, "strain_window", dir, grains,
             runSweep(session->timeline(), session->cache(), windows, session->tauC()), study.measure,
             [](const Curve& c) { return (parseStrainWindows(c.window_requested).front().size - kPlastic) / kPlastic; });
    // rho_tau(q): the decay of <tau-dot^q>(L) at the smallest Delta.
    for (size_t k = 0; k + 1 < stress_result.curves.size(); k += 2) {
      const Curve& c = stress_result.curves[k];
      if (nearestRequested(delta_values, c.delta) != smallest_delta) continue;
      for (size_t q = 0; q < c.crossover.size() && q < c.q.size(); ++q)
        if (c.crossover[q].valid) rho_by_q[c.q[q]].push_back(c.crossover[q].decay_exponent);
    }
    ++used;
    std::fprintf(stderr, "grainlog-reanalyze collapse: %s: N = %zu, tau_c = %s\n", dir.c_str(), grains,
                 showNumber(session->tauC().value_or(0)).c_str());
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
