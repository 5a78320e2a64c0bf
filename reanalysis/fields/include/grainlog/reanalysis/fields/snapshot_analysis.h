// One snapshot's pieces of the multi-scale analysis, each computed once and
// kept: a sweep over states, windows and fields asks for the same
// tessellations many times.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "grainlog/log_format/run_log.h"
#include "grainlog/reanalysis/fields/grain_stress.h"
#include "grainlog/reanalysis/fields/snapshot_view.h"
#include "grainlog/reanalysis/fields/tessellation.h"

namespace grainlog::reanalysis {

class SnapshotAnalysis {
 public:
  // `rattler_min_contacts`: 2 with friction, 3 without (docs/model.md, "Rattlers and coordination").
  SnapshotAnalysis(log::StateRecord state, int rattler_min_contacts);
  SnapshotAnalysis(const SnapshotAnalysis&) = delete;
  SnapshotAnalysis& operator=(const SnapshotAnalysis&) = delete;

  const SnapshotView& view() const { return view_; }
  const log::StateRecord& state() const { return state_; }
  int64_t step() const { return state_.step; }
  double eps1() const;  // of the snapshot's phase: (h_y0 - h_y) / h_y0
  double largestDiameter() const;

  const std::vector<Vec2>& positions() const { return positions_; }
  const PowerDiagram& voronoi();
  const std::vector<Tensor2>& stressMoments();
  const std::vector<uint8_t>& backbone();   // 1 for the non-rattlers (force-carrying contacts)
  const std::vector<MeshTriangle>& mesh();  // Delaunay of the backbone's centres

 private:
  log::StateRecord state_;
  SnapshotView view_;
  int rattler_min_contacts_;
  std::vector<Vec2> positions_;
  std::optional<PowerDiagram> voronoi_;
  std::optional<std::vector<Tensor2>> moments_;
  std::optional<std::vector<uint8_t>> backbone_;
  std::optional<std::vector<MeshTriangle>> mesh_;
};

// Snapshots of one log, loaded on first use and kept.
class SnapshotCache {
 public:
  SnapshotCache(const log::RunLogReader& reader, int rattler_min_contacts)
      : reader_(reader), rattler_min_contacts_(rattler_min_contacts) {}
  SnapshotAnalysis& at(const log::SnapshotEntry& entry);

 private:
  const log::RunLogReader& reader_;
  int rattler_min_contacts_;
  std::map<int64_t, std::unique_ptr<SnapshotAnalysis>> loaded_;
};

}  // namespace grainlog::reanalysis
