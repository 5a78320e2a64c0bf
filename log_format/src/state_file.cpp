#include "grainlog/log_format/state_file.h"
#include "grainlog/log_format/hdf5_lock.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "grainlog/vocabulary/units.h"
#include "hdf5_io.h"

namespace grainlog::log {
namespace {

constexpr const char* kFormatName = "grainlog-state";

// SoA pairs <-> N x 2 datasets.
std::vector<double> interleave(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(2 * a.size());
  for (size_t k = 0; k < a.size(); ++k) {
    out[2 * k] = a[k];
    out[2 * k + 1] = b[k];
  }
  return out;
}
std::vector<int32_t> interleave(const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
  std::vector<int32_t> out(2 * a.size());
  for (size_t k = 0; k < a.size(); ++k) {
    out[2 * k] = a[k];
    out[2 * k + 1] = b[k];
  }
  return out;
}
template <typename T>
void split(const std::vector<T>& in, std::vector<T>& a, std::vector<T>& b) {
  a.resize(in.size() / 2);
  b.resize(in.size() / 2);
  for (size_t k = 0; k < a.size(); ++k) {
    a[k] = in[2 * k];
    b[k] = in[2 * k + 1];
  }
}

void writeCell(hid_t root, const StateRecord& s) {
  h5::Handle cell = h5::createGroup(root, "cell");
  const CellRecord& c = s.cell;
  h5::writeAttribute(cell.id(), "h", c.h);
  h5::writeAttribute(cell.id(), "hdot", c.hdot);
  h5::writeAttribute(cell.id(), "hddot", c.hddot);
  h5::writeAttribute(cell.id(), "control", c.control);
  h5::writeAttribute(cell.id(), "stress_start", c.stress_start);
  h5::writeAttribute(cell.id(), "stress_increment", c.stress_increment);
  h5::writeAttribute(cell.id(), "ramp_step", c.ramp_step);
  h5::writeAttribute(cell.id(), "strain_rate", c.strain_rate);
  h5::writeAttribute(cell.id(), "mass", c.mass);
  h5::writeAttribute(cell.id(), "damping", c.damping);
  h5::writeAttribute(cell.id(), "max_strain_rate", c.max_strain_rate);
  h5::writeAttribute(cell.id(), "reference_h_y0", s.reference_h_y0);
  h5::writeAttribute(cell.id(), "reference_area0", s.reference_area0);
}

void readCell(hid_t root, const std::string& path, StateRecord& s) {
  h5::Handle cell = h5::openGroup(root, "cell", path);
  CellRecord& c = s.cell;
  h5::readAttribute(cell.id(), "h", path, c.h);
  h5::readAttribute(cell.id(), "hdot", path, c.hdot);
  h5::readAttribute(cell.id(), "hddot", path, c.hddot);
  h5::readAttribute(cell.id(), "control", path, c.control);
  h5::readAttribute(cell.id(), "stress_start", path, c.stress_start);
  h5::readAttribute(cell.id(), "stress_increment", path, c.stress_increment);
  h5::readAttribute(cell.id(), "ramp_step", path, c.ramp_step);
  h5::readAttribute(cell.id(), "strain_rate", path, c.strain_rate);
  c.mass = h5::readAttribute<double>(cell.id(), "mass", path);
  c.damping = h5::readAttribute<double>(cell.id(), "damping", path);
  c.max_strain_rate = h5::readAttribute<double>(cell.id(), "max_strain_rate", path);
  s.reference_h_y0 = h5::readAttribute<double>(cell.id(), "reference_h_y0", path);
  s.reference_area0 = h5::readAttribute<double>(cell.id(), "reference_area0", path);
  for (int a = 0; a < 2; ++a)
    if (!(c.h[a] > 0.0)) throw FormatError(path + ": /cell h must be positive");
}

// A reduced-precision record keeps its changing float arrays as float32;
// radii and masses, the packing's definition, stay exact.
h5::FloatWidth widthOf(const StateRecord& s) {
  return s.exact ? h5::FloatWidth::k64 : h5::FloatWidth::k32;
}

// The grains' changing state as datasets under /grains, declared once for
// the writer, the reader and FORMAT.md's table (which a test holds to
// kGrainStateDatasets): each one of GrainState's float64 or int32 arrays,
// or a pair of them as an N x 2 dataset; a float64 one that follows the
// record's precision is float32 in a reduced-precision record (radii and
// masses, the packing's definition, stay exact). In this order.
struct GrainStateDataset {
  const char* name;
  std::vector<double> GrainState::*real_x;  // a float64 column (or a pair's first), or
  std::vector<int32_t> GrainState::*integer_x;  // an int32 one
  std::vector<double> GrainState::*real_y;      // a pair's second column, or nullptr
  std::vector<int32_t> GrainState::*integer_y;
  h5::Storage storage;  // random-mantissa arrays raw, the rest deflated
  bool follows_precision;
  const char* name_in_format_1;  // its name in state formats 1.x, or nullptr
};

constexpr std::array<GrainStateDataset, 6> kGrainStateDatasets{{
    {"reduced_position", &GrainState::sx, nullptr, &GrainState::sy, nullptr, h5::Storage::kRaw, true, nullptr},
    {"image", nullptr, &GrainState::image_x, nullptr, &GrainState::image_y, h5::Storage::kDeflate, false, nullptr},
    {"fluctuating_velocity", &GrainState::ux, nullptr, &GrainState::uy, nullptr, h5::Storage::kRaw, true, "velocity"},
    {"spin", &GrainState::spin, nullptr, nullptr, nullptr, h5::Storage::kRaw, true, nullptr},
    {"force", &GrainState::fx, nullptr, &GrainState::fy, nullptr, h5::Storage::kDeflate, true, nullptr},
    {"torque", &GrainState::torque, nullptr, nullptr, nullptr, h5::Storage::kDeflate, true, nullptr},
}};

template <typename T>
std::vector<T> columnsOf(const GrainState& g, std::vector<T> GrainState::*x, std::vector<T> GrainState::*y) {
  return y ? interleave(g.*x, g.*y) : g.*x;
}

void writeGrainState(hid_t grains, const StateRecord& s) {
  const h5::FloatWidth width = widthOf(s);
  for (const GrainStateDataset& d : kGrainStateDatasets) {
    const size_t cols = (d.real_y || d.integer_y) ? 2 : 1;
    if (d.real_x) {
      const std::vector<double> values = columnsOf(s, d.real_x, d.real_y);
      h5::writeFloatArray(grains, d.name, values.data(), s.grainCount(), cols, d.storage,
                          d.follows_precision ? width : h5::FloatWidth::k64);
    } else {
      h5::writeArray(grains, d.name, columnsOf(s, d.integer_x, d.integer_y).data(), s.grainCount(), cols, d.storage);
    }
  }
}

template <typename T>
void readColumns(hid_t grains, const char* name, const std::string& path, long n, std::vector<T> GrainState::*x,
                 std::vector<T> GrainState::*y, StateRecord& s) {
  if (y)
    split(h5::readArray<T>(grains, name, path, n, 2), s.*x, s.*y);
  else
    s.*x = h5::readArray<T>(grains, name, path, n);
}

void readGrainState(hid_t grains, const std::string& path, const std::array<int32_t, 2>& version, long n,
                    StateRecord& s) {
  for (const GrainStateDataset& d : kGrainStateDatasets) {
    const char* name = version[0] < 2 && d.name_in_format_1 ? d.name_in_format_1 : d.name;
    if (d.real_x)
      readColumns(grains, name, path, n, d.real_x, d.real_y, s);
    else
      readColumns(grains, name, path, n, d.integer_x, d.integer_y, s);
  }
}

void writeGrains(hid_t root, const StateRecord& s) {
  h5::Handle g = h5::createGroup(root, "grains");
  h5::writeArray(g.id(), "id", s.id);
  // Random-mantissa float arrays are stored raw (h5::Storage).
  h5::writeArray(g.id(), "radius", s.radius, h5::Storage::kRaw);
  h5::writeArray(g.id(), "mass", s.mass, h5::Storage::kRaw);
  writeGrainState(g.id(), s);
}

void readGrains(hid_t root, const std::string& path, const std::array<int32_t, 2>& version, StateRecord& s) {
  h5::Handle g = h5::openGroup(root, "grains", path);
  s.id = h5::readArray<uint32_t>(g.id(), "id", path, -1);
  const long n = static_cast<long>(s.id.size());
  s.radius = h5::readArray<double>(g.id(), "radius", path, n);
  s.mass = h5::readArray<double>(g.id(), "mass", path, n);
  readGrainState(g.id(), path, version, n, s);
  for (long k = 0; k < n; ++k) {
    if (s.id[k] != static_cast<uint32_t>(k)) throw FormatError(path + ": /grains/id must list 0..N-1 in order");
    if (!(s.radius[k] > 0.0) || !(s.mass[k] > 0.0))
      throw FormatError(path + ": grain " + std::to_string(k) + " has a non-positive radius or mass");
  }
}

void writeContacts(hid_t root, const StateRecord& s) {
  h5::Handle c = h5::createGroup(root, "contacts");
  h5::writeArray(c.id(), "key", s.contact_key);
  h5::writeFloatArray(c.id(), "tangential_force", s.contact_ft, h5::Storage::kRaw, widthOf(s));
  h5::writeArray(c.id(), "flags", s.contact_flags);
  if (!s.contact_fn.empty()) h5::writeFloatArray(c.id(), "normal_force", s.contact_fn, h5::Storage::kRaw, widthOf(s));
}

void readContacts(hid_t root, const std::string& path, StateRecord& s) {
  h5::Handle c = h5::openGroup(root, "contacts", path);
  s.contact_key = h5::readArray<uint64_t>(c.id(), "key", path, -1);
  const long n = static_cast<long>(s.contact_key.size());
  s.contact_ft = h5::readArray<double>(c.id(), "tangential_force", path, n);
  s.contact_flags = h5::readArray<uint8_t>(c.id(), "flags", path, n);
  if (H5Lexists(c.id(), "normal_force", H5P_DEFAULT) > 0)
    s.contact_fn = h5::readArray<double>(c.id(), "normal_force", path, n);
  for (long p = 1; p < n; ++p)
    if (s.contact_key[p] <= s.contact_key[p - 1]) throw FormatError(path + ": /contacts/key must be ascending");
  for (uint64_t key : s.contact_key)
    if ((key >> 32) >= s.id.size() || (key & 0xffffffffu) >= s.id.size() || (key >> 32) >= (key & 0xffffffffu))
      throw FormatError(path + ": /contacts/key holds a pair that is not (lower id, higher id) of this packing");
}

void writeNeighbors(hid_t root, const StateRecord& s) {
  h5::Handle nb = h5::createGroup(root, "neighbors");
  // Only a resume reads the reference, and never from an inexact record.
  const size_t rows = s.exact ? s.neighbor_sx.size() : 0;
  h5::writeArray(nb.id(), "reference_position", interleave(s.neighbor_sx, s.neighbor_sy).data(), rows, 2,
                 h5::Storage::kRaw);
  h5::writeAttribute(nb.id(), "reference_h", s.neighbor_h);
}

void readNeighbors(hid_t root, const std::string& path, StateRecord& s) {
  h5::Handle nb = h5::openGroup(root, "neighbors", path);
  split(h5::readArray<double>(nb.id(), "reference_position", path, -1, 2), s.neighbor_sx, s.neighbor_sy);
  if (!s.neighbor_sx.empty() && s.neighbor_sx.size() != s.grainCount())
    throw FormatError(path + ": /neighbors/reference_position must be empty or hold every grain");
  h5::readAttribute(nb.id(), "reference_h", path, s.neighbor_h);
}

// The file, once it is known to be a state file of a version we read.
h5::Handle openStateFile(const std::string& path, std::array<int32_t, 2>* version = nullptr) {
  return h5::openOurFile(
      path, {kFormatName, "a grainlog state file", "not an HDF5 file", "state format", kStateFormatMajor}, version);
}

// The root attribute precision (state format 1.1 on; 1.0 files are exact).
bool exactPrecision(hid_t root, const std::string& path) {
  if (!h5::hasAttribute(root, "precision")) return true;
  const std::string precision = h5::readStringAttribute(root, "precision", path);
  if (precision != "float64" && precision != "float32")
    throw FormatError(path + ": precision = '" + precision + "' (float64 or float32 expected)");
  return precision == "float64";
}

}  // namespace

std::vector<StateDataset> grainStateDatasets() {
  std::vector<StateDataset> out;
  for (const GrainStateDataset& d : kGrainStateDatasets) {
    const bool pair = d.real_y || d.integer_y;
    out.push_back({std::string("/grains/") + d.name,
                   d.real_x ? (d.follows_precision ? "float64 or float32" : "float64") : "int32", pair ? "N x 2" : "N"});
  }
  return out;
}

bool isExactStateFile(const std::string& path) {
  const auto hdf5 = lockHdf5();
  h5::Handle file = openStateFile(path);
  return exactPrecision(file.id(), path);
}

std::string stateFileRunId(const std::string& path) {
  const auto hdf5 = lockHdf5();
  h5::Handle file = openStateFile(path);
  return h5::hasAttribute(file.id(), "run_id") ? h5::readStringAttribute(file.id(), "run_id", path) : "";
}

bool looksLikeHdf5(const std::string& path) {
  const auto hdf5 = lockHdf5();
  static constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8] = {};
  in.read(reinterpret_cast<char*>(head), 8);
  return in.gcount() == 8 && std::memcmp(head, kSignature, 8) == 0;
}

