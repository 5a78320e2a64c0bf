#include "grainlog/engine/packing.h"

#include <fstream>

#include "grainlog/engine/errors.h"
#include "grainlog/engine/state_capture.h"
#include "grainlog/log_format/state_file.h"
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
  switch (detectPackingFormat(path)) {
    case PackingFormat::kState: return readStatePacking(path);
    case PackingFormat::kCsv: return readCsvTable(path);
    case PackingFormat::kLammpsData: return readLammpsData(path);
  }
  throw InputError(path + ": unknown packing format");
}

void writePacking(const std::string& path, const Packing& packing, const std::string& program_version) {
  switch (formatForOutput(path)) {
    case PackingFormat::kState: log::writeStateFile(path, stateFromPacking(packing), program_version); return;
    case PackingFormat::kCsv: writeCsvTable(path, packing); return;
    case PackingFormat::kLammpsData: writeLammpsData(path, packing); return;
  }
}

}  // namespace grainlog
