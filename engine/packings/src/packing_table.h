// Rows of grains as text formats give them, turned into a Packing (internal).
#pragma once

#include <string>
#include <vector>

#include "grainlog/engine/packings/packing.h"

namespace grainlog {

struct GrainRow {
  long long external_id = 0;  // the file's id; our ids follow its order
  size_t line = 0;
  double x = 0, y = 0, radius = 0, mass = 0;
  double vx = 0, vy = 0, spin = 0;
  int image_x = 0, image_y = 0;
};

// Sorts by external id (refusing duplicates), maps positions into the cell
// [lo, lo + h) and builds the grains. Throws InputError.
Packing packingFromRows(std::vector<GrainRow> rows, double xlo, double ylo, double hx, double hy,
                        const std::string& path);

}  // namespace grainlog