void writeStateFile(const std::string& path, const StateRecord& s, const std::string& program_version) {
  const auto hdf5 = lockHdf5();
  h5::writeFileAtomically(path, [&](hid_t root) {
    h5::writeStringAttribute(root, "format", kFormatName);
    h5::writeAttribute(root, "format_version", std::array<int32_t, 2>{kStateFormatMajor, kStateFormatMinor});
    h5::writeStringAttribute(root, "program_version", program_version);
    h5::writeStringAttribute(root, "phase", s.phase);
    if (!s.run_id.empty()) h5::writeStringAttribute(root, "run_id", s.run_id);
    h5::writeStringAttribute(root, "units", unitsDescription(s.radius, s.mass));
    h5::writeAttribute(root, "step", s.step);
    h5::writeAttribute(root, "phase_start_step", s.phase_start_step);
    h5::writeAttribute(root, "next_snapshot_eps1", s.next_snapshot_eps1);
    h5::writeAttribute(root, "dt", s.dt);
    h5::writeStringAttribute(root, "precision", s.exact ? "float64" : "float32");
    writeCell(root, s);
    writeGrains(root, s);
    writeContacts(root, s);
    writeNeighbors(root, s);
  });
}

StateRecord readStateFile(const std::string& path) {
  const auto hdf5 = lockHdf5();
  std::array<int32_t, 2> version{};
  h5::Handle file = openStateFile(path, &version);
  const hid_t root = file.id();
  StateRecord s;
  s.phase = h5::readStringAttribute(root, "phase", path);
  if (h5::hasAttribute(root, "run_id")) s.run_id = h5::readStringAttribute(root, "run_id", path);  // 2.1
  s.step = h5::readAttribute<int64_t>(root, "step", path);
  s.phase_start_step = h5::readAttribute<int64_t>(root, "phase_start_step", path);
  s.next_snapshot_eps1 = h5::readAttribute<double>(root, "next_snapshot_eps1", path);
  s.dt = h5::readAttribute<double>(root, "dt", path);
  s.exact = exactPrecision(root, path);
  readCell(root, path, s);
  readGrains(root, path, version, s);
  readContacts(root, path, s);
  readNeighbors(root, path, s);
  return s;
}

}  // namespace grainlog::log
