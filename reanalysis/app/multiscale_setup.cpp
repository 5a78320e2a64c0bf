#include "multiscale_setup.h"

#include "grainlog/log_format/writer_lock.h"
#include "grainlog/vocabulary/rattlers.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace grainlog::reanalysis::app {

namespace {

constexpr double kLargestMoment = 10.0;

std::vector<double> parseExponents(const std::string& text) {
  const std::string what = "--q '" + text + "'";
  std::vector<double> q;
  for (const std::string& item : splitList(text, "--q")) {
    q.push_back(parseNumber(item, what));
    // Beyond a few tens, x^q of a rate over or underflows double.
    if (!(q.back() > 0.0 && q.back() <= kLargestMoment))
      throw std::invalid_argument(what + ": '" + item + "' must be in (0, " + showNumber(kLargestMoment) + "]");
  }
  return q;
}

}  // namespace

void requireFinishedRun(const std::string& dir) {
  if (const long writer = log::runWriter(dir))
    throw std::invalid_argument(dir + ": the run is still being written (pid " + std::to_string(writer) +
                                "); analyse it when it has ended");
}

void addMultiscaleOptions(po::options_description& options, MultiscaleOptions& v) {
  options.add_options()("q", po::value<std::string>(&v.q)->default_value(v.q), "moments <x^q>, a list")(
      "tau-c", po::value<double>()->notifier([&v](double x) { v.tau_c = x; }),
      "tau_c / sigma3 (default: detected from the macro series)")(
      "quasi-static-I", po::value<double>(&v.quasi_static_inertial_number)->default_value(1e-4),
      "the detector's quasi-static range, I below this")(
      "null-seed", po::value<uint64_t>(&v.null_seed)->default_value(1), "seed of the null model's permutations")(
      "smallest-box", po::value<double>(&v.ladder.smallest_box)->default_value(v.ladder.smallest_box),
      "smallest box side, in Dmax")("box-ratio", po::value<double>(&v.ladder.ratio)->default_value(v.ladder.ratio),
                                    "ratio of successive box sides (> 1)")(
      "fluctuations", po::bool_switch(&v.fluctuations),
      "analyse the field less the cell's mean (fields named *-fluctuation)");
}

SweepRequest sweepRequest(const MultiscaleOptions& options, FieldKind field, const std::string& states) {
  SweepRequest r;
  r.field = field;
  r.states = parseStates(states);
  r.q = parseExponents(options.q);
  r.null_seed = options.null_seed;
  r.fluctuations = options.fluctuations;
  // Boxes much smaller than a grain hold no grain centre: the micro-scale is
  // about one mesh element (the paper's smallest L is 1.1 Dmax).
  if (!(options.ladder.smallest_box >= 0.25))
    throw std::invalid_argument("--smallest-box " + showNumber(options.ladder.smallest_box) +
                                " must be at least 0.25 (Dmax)");
  if (!(options.ladder.ratio > 1.0))
    throw std::invalid_argument("--box-ratio " + showNumber(options.ladder.ratio) + " must be above 1");
  r.ladder = options.ladder;
  return r;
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
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text.str();
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

MultiscaleSession::MultiscaleSession(const std::string& dir, const MultiscaleOptions& options, bool need_tau_c)
    : reader_(dir), timeline_(reader_), cache_(reader_, rattlerMinContacts(reader_.header().mu > 0.0)) {
  if (options.tau_c) {
    if (!(*options.tau_c > 0.0 && std::isfinite(*options.tau_c)))
      throw std::invalid_argument("--tau-c " + showNumber(*options.tau_c) + " must be a positive number");
    tau_c_ = *options.tau_c;
    return;
  }
  try {
    tau_c_ = detectCriticalTau(timeline_.macro(), options.quasi_static_inertial_number);
  } catch (const std::runtime_error& e) {
    if (need_tau_c) throw std::invalid_argument(e.what());
    std::fprintf(stderr, "grainlog-reanalyze: %s; the delta column is nan\n", e.what());
  }
}

std::vector<WindowRequest> MultiscaleSession::parseWindows(FieldKind field, const std::string& text) const {
  if (field == FieldKind::kStrain) return parseStrainWindows(text);
  return parseStressRateWindows(text, stepsPerElasticTime(reader_.header().radius.size()));
}

}  // namespace grainlog::reanalysis::app
