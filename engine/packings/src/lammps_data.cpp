// LAMMPS data files, atom_style sphere: "id type diameter density x y z
// [ix iy iz]" in the Atoms section, "id vx vy vz wx wy wz" in Velocities.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "grainlog/engine/packings/packing.h"
#include "grainlog/vocabulary/input_error.h"
#include "packing_table.h"
#include "text_parsing.h"

namespace grainlog {
namespace {

constexpr double kSphereVolumeFactor = 4.0 * M_PI / 3.0;

std::string stripComment(const std::string& line) {
  const size_t hash = line.find('#');
  return text::trim(hash == std::string::npos ? line : line.substr(0, hash));
}

bool isSectionHeader(const std::string& content) {
  return !content.empty() && std::isupper(static_cast<unsigned char>(content[0]));
}

struct Box {
  bool x = false, y = false;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
};

void parseHeaderLine(const std::string& content, const std::string& where, long long& atoms, Box& box) {
  const auto w = text::splitWhitespace(content);
  if (w.size() == 2 && w[1] == "atoms") {
    atoms = text::parseInteger(w[0], "atoms", where);
  } else if (w.size() == 4 && w[2] == "xlo" && w[3] == "xhi") {
    box.xlo = text::parseNumber(w[0], "xlo", where);
    box.xhi = text::parseNumber(w[1], "xhi", where);
    box.x = true;
  } else if (w.size() == 4 && w[2] == "ylo" && w[3] == "yhi") {
    box.ylo = text::parseNumber(w[0], "ylo", where);
    box.yhi = text::parseNumber(w[1], "yhi", where);
    box.y = true;
  } else if (w.size() == 6 && w[3] == "xy") {
    for (int k = 0; k < 3; ++k)
      if (text::parseNumber(w[k], "tilt", where) != 0.0)
        throw InputError(where + ": triclinic boxes (xy xz yz tilt) are not supported; the cell is rectangular");
  }
  // Other header lines (atom types, zlo zhi, bonds, ...) are not needed.
}

GrainRow parseAtom(const std::string& content, const std::string& where, const std::string& line_text) {
  const auto w = text::splitWhitespace(content);
  if (w.size() != 7 && w.size() != 10)
    throw InputError(where +
                     ": an Atoms line of atom_style sphere needs 'id type diameter density x y z "
                     "[ix iy iz]' (7 or 10 fields), found " +
                     std::to_string(w.size()) + ": '" + line_text + "'");
  GrainRow r;
  r.external_id = text::parseInteger(w[0], "atom id", where);
  const double diameter = text::parseNumber(w[2], "diameter", where);
  const double density = text::parseNumber(w[3], "density", where);
  r.x = text::parseNumber(w[4], "x", where);
  r.y = text::parseNumber(w[5], "y", where);
  const double z = text::parseNumber(w[6], "z", where);
  if (r.external_id <= 0) throw InputError(where + ": atom id = " + w[0] + " must be a positive integer");
  if (!(diameter > 0.0)) throw InputError(where + ": diameter = " + w[2] + " must be > 0");
  if (!(density > 0.0)) throw InputError(where + ": density = " + w[3] + " must be > 0");
  if (z != 0.0) throw InputError(where + ": z = " + w[6] + ": a 2D packing needs z = 0");
  r.radius = 0.5 * diameter;
  r.mass = kSphereVolumeFactor * r.radius * r.radius * r.radius * density;
  if (w.size() == 10) {
    r.image_x = text::parseImageCounter(w[7], "ix", where);
    r.image_y = text::parseImageCounter(w[8], "iy", where);
  }
  return r;
}

}  // namespace

Packing readLammpsData(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("grains.from_file = " + path + ": cannot open the file");
  long long atoms = -1;
  Box box;
  std::vector<GrainRow> rows;
  std::map<long long, size_t> row_of_id;
  struct Velocity {
    double vx, vy, spin;
    size_t line;
  };
  std::map<long long, Velocity> velocities;
  std::string section, line;
  bool atoms_seen = false;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) continue;  // the title line
    const std::string where = text::location(path, number);
    const std::string content = stripComment(line);
    if (content.empty()) continue;
    if (isSectionHeader(content)) {
      section = text::splitWhitespace(content)[0];
      if (section == "Atoms") {
        atoms_seen = true;
        const size_t hash = line.find('#');
        const std::string style = hash == std::string::npos ? "" : text::trim(line.substr(hash + 1));
        if (!style.empty() && style != "sphere")
          throw InputError(where + ": Atoms section of style '" + style + "'; expected atom_style sphere");
      }
      continue;
    }
    if (section.empty()) {
      parseHeaderLine(content, where, atoms, box);
    } else if (section == "Atoms") {
      GrainRow r = parseAtom(content, where, text::trim(line));
      r.line = number;
      if (row_of_id.count(r.external_id))
        throw InputError(where + ": atom id " + std::to_string(r.external_id) + " already used on line " +
                         std::to_string(rows[row_of_id[r.external_id]].line));
      row_of_id[r.external_id] = rows.size();
      rows.push_back(r);
    } else if (section == "Velocities") {
      const auto w = text::splitWhitespace(content);
      if (w.size() != 7)
        throw InputError(where + ": a Velocities line needs 'id vx vy vz wx wy wz', found " + std::to_string(w.size()) +
                         " fields");
      velocities[text::parseInteger(w[0], "atom id", where)] = {text::parseNumber(w[1], "vx", where),
                                                                text::parseNumber(w[2], "vy", where),
                                                                text::parseNumber(w[6], "wz", where), number};
    }
  }
  if (atoms < 0) throw InputError(path + ": missing the 'N atoms' header line (is this a LAMMPS data file?)");
  if (!box.x || !box.y) throw InputError(path + ": missing the 'xlo xhi' or 'ylo yhi' header line");
  if (!(box.xhi > box.xlo) || !(box.yhi > box.ylo)) throw InputError(path + ": the box has xhi <= xlo or yhi <= ylo");
  if (!atoms_seen) throw InputError(path + ": missing the Atoms section");
  if (static_cast<long long>(rows.size()) != atoms)
    throw InputError(path + ": the header announces " + std::to_string(atoms) + " atoms but the Atoms section lists " +
                     std::to_string(rows.size()));
  for (const auto& [id, v] : velocities) {
    auto it = row_of_id.find(id);
    if (it == row_of_id.end())
      throw InputError(text::location(path, v.line) + ": velocity of atom id " + std::to_string(id) +
                       ", which the Atoms section does not list");
    rows[it->second].vx = v.vx;
    rows[it->second].vy = v.vy;
    rows[it->second].spin = v.spin;
  }
  return packingFromRows(std::move(rows), box.xlo, box.ylo, box.xhi - box.xlo, box.yhi - box.ylo, path);
}

