// CSV grain tables:
//   # cell = HX HY              (required; the cell is [0, HX) x [0, HY))
//   x,y,radius[,id,mass,vx,vy,ux,uy,spin,image_x,image_y]   (header; any order)
//   one row per grain
// Without a mass column grains are disks of density 1 (m = pi R^2).
// Velocities, as in every file the toolkit writes: vx, vy the total
// velocity, ux, uy the fluctuating one (total less the cell's affine
// velocity). A table is read into a cell at rest, where the two are one:
// ux, uy when the table has them, else vx, vy.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "grainlog/engine/packings/packing.h"
#include "grainlog/vocabulary/input_error.h"
#include "grainlog/vocabulary/units.h"
#include "packing_table.h"
#include "text_parsing.h"

namespace grainlog {
namespace {

bool parseCellComment(const std::string& line, const std::string& where, double& hx, double& hy) {
  const size_t at = line.find("cell");
  if (at == std::string::npos) return false;
  std::string rest = line.substr(at + 4);
  const size_t eq = rest.find_first_of("=:");
  if (eq == std::string::npos) return false;
  const auto w = text::splitWhitespace(rest.substr(eq + 1));
  if (w.size() != 2) throw InputError(where + ": the cell line must read '# cell = HX HY'");
  hx = text::parseNumber(w[0], "cell HX", where);
  hy = text::parseNumber(w[1], "cell HY", where);
  return true;
}

}  // namespace

Packing readCsvTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("grains.from_file = " + path + ": cannot open the file");
  double hx = 0, hy = 0;
  bool cell_seen = false;
  std::map<std::string, size_t> column;
  std::vector<GrainRow> rows;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = text::location(path, number);
    const std::string content = text::trim(line);
    if (content.empty()) continue;
    if (content[0] == '#') {
      cell_seen = parseCellComment(content, where, hx, hy) || cell_seen;
      continue;
    }
    const auto fields = text::splitComma(content);
    if (column.empty()) {
      for (size_t c = 0; c < fields.size(); ++c) column[fields[c]] = c;
      for (const char* required : {"x", "y", "radius"})
        if (!column.count(required))
          throw InputError(where + ": the header line lacks the column '" + required + "' (needs x,y,radius)");
      continue;
    }
    if (fields.size() != column.size())
      throw InputError(where + ": " + std::to_string(fields.size()) + " fields, but the header has " +
                       std::to_string(column.size()));
    auto value = [&](const char* name, double fallback) {
      auto it = column.find(name);
      return it == column.end() ? fallback : text::parseNumber(fields[it->second], name, where);
    };
    GrainRow r;
    r.line = number;
    r.external_id = column.count("id") ? text::parseInteger(fields[column["id"]], "id", where)
                                       : static_cast<long long>(rows.size());
    r.x = value("x", 0.0);
    r.y = value("y", 0.0);
    r.radius = value("radius", 0.0);
    if (!(r.radius > 0.0)) throw InputError(where + ": radius = " + fields[column["radius"]] + " must be > 0");
    r.mass = value("mass", M_PI * r.radius * r.radius);
    if (!(r.mass > 0.0)) throw InputError(where + ": mass must be > 0");
    const bool fluctuating = column.count("ux") && column.count("uy");
    r.vx = value(fluctuating ? "ux" : "vx", 0.0);
    r.vy = value(fluctuating ? "uy" : "vy", 0.0);
    r.spin = value("spin", 0.0);
    if (column.count("image_x")) r.image_x = text::parseImageCounter(fields[column["image_x"]], "image_x", where);
    if (column.count("image_y")) r.image_y = text::parseImageCounter(fields[column["image_y"]], "image_y", where);
    rows.push_back(r);
  }
  if (!cell_seen) throw InputError(path + ": missing the '# cell = HX HY' line giving the periodic cell");
  if (column.empty()) throw InputError(path + ": no header line (x,y,radius)");
  return packingFromRows(std::move(rows), 0.0, 0.0, hx, hy, path);
}

void writeCsvTable(const std::string& path, const Packing& p) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path + ": cannot write");
  const Grains& g = p.grains;
  std::fprintf(f, "# grainlog grain table (units: %s)\n", log::unitsDescription(g.props.radius, g.props.mass).c_str());
  std::fprintf(f, "# cell = %.17g %.17g\n", p.cell.h[0], p.cell.h[1]);
  std::fprintf(f, "# ids 0-based; vx vy: total velocity; ux uy: fluctuating (total less the cell affine velocity)\n");
  std::fprintf(f, "id,x,y,radius,mass,vx,vy,ux,uy,spin,image_x,image_y\n");
  for (size_t k = 0; k < g.size(); ++k) {
    const std::array<double, 2> v = totalVelocity(p, k);
    std::fprintf(f, "%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n", g.props.id[k],
                 g.state.sx[k] * p.cell.h[0], g.state.sy[k] * p.cell.h[1], g.props.radius[k], g.props.mass[k], v[0],
                 v[1], g.state.ux[k], g.state.uy[k], g.state.spin[k], g.state.image_x[k], g.state.image_y[k]);
  }
  const bool ok = std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw InputError(path + ": write failed");
}

}  // namespace grainlog
