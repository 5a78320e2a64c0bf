// ParaView and VTK: two series, grains.pvd and contacts.pvd, with per
// snapshot grains_STEP.vtu (a vertex per grain with radius, diameter,
// velocity, fluctuating velocity, spin, force, torque and id; show them
// with a Sphere glyph scaled by `diameter`; the cell's sides and their
// rates as field data `cell` and `cell_rate`) and contacts_STEP.vtu (one line per contact,
// from a grain to its partner's nearest image, with normal_force,
// tangential_force and sliding). Binary XML: every array in one raw
// appended block after the header (VTK's "appended" format, UInt64 sizes).
#include <cstring>
#include <filesystem>
#include <map>
#include <vector>

#include "grainlog/reanalysis/export/snapshot_export.h"
#include "text_output.h"

#if __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the VTK files declare byte_order=LittleEndian and are written from memory as it is"
#endif

namespace grainlog::reanalysis {
namespace {

template <typename T>
const char* vtkType();
template <>
const char* vtkType<double>() {
  return "Float64";
}
template <>
const char* vtkType<uint32_t>() {
  return "UInt32";
}
template <>
const char* vtkType<int64_t>() {
  return "Int64";
}
template <>
const char* vtkType<uint8_t>() {
  return "UInt8";
}

// An UnstructuredGrid piece: arrays are declared in the XML with their
// offset into the appended block, which follows as (size, bytes) pairs.
class VtuWriter {
 public:
  template <typename T>
  void add(const std::string& section, const std::string& name, int components, const std::vector<T>& values) {
    char entry[256];
    std::snprintf(entry, sizeof entry,
                  "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"appended\" offset=\"%zu\"/>\n",
                  vtkType<T>(), name.c_str(), components, appended_.size());
    sections_[section] += entry;
    append(values);
  }

  // A whole-dataset array of one tuple (VTK's FieldData).
  void addField(const std::string& name, const std::vector<double>& values) {
    char entry[256];
    std::snprintf(entry, sizeof entry,
                  "<DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" NumberOfComponents=\"%zu\" "
                  "format=\"appended\" offset=\"%zu\"/>\n",
                  name.c_str(), values.size(), appended_.size());
    sections_["field_data"] += entry;
    append(values);
  }

