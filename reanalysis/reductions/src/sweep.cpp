#include "grainlog/reanalysis/reductions/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace grainlog::reanalysis {

namespace {

Curve describeWindow(const RunTimeline& timeline, const SweepRequest& request, SnapshotAnalysis& from,
                     SnapshotAnalysis& to, const WindowRequest& window, std::optional<double> tau_c) {
  Curve c;
  c.field = request.field;
  c.fluctuations = request.fluctuations;
  c.state_step = from.step();
  c.tau = timeline.tauAt(from.step());
  c.delta = tau_c ? (*tau_c - c.tau) / *tau_c : std::numeric_limits<double>::quiet_NaN();
  c.eps1 = from.eps1();
  c.window_requested = window.text;
  c.window_used = window.in_steps ? static_cast<double>(to.step() - from.step()) : to.eps1() - from.eps1();
  c.step_from = from.step();
  c.step_to = to.step();
  c.dmax = from.largestDiameter();
  c.q = request.q;
  return c;
}

// Lengths in Dmax, then the crossover fits. The whole cell of a
// fluctuation field is zero by construction (its round-off is dropped).
void finishCurve(Curve& c) {
  for (ScalePoint& p : c.points) {
    p.L /= c.dmax;
    p.tiling.width /= c.dmax;
    if (c.fluctuations && p.boxes == 1) std::fill(p.moment.begin(), p.moment.end(), 0.0);
  }
  std::vector<double> L;
  for (const ScalePoint& p : c.points) L.push_back(p.L);
  for (size_t k = 0; k < c.q.size(); ++k) {
    std::vector<double> m;
    for (const ScalePoint& p : c.points) m.push_back(p.moment[k]);
    c.crossover.push_back(fitCrossover(L, m));
  }
}

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::string curveName(const Curve& c) {
  return std::string(fieldName(c.field)) + (c.fluctuations ? "-fluctuation" : "") + (c.null_model ? "-null" : "");
}

}  // namespace

ItemField sweepField(const SweepRequest& request, SnapshotAnalysis& from, SnapshotAnalysis& to) {
  ItemField field = windowField(request.field, from, to);
  return request.fluctuations ? withoutCellMean(std::move(field)) : field;
}

std::vector<uint32_t> nullPermutation(const SweepRequest& request, const ItemField& field, int64_t from_step) {
  return randomPermutation(field.size(), request.null_seed + static_cast<uint64_t>(from_step));
}

SweepResult runSweep(const RunTimeline& timeline, SnapshotCache& cache, const SweepRequest& request,
                     std::optional<double> tau_c) {
  SweepResult result;
  const std::vector<log::SnapshotEntry>& snapshots = timeline.snapshots();
  for (double value : request.states.values) {
    const size_t start = stateSnapshot(timeline, request.states.kind, value, tau_c.value_or(0.0));
    for (const WindowRequest& window : request.windows) {
      const std::optional<size_t> end = windowEndSnapshot(timeline, start, window);
      if (!end) {
        result.skipped.push_back(std::string(fieldName(request.field)) + " window " + window.text + " from step " +
                                 std::to_string(snapshots[start].step) + ": the log ends before it does");
        continue;
      }
      SnapshotAnalysis& from = cache.at(snapshots[start]);
      SnapshotAnalysis& to = cache.at(snapshots[*end]);
      const ItemField field = sweepField(request, from, to);
      const std::vector<BoxTiling> ladder = ladderFor(from, request.ladder);

      Curve data = describeWindow(timeline, request, from, to, window, tau_c);
      data.state_requested = value;
      Curve null = data;
      null.null_model = true;
      data.points = coarseGrain(field, ladder, request.q);
      const std::vector<uint32_t> permutation = nullPermutation(request, field, from.step());
      null.points = coarseGrain(field, ladder, request.q, &permutation);
      finishCurve(data);
      finishCurve(null);
      result.curves.push_back(std::move(data));
      result.curves.push_back(std::move(null));
    }
  }
  return result;
}

void writeCurveRows(std::ostream& out, const Curve& c) {
  const std::string prefix = curveName(c) + "," + std::to_string(c.state_step) + "," + fmt(c.delta) + "," + fmt(c.tau) +
                             "," + fmt(c.eps1) + "," + c.window_requested + "," + fmt(c.window_used) + "," +
                             std::to_string(c.step_from) + "," + std::to_string(c.step_to) + ",";
  for (const ScalePoint& p : c.points)
    for (size_t k = 0; k < c.q.size(); ++k) {
      const double micro = c.points.front().moment[k];
      out << prefix << fmt(p.tiling.width) << ',' << fmt(p.L) << ',' << p.boxes << ',' << fmt(c.q[k]) << ','
          << fmt(p.moment[k]) << ',' << fmt(micro > 0.0 ? p.moment[k] / micro : std::nan("")) << '\n';
    }
}

void writeCrossoverRows(std::ostream& out, const Curve& c) {
  for (size_t k = 0; k < c.q.size(); ++k) {
    const Crossover& x = c.crossover[k];
    out << curveName(c) << ',' << c.state_step << ',' << fmt(c.delta) << ',' << fmt(c.window_used) << ',' << fmt(c.q[k])
        << ',' << (x.valid ? fmt(x.l_star) : "nan") << ',' << (x.valid ? fmt(x.l_star_err) : "nan") << ','
        << (x.valid ? boundName(x.bound) : "nan") << '\n';
  }
}

}  // namespace grainlog::reanalysis
