// `chi4`: the self-overlap Q and the four-point susceptibility chi4 of the
// contact network over an ensemble of logs (paper, Figure 6). Reads the
// slip-onset streams and the snapshots at eps1_init only (and, with
// --opened slid, the last snapshot before each window's end).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "arguments.h"
#include "multiscale_setup.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/crossover.h"
#include "grainlog/reanalysis/run_timeline.h"
#include "grainlog/reanalysis/susceptibility.h"
#include "grainlog/reanalysis/text_values.h"
#include "grainlog/reanalysis/window_selection.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze chi4 LOG... --out DIR [--windows LIST] [--init-spacing D] [--opened not-slid|slid]\n"
    "  From snapshots at eps1_init in the quasi-static region (tau < tau_c, the whole window before it),\n"
    "  spaced by at least D in eps1 (default: the largest window), the contacts not sliding there;\n"
    "  Q(d eps1) = fraction with no slip onset in the window, over all (log, eps1_init) samples:\n"
    "  <Q>, chi4 = <Nc> var(Q), for all contacts and the major (fn > mean) and minor networks.\n"
    "  A contact that opens in the window without sliding keeps w = 1 (not slid); --opened slid counts\n"
    "  it as slid (w = 0), judged from the last snapshot before the window's end.\n"
    "  Writes DIR/chi4.csv, DIR/chi4_summary.csv (beta and d eps_p from a power law turning into a\n"
    "  plateau, the fractions never slid in the largest window and from eps1_init to tau_c, and slid\n"
    "  by d eps_p) and DIR/fig6_chi4.png. Logs of different grain counts are never pooled: each size\n"
    "  goes to DIR/grains_N.";

const char* const kDefaultWindows = "0.01p,0.02p,0.05p,0.1p,0.2p,0.5p,1p,2p,5p,10p,20p";

struct Chi4Options {
  std::vector<std::string> logs;
  std::string out, windows = kDefaultWindows, opened = "not-slid";
  double init_spacing = 0.0;
};

// The first step at which eps1 reaches `target` (linear between macro rows).
int64_t stepAtEps1(const std::vector<log::MacroRecord>& macro, double target) {
  const auto after = std::find_if(macro.begin(), macro.end(), [&](const log::MacroRecord& m) { return m.eps1 >= target; });
  if (after == macro.end()) return -1;
  if (after == macro.begin()) return after->step;
  const log::MacroRecord& a = *(after - 1);
  const double fraction = (target - a.eps1) / (after->eps1 - a.eps1);
  return a.step + static_cast<int64_t>(std::floor(fraction * static_cast<double>(after->step - a.step)));
}

// Q of every sample of one log: q[network][window] gets one value per
// initial snapshot; q_to_tau_c[network], from eps1_init to tau_c.
struct Samples {
  std::map<Network, std::vector<std::vector<double>>> q, nc;
  std::map<Network, std::vector<double>> q_to_tau_c;
  size_t inits = 0;
};

