// The ensemble half of the collapse: summaries whose crossovers follow a
// known law (eq. 2 for both fields, eq. 3 for the strain windows) give that
// law's exponents back, with only the requested states and windows used,
// the samples of one grain count pooled into one size, and rho_tau the
// plain mean of the logs' decay exponents.
#include "grainlog/reanalysis/ensembles/collapse_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

using namespace grainlog;
using namespace grainlog::reanalysis;

namespace {

// collapse_fit.csv as (fit, parameter) -> value.
std::map<std::pair<std::string, std::string>, double> fitValues(const std::string& table) {
  std::map<std::pair<std::string, std::string>, double> values;
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string fit, parameter, value;
    std::getline(row, fit, ',');
    std::getline(row, parameter, ',');
    std::getline(row, value, ',');
    values[{fit, parameter}] = std::stod(value);
  }
  return values;
}

double law(double exponent, double c, double d, double size, double x) {
  return std::pow(size, d) / (std::pow(x, exponent) * std::pow(size, d) + c);
}

// One log of `grains` grains in a cell of side `size`: crossovers at each
// Delta for both fields (plus one at a Delta nobody requests) and at each xi,
// and one decay exponent per q at the smallest Delta.
log::RunSummary syntheticRun(int64_t grains, double size, double rho) {
  log::RunSummary run;
  run.source = "log_" + std::to_string(grains) + "_" + std::to_string(size);
  run.grains = grains;
  run.crossovers_done = true;
  for (double delta : {0.001, 0.003, 0.01, 0.03, 0.5}) {
    for (auto study : {log::CrossoverStudy::kStressRate, log::CrossoverStudy::kStrain}) {
      log::CrossoverSample c;
      c.study = study;
      c.state = delta;
      c.delta = delta * 1.01;  // the snapshot that served it is near, not at, the request
      c.size = size;
      c.l_star = law(1.3, 0.5, 1.0, size, delta);
      c.l_star_null = 1.0;
      run.crossovers.push_back(c);
    }
  }
  for (double xi : {1.0, 4.0, 19.0}) {
    log::CrossoverSample c;
    c.study = log::CrossoverStudy::kStrainWindow;
    c.state = 0.001;
    c.delta = 0.001;
    c.xi = xi;
    c.size = size;
    c.l_star = law(0.6, 0.2, 1.0, size, xi);
    c.l_star_null = 1.0;
    run.crossovers.push_back(c);
  }
  run.decays.push_back({0.001, 0.001, 1.0, rho});
  run.decays.push_back({0.003, 0.003, 1.0, 99.0});  // not the smallest Delta: left out
  return run;
}

CollapseRequest paperRequest() {
  CollapseRequest request;
  request.deltas = {0.001, 0.003, 0.01, 0.03};
  request.xis = {1.0, 4.0, 19.0};
  return request;
}

}  // namespace

TEST(CollapseStudy, SummariesOfAKnownLawGiveItsExponentsBack) {
  CollapseStudy study(paperRequest());
  // Three grain counts; two samples each, whose cells differ a little.
  const double rho[] = {0.5, 0.7, 0.6, 0.8, 0.55, 0.65};
  int k = 0;
  for (auto [grains, size] : {std::pair<int64_t, double>{1000, 30.0}, {2500, 48.0}, {10000, 95.0}})
    for (double side : {size * 0.99, size * 1.01}) study.add(syntheticRun(grains, side, rho[k++]));
  EXPECT_EQ(study.logs(), 6u);
  const auto fit = fitValues(study.fitTables(0, 1).fit);
  // The curves are exact at the mean side of each grain count only, so the
  // fit is close, not exact.
  EXPECT_NEAR(fit.at({"stress_rate", "nu"}), 1.3, 0.02);
  EXPECT_NEAR(fit.at({"strain", "nu"}), 1.3, 0.02);
  EXPECT_NEAR(fit.at({"strain", "d"}), 1.0, 0.02);
  EXPECT_NEAR(fit.at({"strain_window", "alpha"}), 0.6, 0.02);
  double mean = 0.0;
  for (double r : rho) mean += r / 6.0;
  EXPECT_NEAR(fit.at({"rho_tau", "rho"}), mean, 1e-6);  // the table has six digits
  // Four requested Deltas x two fields + three windows, per log: Delta 0.5
  // was not requested.
  const std::string points = study.pointsTable();
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'), 1 + 6 * (4 * 2 + 3));
  EXPECT_EQ(points.find(",0.5,"), std::string::npos);
}

