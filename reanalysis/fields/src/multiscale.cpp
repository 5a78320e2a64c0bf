#include "grainlog/reanalysis/fields/multiscale.h"

#include <stdexcept>

#include "grainlog/reanalysis/fields/element_strain.h"
#include "grainlog/reanalysis/common/text_values.h"

namespace grainlog::reanalysis {

const char* fieldName(FieldKind field) {
  return field == FieldKind::kStressRate ? "stress-rate" : "strain";
}

FieldKind parseField(const std::string& text) {
  if (text == "stress-rate") return FieldKind::kStressRate;
  if (text == "strain") return FieldKind::kStrain;
  throw std::invalid_argument("--field '" + text + "': expected stress-rate or strain");
}

ItemField stressRateField(SnapshotAnalysis& from, SnapshotAnalysis& to) {
  if (from.state().id != to.state().id)
    throw std::invalid_argument("snapshots at steps " + std::to_string(from.step()) + " and " +
                                std::to_string(to.step()) + " do not hold the same grains");
  ItemField f;
  f.cell = from.view().cellSize();
  f.location = from.positions();
  f.area_start = from.voronoi().area;
  f.area_end = to.voronoi().area;
  f.value_start = from.stressMoments();
  f.value_end = to.stressMoments();
  f.duration = static_cast<double>(to.step() - from.step()) * from.state().dt;
  return f;
}

ItemField strainField(SnapshotAnalysis& from, SnapshotAnalysis& to) {
  const std::vector<ElementStrain> elements = elementStrains(from.mesh(), from.view(), to.view());
  ItemField f;
  f.cell = from.view().cellSize();
  f.location.reserve(elements.size());
  f.area_end.reserve(elements.size());
  f.value_end.reserve(elements.size());
  for (const ElementStrain& e : elements) {
    f.location.push_back(e.centroid);
    f.area_end.push_back(e.area);
    f.value_end.push_back(e.area * e.gradient);
  }
  return f;
}

ItemField windowField(FieldKind field, SnapshotAnalysis& from, SnapshotAnalysis& to) {
  return field == FieldKind::kStressRate ? stressRateField(from, to) : strainField(from, to);
}

std::vector<BoxTiling> ladderFor(const SnapshotAnalysis& snapshot, const LadderSettings& settings) {
  const double smallest = settings.smallest_box * snapshot.largestDiameter();
  const Vec2 cell = snapshot.view().cellSize();
  // One rung (the whole cell) has no scale to cross over at.
  if (!(2.0 * smallest <= cell[0]))
    throw std::invalid_argument("--smallest-box " + showNumber(settings.smallest_box) +
                                " Dmax leaves fewer than two boxes across the cell (" +
                                showNumber(cell[0] / snapshot.largestDiameter()) +
                                " Dmax): no ladder of scales to find a crossover on");
  return boxLadder(cell, smallest, settings.ratio);
}

}  // namespace grainlog::reanalysis
