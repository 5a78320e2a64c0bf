// The multi-scale curves of the paper (its Figures 4 and 5) for one window:
// the fields as items to coarse-grain, and the curve of each field beside
// its null model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grainlog/reanalysis/fields/coarse_graining.h"
#include "grainlog/reanalysis/fields/snapshot_analysis.h"

namespace grainlog::reanalysis {

enum class FieldKind { kStressRate, kStrain };
const char* fieldName(FieldKind field);         // "stress-rate", "strain"
FieldKind parseField(const std::string& text);  // throws std::invalid_argument naming the value

// Stress rate over the window: grains at their start positions, Voronoi
// areas and stress moments at both ends, per unit time.
ItemField stressRateField(SnapshotAnalysis& from, SnapshotAnalysis& to);
// Strain over the window: the start's backbone mesh, elements at their
// centroids, each weighing its area (values: area x gradient).
ItemField strainField(SnapshotAnalysis& from, SnapshotAnalysis& to);
ItemField windowField(FieldKind field, SnapshotAnalysis& from, SnapshotAnalysis& to);

struct LadderSettings {
  double smallest_box = 1.0;        // in units of Dmax
  double ratio = 1.41421356237309;  // between successive box sides
};

// The ladder for a snapshot: boxes from `smallest_box` Dmax to the cell.
std::vector<BoxTiling> ladderFor(const SnapshotAnalysis& snapshot, const LadderSettings& settings);

}  // namespace grainlog::reanalysis