TEST(CollapseStudy, OneSizeFixesDAtOne) {
  CollapseStudy study(paperRequest());
  for (double side : {47.0, 48.0, 49.0}) study.add(syntheticRun(2500, side, 0.5));
  const auto fit = fitValues(study.fitTables(0, 1).fit);
  EXPECT_EQ(fit.count({"stress_rate", "d"}), 0u);
  EXPECT_EQ(fit.at({"stress_rate", "d_fixed"}), 1.0);
}

TEST(CollapseStudy, AnUnknownMeasureIsRefusedByName) {
  CollapseRequest request = paperRequest();
  request.measure = "log";
  try {
    CollapseStudy study(request);
    FAIL() << "accepted measure 'log'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'log'"), std::string::npos) << e.what();
  }
}

// collapse_readings.csv: eq. 2 read three ways and the power law at each
// size. A known law with no bound: the three readings give it back alike;
// bounds at a size's smallest Delta are fitted as bounds by the censored
// reading, as values by the second, and leave that Delta out of that
// size's power law.
TEST(CollapseStudy, TheReadingsOfEquationTwoTreatBoundsEachTheirWay) {
  const auto readings = [](const std::string& table) {
    std::map<std::string, std::string> cells;  // "reading,fit,L,parameter" -> "value,error,...": the row's rest
    std::istringstream in(table);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "reading,fit,L,parameter,value,error,n_logs,n_sizes,resamples,n_bounds");
    while (std::getline(in, line)) {
      size_t cut = 0;
      for (int comma = 0; comma < 4; ++comma) cut = line.find(',', cut) + 1;
      cells[line.substr(0, cut - 1)] = line.substr(cut);
    }
    return cells;
  };
  const auto value = [](const std::string& rest) { return std::stod(rest.substr(0, rest.find(','))); };
  const auto bounds = [](const std::string& rest) { return rest.substr(rest.rfind(',') + 1); };

  CollapseStudy exact(paperRequest());
  for (auto [grains, size] : {std::pair<int64_t, double>{1000, 30.0}, {2500, 48.0}, {10000, 95.0}})
    exact.add(syntheticRun(grains, size, 0.5));
  auto r = readings(exact.fitTables(0, 1).readings);
  for (const char* reading : {"censored", "values", "d_fixed_1"})
    EXPECT_NEAR(value(r.at(std::string(reading) + ",stress_rate,,nu")), 1.3, 1e-6) << reading;
  EXPECT_EQ(value(r.at("d_fixed_1,strain,,d_fixed")), 1.0);
  EXPECT_EQ(value(r.at("power_law,stress_rate,95,n_delta")), 4.0);
  // Near the smallest Delta l* bends below the power law (the finite-size term): a slope below nu.
  const double power_nu = value(r.at("power_law,stress_rate,95,nu"));
  EXPECT_GT(power_nu, 0.3);
  EXPECT_LT(power_nu, 1.3);

  CollapseStudy bounded(paperRequest());
  for (auto [grains, size] : {std::pair<int64_t, double>{1000, 30.0}, {2500, 48.0}, {10000, 95.0}}) {
    log::RunSummary run = syntheticRun(grains, size, 0.5);
    for (log::CrossoverSample& c : run.crossovers)
      if (grains == 10000 && c.state == 0.001 && c.study == log::CrossoverStudy::kStressRate) {
        c.l_star *= 0.5;  // reached the cell: half the law's value, a lower bound
        c.bound = static_cast<int>(CrossoverBound::kLower);
      }
    bounded.add(run);
  }
  r = readings(bounded.fitTables(0, 1).readings);
  EXPECT_EQ(bounds(r.at("censored,stress_rate,,nu")), "1");
  EXPECT_EQ(bounds(r.at("values,stress_rate,,nu")), "1") << "the bound it took for a value";
  EXPECT_NEAR(value(r.at("censored,stress_rate,,nu")), 1.3, 1e-3) << "a bound below the law costs nothing";
  EXPECT_GT(std::fabs(value(r.at("values,stress_rate,,nu")) - 1.3), 1e-3) << "taken as a value, it pulls the fit";
  EXPECT_EQ(value(r.at("power_law,stress_rate,95,n_delta")), 3.0);
  EXPECT_EQ(bounds(r.at("power_law,stress_rate,95,nu")), "1");
  EXPECT_EQ(value(r.at("power_law,strain,95,n_delta")), 4.0) << "the strain's crossovers had no bound";
}
