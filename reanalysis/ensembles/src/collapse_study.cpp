#include "grainlog/reanalysis/ensembles/collapse_study.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "grainlog/reanalysis/ensembles/power_law_fit.h"
#include "grainlog/reanalysis/common/text_values.h"

namespace grainlog::reanalysis {

namespace {

// Samples of one N have cells of slightly different sides; the collapse
// takes them as one size, their mean L.
void poolSizesByGrainCount(std::vector<SampleCurve>& curves, const std::vector<size_t>& grains) {
  std::map<size_t, std::pair<double, int>> sum;
  for (size_t k = 0; k < curves.size(); ++k) {
    sum[grains[k]].first += curves[k].size;
    sum[grains[k]].second += 1;
  }
  for (size_t k = 0; k < curves.size(); ++k) curves[k].size = sum[grains[k]].first / sum[grains[k]].second;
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

size_t distinctSizes(const std::vector<size_t>& grains) {
  return std::set<size_t>(grains.begin(), grains.end()).size();
}

// The curves with every bound taken for a value.
std::vector<SampleCurve> boundsAsValues(std::vector<SampleCurve> curves) {
  for (SampleCurve& c : curves) c.bound.assign(c.control.size(), CrossoverBound::kValue);
  return curves;
}

// power_law rows of one size: nu, A, the residual and how many Delta.
std::string powerLawRows(const std::string& fit, double size, const PowerLawEstimate& e, size_t logs, int left_out) {
  std::ostringstream out;
  const auto row = [&](const char* name, double value, double error) {
    out << "power_law," << fit << ',' << showNumber(size) << ',' << name << ','
        << (e.fit.valid ? showNumber(value) : "nan") << ',' << (e.fit.valid ? showNumber(error) : "nan") << ','
        << logs << ",1," << e.resamples << ',' << left_out << '\n';
  };
  row("nu", e.fit.exponent, e.exponent_err);
  row("A", e.fit.amplitude, e.amplitude_err);
  row("rms_log_residual", e.fit.rms_log_residual, 0.0);
  out << "power_law," << fit << ',' << showNumber(size) << ",n_delta," << e.fit.points << ",0," << logs << ",1,"
      << e.resamples << ',' << left_out << '\n';
  return out.str();
}

}  // namespace

CollapseStudy::CollapseStudy(CollapseRequest request) : request_(std::move(request)) {
  if (request_.deltas.empty()) throw std::invalid_argument("a collapse needs at least one Delta");
  if (request_.measure != "raw" && request_.measure != "ratio")
    throw std::invalid_argument("--measure '" + request_.measure + "': raw or ratio");
  smallest_delta_ = *std::min_element(request_.deltas.begin(), request_.deltas.end());
}

void CollapseStudy::add(const log::RunSummary& run) {
  addCurve(stress_, "stress_rate", run, log::CrossoverStudy::kStressRate);
  addCurve(strain_, "strain", run, log::CrossoverStudy::kStrain);
  addCurve(window_, "strain_window", run, log::CrossoverStudy::kStrainWindow);
  for (const log::DecaySample& d : run.decays)
    if (contains(request_.deltas, d.state) && nearestRequested(request_.deltas, d.delta) == smallest_delta_)
      rho_by_q_[d.q].push_back(d.exponent);
  ++logs_;
}

// One log's samples of one study as a SampleCurve, over the requested
// states and strain windows only (a summary may hold more). The control is
// the requested Delta nearest to the one served, or xi.
void CollapseStudy::addCurve(FitInput& in, const char* fit, const log::RunSummary& run, log::CrossoverStudy study) {
  const std::vector<double>& deltas = request_.deltas;
  const std::vector<double>& xis = request_.xis;
  const bool windows = study == log::CrossoverStudy::kStrainWindow;
  const double smallest = smallest_delta_;
  SampleCurve sample;
  for (const log::CrossoverSample& c : run.crossovers) {
    if (c.study != study) continue;
    if (windows ? !(c.state == smallest && contains(xis, c.xi)) : !contains(deltas, c.state)) continue;
    const double control = windows ? c.xi : nearestRequested(deltas, c.delta);
    sample.size = c.size;
    const Measure m = boundedMeasure(c, request_.measure);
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

std::string CollapseStudy::pointsTable() const {
  return "fit,log,grains,L,control,l_star,l_star_null,measure,decay_exponent,l_star_bound\n" + stress_.rows.str() +
         strain_.rows.str() + window_.rows.str();
}

CollapseStudy::Tables CollapseStudy::fitTables(int bootstrap, uint64_t seed) {
  std::ostringstream fits, readings;
  fits << "fit,parameter,value,error,n_logs,n_sizes,resamples,n_bounds\n";
  readings << "reading,fit,L,parameter,value,error,n_logs,n_sizes,resamples,n_bounds\n";
  const struct {
    const char* name;
    const char* exponent;
    FitInput* input;
    bool read;  // eq. 2: read three ways too
  } studies[] = {{"stress_rate", "nu", &stress_, true},
                 {"strain", "nu", &strain_, true},
                 {"strain_window", "alpha", &window_, false}};
  for (const auto& s : studies) {
    poolSizesByGrainCount(s.input->curves, s.input->grains);
    const size_t sizes = distinctSizes(s.input->grains);
    const double fixed_d = sizes < 2 ? 1.0 : 0.0;  // one size cannot tell d: the paper's d = 1
    const CollapseEstimate e = estimateCollapse(s.input->curves, bootstrap, seed, fixed_d);
    fits << fitRows(s.name, s.exponent, e, s.input->curves.size(), sizes, fixed_d);
    if (s.read) readings << readingRows(s.name, *s.input, e, bootstrap, seed);
  }
  for (const auto& [q, values] : rho_by_q_) {
    double mean = 0.0, var = 0.0;
    for (double r : values) mean += r / values.size();
    for (double r : values) var += (r - mean) * (r - mean) / values.size();
    fits << "rho_tau," << (q == 1.0 ? std::string("rho") : "rho_q" + showNumber(q)) << ',' << showNumber(mean) << ','
         << showNumber(std::sqrt(var / values.size())) << ',' << values.size() << ",,0,0\n";
  }
  return {fits.str(), readings.str()};
}

std::string CollapseStudy::readingRows(const char* field, FitInput& in, const CollapseEstimate& censored,
                                       int bootstrap, uint64_t seed) const {
  const std::vector<SampleCurve>& curves = in.curves;
  const size_t logs = curves.size(), sizes = distinctSizes(in.grains);
  const double censored_d = sizes < 2 ? 1.0 : 0.0;  // the censored fit's
  const std::string prefix = std::string(field) + ",";  // L: empty, every size
  CollapseEstimate values = estimateCollapse(boundsAsValues(curves), bootstrap, seed, censored_d);
  values.fit.bounds = censored.fit.bounds;  // the bounds it took for values
  std::string rows = fitRows("censored," + prefix, "nu", censored, logs, sizes, censored_d) +
                     fitRows("values," + prefix, "nu", values, logs, sizes, censored_d) +
                     fitRows("d_fixed_1," + prefix, "nu", estimateCollapse(curves, bootstrap, seed, 1.0), logs,
                             sizes, 1.0);
  std::map<double, std::vector<SampleCurve>> by_size;
  for (const SampleCurve& c : curves) by_size[c.size].push_back(c);
  for (const auto& [size, members] : by_size) {
    int bounds = 0;
    for (const CollapsePoint& p : ensembleMeans(members)) bounds += p.bound != CrossoverBound::kValue;
    rows += powerLawRows(field, size, estimatePowerLaw(members, bootstrap, seed), members.size(), bounds);
  }
  return rows;
}

}  // namespace grainlog::reanalysis
