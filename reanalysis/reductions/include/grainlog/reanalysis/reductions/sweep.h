// A multi-scale sweep: every (state, window) pair of one field, each curve
// beside its null model, from one log. Snapshots, their tessellations and
// moments are computed once (SnapshotCache) and shared by every window and
// field that needs them.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "grainlog/reanalysis/fields/crossover.h"
#include "grainlog/reanalysis/fields/multiscale.h"
#include "grainlog/reanalysis/timeline/run_timeline.h"
#include "grainlog/reanalysis/timeline/window_selection.h"

namespace grainlog::reanalysis {

struct SweepRequest {
  FieldKind field = FieldKind::kStressRate;
  StateList states;
  std::vector<WindowRequest> windows;
  std::vector<double> q{1.0, 2.0};
  LadderSettings ladder;
  uint64_t null_seed = 1;     // the null of the curve from step s is seeded null_seed + s
  bool fluctuations = false;  // the field less the cell's mean (withoutCellMean)
};

struct Curve {
  FieldKind field = FieldKind::kStressRate;
  bool null_model = false;
  bool fluctuations = false;
  int64_t state_step = 0;
  double state_requested = 0.0;               // the request's value (Delta, eps1 or step) this curve serves
  double delta = 0.0, tau = 0.0, eps1 = 0.0;  // of the state (delta NaN without tau_c)
  std::string window_requested;
  double window_used = 0.0;  // steps (stress rate) or d eps1 (strain)
  int64_t step_from = 0, step_to = 0;
  double dmax = 1.0;  // the unit of W, L and l*
  std::vector<double> q;
  std::vector<ScalePoint> points;    // smallest boxes first
  std::vector<Crossover> crossover;  // one per q, in units of dmax
};

struct SweepResult {
  std::vector<Curve> curves;         // data, then its null, per (state, window)
  std::vector<std::string> skipped;  // windows the log cannot serve, and why
};

// One window's field as the sweep analyses it (less the cell's mean when
// the request asks for fluctuations), and the permutation of its null model.
ItemField sweepField(const SweepRequest& request, SnapshotAnalysis& from, SnapshotAnalysis& to);
std::vector<uint32_t> nullPermutation(const SweepRequest& request, const ItemField& field, int64_t from_step);

// `tau_c` is needed for Delta states and for the delta column (NaN without).
SweepResult runSweep(const RunTimeline& timeline, SnapshotCache& cache, const SweepRequest& request,
                     std::optional<double> tau_c);

// The long-format tables of grainlog-reanalyze multiscale (docs/reanalysis.md).
inline constexpr const char* kCurveCsvHeader =
    "field,state_step,delta,tau,eps1,window_requested,window_used,step_from,step_to,W,L,n_boxes,q,moment,"
    "moment_normalized";
inline constexpr const char* kCrossoverCsvHeader =
    "field,state_step,delta,window_used,q,l_star,l_star_err,l_star_bound";
void writeCurveRows(std::ostream& out, const Curve& curve);
void writeCrossoverRows(std::ostream& out, const Curve& curve);

}  // namespace grainlog::reanalysis
