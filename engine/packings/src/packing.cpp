#include "grainlog/engine/packings/packing.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>
#include <vector>

#include "grainlog/engine/packings/packing_state.h"
#include "grainlog/log_format/state_file.h"
#include "grainlog/vocabulary/input_error.h"
#include "text_parsing.h"

namespace grainlog {
namespace {

// A LAMMPS data file announces "N atoms" in its header.
bool looksLikeLammpsData(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (int k = 0; k < 40 && std::getline(in, line); ++k) {
    const auto w = text::splitWhitespace(line);
    if (k > 0 && w.size() == 2 && w[1] == "atoms") return true;
  }
  return false;
}

std::string grainText(const Packing& p, size_t k) {
  return "grain id " + std::to_string(p.grains.props.id[k]);
}

void requireFinite(const std::string& path, const Packing& p, size_t k, const char* field, double value) {
  if (!std::isfinite(value))
    throw InputError(path + ": " + grainText(p, k) + ": " + field + " = " + formatNumber(value) +
                     " is not a finite number");
}

// Smaller disks than this share of the largest are not a granular packing
// the time step could resolve (dt follows the lightest grain).
constexpr double kSmallestRadiusShare = 1e-6;

// A packing a run can start from: finite numbers everywhere, positive sizes
// and masses, every grain inside the cell and smaller than it, no two grains
// at one place. Checked before anything is written.
void checkPacking(const std::string& path, const Packing& p) {
  const GrainState& s = p.grains.state;
  const GrainProperties& g = p.grains.props;
  for (int a = 0; a < 2; ++a)
    if (!(std::isfinite(p.cell.h[a]) && p.cell.h[a] > 0.0))
      throw InputError(path + ": the cell side " + formatNumber(p.cell.h[a]) + " must be a finite number > 0");
  double largest = 0.0;
  for (size_t k = 0; k < p.grains.size(); ++k) largest = std::max(largest, g.radius[k]);
  for (size_t k = 0; k < p.grains.size(); ++k) {
    requireFinite(path, p, k, "radius", g.radius[k]);
    requireFinite(path, p, k, "mass", g.mass[k]);
    if (!(g.radius[k] >= kSmallestRadiusShare * largest))
      throw InputError(path + ": " + grainText(p, k) + ": radius = " + formatNumber(g.radius[k]) +
                       " is below 1e-6 of the largest (" + formatNumber(largest) + ")");
    if (!(g.mass[k] > 0.0))
      throw InputError(path + ": " + grainText(p, k) + ": mass = " + formatNumber(g.mass[k]) + " must be > 0");
    if (!(2.0 * g.radius[k] < std::min(p.cell.h[0], p.cell.h[1])))
      throw InputError(path + ": " + grainText(p, k) + ": diameter " + formatNumber(2.0 * g.radius[k]) +
                       " does not fit the cell (" + formatNumber(p.cell.h[0]) + " x " + formatNumber(p.cell.h[1]) +
                       ")");
    for (const auto& [field, value] : {std::pair<const char*, double>{"x", s.sx[k]}, {"y", s.sy[k]}}) {
      requireFinite(path, p, k, field, value);
      if (!(value >= 0.0 && value < 1.0))
        throw InputError(path + ": " + grainText(p, k) + ": reduced " + field + " = " + formatNumber(value) +
                         " lies outside the cell [0, 1)");
    }
    for (const auto& [field, value] : {std::pair<const char*, double>{"vx", s.ux[k]},
                                       {"vy", s.uy[k]},
                                       {"spin", s.spin[k]},
                                       {"fx", s.fx[k]},
                                       {"fy", s.fy[k]},
                                       {"torque", s.torque[k]}})
      requireFinite(path, p, k, field, value);
  }
  std::vector<std::pair<std::pair<double, double>, size_t>> places;
  for (size_t k = 0; k < p.grains.size(); ++k) places.push_back({{s.sx[k], s.sy[k]}, k});
  std::sort(places.begin(), places.end());
  for (size_t k = 1; k < places.size(); ++k)
    if (places[k].first == places[k - 1].first)
      throw InputError(path + ": " + grainText(p, places[k - 1].second) + " and " + grainText(p, places[k].second) +
                       " are at the same position");
  for (double ft : p.history.ft)
    if (!std::isfinite(ft)) throw InputError(path + ": a contact's tangential force is not a finite number");
}

}  // namespace

PackingFormat detectPackingFormat(const std::string& path) {
  if (!std::ifstream(path)) throw InputError("grains.from_file = " + path + ": no such file or not readable");
  if (log::looksLikeHdf5(path)) return PackingFormat::kState;
  if (text::endsWith(path, ".csv")) return PackingFormat::kCsv;
  if (looksLikeLammpsData(path)) return PackingFormat::kLammpsData;
  throw InputError("grains.from_file = " + path +
                   ": not a grainlog state file (.h5), a LAMMPS data file ('N atoms' header) or a .csv table");
}

PackingFormat formatForOutput(const std::string& path) {
  if (text::endsWith(path, ".h5")) return PackingFormat::kState;
  if (text::endsWith(path, ".csv")) return PackingFormat::kCsv;
  if (text::endsWith(path, ".data") || text::endsWith(path, ".lmp")) return PackingFormat::kLammpsData;
  throw InputError(path + ": unknown output format (use .h5, .csv, .data or .lmp)");
}

Packing readStatePacking(const std::string& path) {
  try {
    return packingFromState(log::readStateFile(path));
  } catch (const log::FormatError& e) {
    throw InputError(std::string("grains.from_file: ") + e.what());
  }
}

Packing loadPacking(const std::string& path) {
  Packing p;
  switch (detectPackingFormat(path)) {
    case PackingFormat::kState: p = readStatePacking(path); break;
    case PackingFormat::kCsv: p = readCsvTable(path); break;
    case PackingFormat::kLammpsData: p = readLammpsData(path); break;
  }
  checkPacking(path, p);
  return p;
}

void writePacking(const std::string& path, const Packing& packing, const std::string& program_version) {
  switch (formatForOutput(path)) {
    case PackingFormat::kState: log::writeStateFile(path, stateFromPacking(packing), program_version); return;
    case PackingFormat::kCsv: writeCsvTable(path, packing); return;
    case PackingFormat::kLammpsData: writeLammpsData(path, packing); return;
  }
}

}  // namespace grainlog