void addLog(const std::string& dir, const std::vector<WindowRequest>& windows, const Chi4Options& o, Samples& samples) {
  requireFinishedRun(dir);
  const log::RunLogReader reader(dir);
  const RunTimeline timeline(reader);
  const std::vector<log::MacroRecord>& macro = timeline.macro();
  double tau_c = 0.0;
  try {
    tau_c = detectCriticalTau(macro);
  } catch (const std::runtime_error& e) {
    if (!macro.empty() && macro.back().inertial_number < 1e-4) {
      tau_c = macro.back().tau;  // stopped in the quasi-static region: all of it is usable
    } else {
      std::fprintf(stderr, "grainlog-reanalyze chi4: %s: skipped (%s)\n", dir.c_str(), e.what());
      return;
    }
  }
  const auto critical = std::find_if(macro.begin(), macro.end(), [&](const log::MacroRecord& m) { return m.tau >= tau_c; });
  const double eps1_c = critical == macro.end() ? macro.back().eps1 : critical->eps1;
  const int64_t step_c = critical == macro.end() ? macro.back().step : critical->step;
  const double largest = windows.back().size;
  const double spacing = o.init_spacing > 0.0 ? o.init_spacing : largest;

  // Initial snapshots: every window inside the quasi-static region.
  std::vector<size_t> inits;
  double last_init = -1.0;
  for (size_t k = 0; k < timeline.snapshots().size(); ++k) {
    const double eps1 = timeline.eps1At(timeline.snapshots()[k].step);
    if (eps1 + largest > eps1_c) break;
    if (last_init >= 0.0 && eps1 < last_init + spacing) continue;
    if (timeline.snapshots()[k].step <= timeline.biaxialStartStep()) continue;
    inits.push_back(k);
    last_init = eps1;
  }
  if (inits.empty()) {
    std::fprintf(stderr, "grainlog-reanalyze chi4: %s: no snapshot leaves room for the largest window (%s) before "
                 "tau_c; skipped\n", dir.c_str(), windows.back().text.c_str());
    return;
  }
  std::vector<Onset> onsets;
  const int64_t first_step = timeline.snapshots()[inits.front()].step;
  reader.scan([&](const log::BlockInfo&, const log::IntervalRecord& block) {
    for (const log::SlipEvent& e : block.events)
      if (e.step > first_step) onsets.push_back({e.step, (static_cast<uint64_t>(e.i) << 32) | e.j});
  });
  std::stable_sort(onsets.begin(), onsets.end(), [](const Onset& a, const Onset& b) { return a.step < b.step; });

  for (size_t k : inits) {
    const log::StateRecord snapshot = reader.readSnapshot(timeline.snapshots()[k]);
    const StuckContacts stuck = stuckContacts(snapshot);
    std::vector<int64_t> first = firstOnsets(stuck, onsets);
    const double eps1_init = timeline.eps1At(snapshot.step);
    std::vector<int64_t> ends;
    for (const WindowRequest& w : windows) ends.push_back(stepAtEps1(macro, eps1_init + w.size));
    if (o.opened == "slid") {
      size_t last_used = k;
      for (int64_t end : ends) {
        size_t s = last_used;
        while (s + 1 < timeline.snapshots().size() && timeline.snapshots()[s + 1].step <= end) ++s;
        if (s != last_used) markOpenedAsSlid(stuck, reader.readSnapshot(timeline.snapshots()[s]), first);
        last_used = s;
      }
    }
    for (Network n : kNetworks) {
      auto& q = samples.q[n];
      auto& nc = samples.nc[n];
      q.resize(windows.size());
      nc.resize(windows.size());
      const double count = static_cast<double>(stuck.count(n));
      for (size_t w = 0; w < windows.size(); ++w) {
        q[w].push_back(selfOverlap(stuck, first, ends[w], n));
        nc[w].push_back(count);
      }
      samples.q_to_tau_c[n].push_back(selfOverlap(stuck, first, step_c, n));
    }
    ++samples.inits;
  }
  std::fprintf(stderr, "grainlog-reanalyze chi4: %s: %zu initial snapshots (tau_c = %s)\n", dir.c_str(), inits.size(),
               showNumber(tau_c).c_str());
}

// Q at window size d by log-linear interpolation between the windows.
double interpolateQ(const std::vector<double>& d, const std::vector<OverlapMoments>& m, double at) {
  for (size_t w = 1; w < d.size(); ++w)
    if (d[w] >= at) {
      const double f = (std::log(at) - std::log(d[w - 1])) / (std::log(d[w]) - std::log(d[w - 1]));
      return m[w - 1].q_mean + f * (m[w].q_mean - m[w - 1].q_mean);
    }
  return m.back().q_mean;
}

