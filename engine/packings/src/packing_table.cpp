#include "packing_table.h"

#include <algorithm>
#include <cmath>

#include "grainlog/vocabulary/input_error.h"
#include "text_parsing.h"

namespace grainlog {
namespace {

// Reduced coordinate in [0, 1) and the number of periods wrapped, added to
// the row's image counter; a position so far out of the cell that the
// counter would leave the range the state keeps (|image| < 2^30, as
// text::parseImageCounter) is refused, naming the row.
void reduce(double x, double lo, double h, double& s, int32_t& image, const std::string& where, const char* axis) {
  constexpr double kLimit = 1073741824.0;  // 2^30
  const double u = (x - lo) / h;
  const double wraps = std::floor(u);
  if (!(std::fabs(wraps + image) < kLimit))
    throw InputError(where + ": " + axis + " = " + formatNumber(x) + " lies " + formatNumber(wraps) +
                     " cell periods away: its image counter would be out of range (|image| < 2^30)");
  s = u - wraps;
  if (s >= 1.0) s = 0.0;
  image += static_cast<int32_t>(wraps);
}

}  // namespace

Packing packingFromRows(std::vector<GrainRow> rows, double xlo, double ylo, double hx, double hy,
                        const std::string& path) {
  if (rows.size() < 2)
    throw InputError(path + ": a packing needs at least 2 grains, found " + std::to_string(rows.size()));
  if (!(hx > 0.0) || !(hy > 0.0))
    throw InputError(path + ": the cell size must be positive (got " + formatNumber(hx) + " x " + formatNumber(hy) +
                     ")");
  std::stable_sort(rows.begin(), rows.end(),
                   [](const GrainRow& a, const GrainRow& b) { return a.external_id < b.external_id; });
  for (size_t k = 1; k < rows.size(); ++k)
    if (rows[k].external_id == rows[k - 1].external_id)
      throw InputError(text::location(path, rows[k].line) + ": id " + std::to_string(rows[k].external_id) +
                       " already used on line " + std::to_string(rows[k - 1].line));
  std::vector<double> radii(rows.size()), masses(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    radii[k] = rows[k].radius;
    masses[k] = rows[k].mass;
  }
  Packing p;
  p.grains = Grains(radii, masses);
  p.cell.h = {hx, hy};
  GrainState& g = p.grains.state;
  for (size_t k = 0; k < rows.size(); ++k) {
    g.image_x[k] = rows[k].image_x;
    g.image_y[k] = rows[k].image_y;
    const std::string where = text::location(path, rows[k].line);
    reduce(rows[k].x, xlo, hx, g.sx[k], g.image_x[k], where, "x");
    reduce(rows[k].y, ylo, hy, g.sy[k], g.image_y[k], where, "y");
    g.ux[k] = rows[k].vx;
    g.uy[k] = rows[k].vy;
    g.spin[k] = rows[k].spin;
  }
  return p;
}

}  // namespace grainlog
