// Coarse-graining of a tensor field over square boxes (Marsan et al. 2004,
// Girard et al. 2010; docs/reanalysis.md, "Coarse-graining"). The field lives on items,
// grains or mesh triangles, each with a location in the cell and an area;
// a box holds the items located in it (where they are at the window's
// start), its scale is L_k = sqrt(sum of their areas at the window's start,
// where membership is fixed: area_start, or area_end for a field whose
// areas are all at the start), and its tensor is a ratio of sums over them:
//
//   X_k = ( sum value_end / sum area_end  -  sum value_start / sum area_start ) / duration
//
// which serves both fields: the stress rate (values: grain stress moments,
// areas: Voronoi areas, at both ends of the window) and the strain (values:
// element area x gradient, areas: element areas; no start term).
#pragma once

#include <cstdint>
#include <vector>

#include "grainlog/reanalysis/fields/grain_stress.h"

namespace grainlog::reanalysis {

struct ItemField {
  std::vector<Vec2> location;                   // in the cell at the window's start (wrapped into it here)
  std::vector<double> area_start, area_end;     // area_start empty: area_end holds the start's areas
  std::vector<Tensor2> value_start, value_end;  // value_start empty: no start term
  double duration = 1.0;
  Vec2 cell{1, 1};
  size_t size() const { return location.size(); }
};

// A tiling of the cell by nx x ny boxes of side about W = hx / nx.
struct BoxTiling {
  int nx = 1, ny = 1;
  double width = 0.0;  // hx / nx
};

// From boxes about `smallest` wide to the whole cell (the last rung), each
// rung about `ratio` times wider than the one before.
std::vector<BoxTiling> boxLadder(Vec2 cell, double smallest, double ratio);

struct ScalePoint {
  BoxTiling tiling;
  double L = 0.0;              // mean over the occupied boxes of L_k
  long boxes = 0;              // boxes holding at least one item
  std::vector<double> moment;  // mean over those boxes of x^q, one per q
};

// The boxes' shear invariants x_k = shearInvariant(X_k) at one tiling; the
// items' values are taken through `permutation` when given (item i carries
// the values of item permutation[i]: the null model), areas stay in place.
std::vector<ScalePoint> coarseGrain(const ItemField& field, const std::vector<BoxTiling>& ladder,
                                    const std::vector<double>& q, const std::vector<uint32_t>* permutation = nullptr);

// Per-box values at one tiling, for maps: box (ix, iy) at index iy * nx + ix;
// boxes with no item hold NaN; `permutation` as for coarseGrain.
std::vector<double> boxInvariants(const ItemField& field, const BoxTiling& tiling,
                                  const std::vector<uint32_t>* permutation = nullptr);

// The fluctuation field: each item's values less its area times the cell's
// mean tensor, so that every box tensor becomes X_k - X_cell. Coarse-graining
// a signed field can make scaling out of cancellation alone
// (docs/reanalysis.md, "Null model"); without the mean rate, what remains is
// the field's structure.
ItemField withoutCellMean(ItemField field);

// A seeded random permutation of n items (Fisher-Yates on mt19937_64 with
// our own bounded draw, so the same seed gives the same null everywhere).
std::vector<uint32_t> randomPermutation(size_t n, uint64_t seed);

}  // namespace grainlog::reanalysis