// chi4.csv, chi4_summary.csv and Figure 6 of one ensemble in `out`.
void writeChi4(const Samples& samples, const std::vector<WindowRequest>& windows, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  std::ofstream table(out / "chi4.csv");
  table << "network,d_eps1,Q_mean,Q_var,chi4,n_samples,nc_mean\n";
  std::ostringstream summary;
  summary << "network,beta,d_eps_p,d_eps_p_err,never_slid_in_largest_window,never_slid_by_tau_c,slid_by_d_eps_p,"
             "n_samples,d_eps_p_bound\n";
  std::vector<double> d;
  for (const WindowRequest& w : windows) d.push_back(w.size);
  for (Network n : kNetworks) {
    std::vector<OverlapMoments> moments;
    std::vector<double> chi4;
    for (size_t w = 0; w < windows.size(); ++w) {
      moments.push_back(overlapMoments(samples.q.at(n)[w], samples.nc.at(n)[w]));
      const OverlapMoments& m = moments.back();
      chi4.push_back(m.chi4);
      table << networkName(n) << ',' << showNumber(d[w]) << ',' << showNumber(m.q_mean) << ',' << showNumber(m.q_var)
            << ',' << showNumber(m.chi4) << ',' << m.samples << ',' << showNumber(m.nc_mean) << '\n';
    }
    // chi4 ~ d^beta up to d eps_p, then flat: the kink model of the crossover fit.
    const Crossover fit = fitCrossover(d, chi4);
    summary << networkName(n) << ',' << (fit.valid ? showNumber(-fit.decay_exponent) : "nan") << ','
            << (fit.valid ? showNumber(fit.l_star) : "nan") << ',' << (fit.valid ? showNumber(fit.l_star_err) : "nan")
            << ',' << showNumber(moments.back().q_mean) << ','
            << showNumber(overlapMoments(samples.q_to_tau_c.at(n), samples.nc.at(n).back()).q_mean) << ','
            << (fit.valid ? showNumber(1.0 - interpolateQ(d, moments, fit.l_star)) : "nan") << ','
            << moments.back().samples << ',' << (fit.valid ? boundName(fit.bound) : "nan") << '\n';
  }
  table.close();
  std::ofstream(out / "chi4_summary.csv") << summary.str();
  runPlotScript("chi4_figure.py", {(out / "chi4.csv").string(), (out / "chi4_summary.csv").string(),
                                   (out / "fig6_chi4.png").string()});
  std::fputs(summary.str().c_str(), stdout);
}

}  // namespace

int chi4Command(const Arguments& args) {
  po::options_description options("chi4 options");
  Chi4Options o;
  options.add_options()("logs", po::value<std::vector<std::string>>(&o.logs)->required()->multitoken(), "run logs")(
      "out", po::value<std::string>(&o.out)->required(), "output folder")(
      "windows", po::value<std::string>(&o.windows)->default_value(kDefaultWindows),
      "d eps1 list (1e-6 or multiples of d eps_p = 1e-5 like 2p), ascending")(
      "init-spacing", po::value<double>(&o.init_spacing), "eps1 between initial snapshots (default: the largest window)")(
      "opened", po::value<std::string>(&o.opened)->default_value("not-slid"),
      "a contact that opens in the window: not-slid (w = 1) or slid (w = 0)");
  po::positional_options_description positional;
  positional.add("logs", -1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  if (o.opened != "not-slid" && o.opened != "slid")
    throw std::invalid_argument("--opened '" + o.opened + "': not-slid or slid");
  if (vm.count("init-spacing") && !(o.init_spacing > 0.0))
    throw std::invalid_argument("--init-spacing " + showNumber(o.init_spacing) + " must be positive");
  const std::vector<WindowRequest> windows = parseStrainWindows(o.windows);
  for (size_t w = 1; w < windows.size(); ++w)
    if (!(windows[w].size > windows[w - 1].size))
      throw std::invalid_argument("--windows '" + o.windows + "': give the windows in ascending order");

  // Samples of different sizes are never pooled: var Q would then hold the
  // spread of Nc between sizes. One size writes to DIR; several, to
  // DIR/grains_N each.
  std::map<size_t, std::vector<std::string>> by_size;
  for (const std::string& dir : o.logs) by_size[log::RunLogReader(dir).header().radius.size()].push_back(dir);
  for (const auto& [grains, logs] : by_size) {
    Samples samples;
    for (const std::string& dir : logs) addLog(dir, windows, o, samples);
    if (samples.inits == 0)
      throw std::invalid_argument("no log of " + std::to_string(grains) +
                                  " grains gave an initial snapshot in its quasi-static region");
    const std::filesystem::path out =
        by_size.size() == 1 ? std::filesystem::path(o.out) : std::filesystem::path(o.out) / ("grains_" + std::to_string(grains));
    writeChi4(samples, windows, out);
    std::printf("grainlog-reanalyze chi4: %zu samples from %zu logs of %zu grains -> %s\n", samples.inits, logs.size(),
                grains, out.string().c_str());
  }
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
