#include "grainlog/reanalysis/fields/snapshot_analysis.h"

#include <algorithm>

#include "grainlog/vocabulary/rattlers.h"

namespace grainlog::reanalysis {

SnapshotAnalysis::SnapshotAnalysis(log::StateRecord state, int rattler_min_contacts)
    : state_(std::move(state)), view_(state_), rattler_min_contacts_(rattler_min_contacts) {
  positions_.reserve(view_.grainCount());
  for (size_t k = 0; k < view_.grainCount(); ++k) positions_.push_back(view_.position(k));
}

double SnapshotAnalysis::eps1() const {
  return state_.reference_h_y0 > 0.0 ? (state_.reference_h_y0 - state_.cell.h[1]) / state_.reference_h_y0 : 0.0;
}

double SnapshotAnalysis::largestDiameter() const {
  return 2.0 * *std::max_element(state_.radius.begin(), state_.radius.end());
}

const PowerDiagram& SnapshotAnalysis::voronoi() {
  if (!voronoi_) voronoi_ = radicalVoronoi(positions_, state_.radius, view_.cellSize());
  return *voronoi_;
}

const std::vector<Tensor2>& SnapshotAnalysis::stressMoments() {
  if (!moments_) moments_ = grainStressMoments(view_);
  return *moments_;
}

const std::vector<uint8_t>& SnapshotAnalysis::backbone() {
  if (!backbone_) {
    // The engine's own rattler rule, so that both sides count them alike.
    std::vector<uint32_t> pair_i, pair_j;
    for (const ContactView& c : view_.contacts())
      if (c.fn > 0.0) {
        pair_i.push_back(c.a);
        pair_j.push_back(c.b);
      }
    const Backbone b = findBackbone(view_.grainCount(), pair_i, pair_j, rattler_min_contacts_);
    backbone_.emplace(b.rattler.size());
    for (size_t k = 0; k < b.rattler.size(); ++k) (*backbone_)[k] = b.rattler[k] ? 0 : 1;
  }
  return *backbone_;
}

const std::vector<MeshTriangle>& SnapshotAnalysis::mesh() {
  if (!mesh_) mesh_ = periodicDelaunay(positions_, backbone(), view_.cellSize());
  return *mesh_;
}

SnapshotAnalysis& SnapshotCache::at(const log::SnapshotEntry& entry) {
  std::unique_ptr<SnapshotAnalysis>& slot = loaded_[entry.step];
  if (!slot) slot = std::make_unique<SnapshotAnalysis>(reader_.readSnapshot(entry), rattler_min_contacts_);
  return *slot;
}

}  // namespace grainlog::reanalysis