void writeLammpsData(const std::string& path, const Packing& p) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path + ": cannot write");
  const Grains& g = p.grains;
  std::fprintf(f,
               "LAMMPS data file from grainlog: 2D disks, atom_style sphere, density = m / ((4/3) pi R^3), ids = "
               "grainlog id + 1\n\n");
  std::fprintf(f, "%zu atoms\n1 atom types\n\n", g.size());
  std::fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n", p.cell.h[0], p.cell.h[1]);
  for (size_t k = 0; k < g.size(); ++k) {
    const double r = g.props.radius[k];
    const double density = g.props.mass[k] / (kSphereVolumeFactor * r * r * r);
    std::fprintf(f, "%u 1 %.17g %.17g %.17g %.17g 0 %d %d 0\n", g.props.id[k] + 1, 2.0 * r, density,
                 g.state.sx[k] * p.cell.h[0], g.state.sy[k] * p.cell.h[1], g.state.image_x[k], g.state.image_y[k]);
  }
  std::fprintf(f, "\nVelocities # total (affine + fluctuating), as LAMMPS means it\n\n");
  for (size_t k = 0; k < g.size(); ++k) {
    const std::array<double, 2> v = totalVelocity(p, k);
    std::fprintf(f, "%u %.17g %.17g 0 0 0 %.17g\n", g.props.id[k] + 1, v[0], v[1], g.state.spin[k]);
  }
  const bool ok = std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw InputError(path + ": write failed");
}

}  // namespace grainlog