  void write(const std::string& path, size_t points, size_t cells, const std::string& point_attributes,
             const std::string& cell_attributes) const {
    TextFile f(path);
    f.write(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n<UnstructuredGrid>\n");
    if (!section("field_data").empty()) f.write("<FieldData>\n" + section("field_data") + "</FieldData>\n");
    f.print("<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", points, cells);
    f.write("<Points>\n" + section("points") + "</Points>\n");
    f.write("<PointData " + point_attributes + ">\n" + section("point_data") + "</PointData>\n");
    f.write("<CellData " + cell_attributes + ">\n" + section("cell_data") + "</CellData>\n");
    f.write("<Cells>\n" + section("cells") + "</Cells>\n");
    f.write("</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_");
    f.writeBytes(appended_.data(), appended_.size());
    f.write("\n</AppendedData>\n</VTKFile>\n");
    f.close();
  }

 private:
  template <typename T>
  void append(const std::vector<T>& values) {
    const uint64_t bytes = values.size() * sizeof(T);
    const char* size = reinterpret_cast<const char*>(&bytes);
    appended_.insert(appended_.end(), size, size + sizeof bytes);
    const char* data = reinterpret_cast<const char*>(values.data());
    appended_.insert(appended_.end(), data, data + bytes);
  }
  std::string section(const std::string& name) const {
    const auto it = sections_.find(name);
    return it == sections_.end() ? std::string() : it->second;
  }
  std::map<std::string, std::string> sections_;
  std::vector<char> appended_;
};

// x, y, 0 per point.
std::vector<double> flat(const std::vector<Vec2>& points) {
  std::vector<double> xyz;
  for (const Vec2& p : points) xyz.insert(xyz.end(), {p[0], p[1], 0.0});
  return xyz;
}

void writeGrains(const SnapshotView& v, const std::string& path) {
  const size_t n = v.grainCount();
  const log::StateRecord& s = v.state();
  std::vector<Vec2> position, velocity, fluctuating, force;
  std::vector<double> diameter;
  std::vector<int64_t> connectivity, offsets;
  for (size_t k = 0; k < n; ++k) {
    position.push_back(v.position(k));
    velocity.push_back(v.velocity(k));
    fluctuating.push_back({s.ux[k], s.uy[k]});
    force.push_back({s.fx[k], s.fy[k]});
    diameter.push_back(2.0 * s.radius[k]);
    connectivity.push_back(static_cast<int64_t>(k));
    offsets.push_back(static_cast<int64_t>(k + 1));
  }
  VtuWriter w;
  w.add("points", "Points", 3, flat(position));
  w.add("point_data", "radius", 1, s.radius);
  w.add("point_data", "diameter", 1, diameter);
  w.add("point_data", "velocity", 3, flat(velocity));
  w.add("point_data", "fluctuating_velocity", 3, flat(fluctuating));
  w.add("point_data", "spin", 1, s.spin);
  w.add("point_data", "force", 3, flat(force));
  w.add("point_data", "torque", 1, s.torque);
  w.add("point_data", "id", 1, s.id);
  w.addField("cell", {s.cell.h[0], s.cell.h[1]});
  w.addField("cell_rate", {s.cell.hdot[0], s.cell.hdot[1]});
  w.add("cells", "connectivity", 1, connectivity);
  w.add("cells", "offsets", 1, offsets);
  w.add("cells", "types", 1, std::vector<uint8_t>(n, 1));  // VTK_VERTEX
  w.write(path, n, n, "Scalars=\"diameter\" Vectors=\"velocity\"", "");
}

void writeContacts(const SnapshotView& v, const std::string& path) {
  const auto& contacts = v.contacts();
  const size_t m = contacts.size();
  std::vector<Vec2> ends;
  std::vector<double> fn, ft;
  std::vector<uint8_t> sliding;
  std::vector<int64_t> connectivity, offsets;
  for (size_t p = 0; p < m; ++p) {
    const ContactView& c = contacts[p];
    const Vec2 a = v.position(c.a);
    ends.push_back(a);
    ends.push_back({a[0] + c.branch[0], a[1] + c.branch[1]});
    fn.push_back(c.fn);
    ft.push_back(c.ft);
    sliding.push_back(c.sliding ? 1 : 0);
    connectivity.insert(connectivity.end(), {static_cast<int64_t>(2 * p), static_cast<int64_t>(2 * p + 1)});
    offsets.push_back(static_cast<int64_t>(2 * p + 2));
  }
  VtuWriter w;
  w.add("points", "Points", 3, flat(ends));
  w.add("cell_data", "normal_force", 1, fn);
  w.add("cell_data", "tangential_force", 1, ft);
  w.add("cell_data", "sliding", 1, sliding);
  w.add("cells", "connectivity", 1, connectivity);
  w.add("cells", "offsets", 1, offsets);
  w.add("cells", "types", 1, std::vector<uint8_t>(m, 3));  // VTK_LINE
  w.write(path, 2 * m, m, "", "Scalars=\"normal_force\"");
}

// One .pvd collection: the time steps of one kind of file.
class Series {
 public:
  explicit Series(std::string path) : path_(std::move(path)) {}
  void add(double time, const std::string& file) {
    char entry[512];
    std::snprintf(entry, sizeof entry, "<DataSet timestep=\"%.17g\" part=\"0\" file=\"%s\"/>\n", time, file.c_str());
    entries_ += entry;
  }
  std::string write() const {
    TextFile pvd(path_);
    pvd.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n" + entries_ +
              "</Collection>\n</VTKFile>\n");
    pvd.close();
    return path_;
  }

 private:
  std::string path_, entries_;
};

class VtkExporter : public SnapshotExporter {
 public:
  explicit VtkExporter(const std::string& dir)
      : dir_(dir), grains_(dir + "/grains.pvd"), contacts_(dir + "/contacts.pvd") {
    std::filesystem::create_directories(dir);
  }

  void add(const SnapshotView& v, double time) override {
    const int64_t step = v.state().step;
    const std::string grains = stepName("grains_", step, ".vtu"), contacts = stepName("contacts_", step, ".vtu");
    writeGrains(v, dir_ + "/" + grains);
    writeContacts(v, dir_ + "/" + contacts);
    files_.push_back(dir_ + "/" + grains);
    files_.push_back(dir_ + "/" + contacts);
    grains_.add(time, grains);
    contacts_.add(time, contacts);
  }

  std::vector<std::string> finish() override {
    files_.push_back(grains_.write());
    files_.push_back(contacts_.write());
    return files_;
  }

 private:
  std::string dir_;
  Series grains_, contacts_;
  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<SnapshotExporter> makeVtkExporter(const std::string& out_dir) {
  return std::make_unique<VtkExporter>(out_dir);
}

}  // namespace grainlog::reanalysis
