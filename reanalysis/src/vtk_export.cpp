// ParaView: per snapshot, grains_STEP.vtu (points with radius, velocity,
// spin, id; show them with the Glyph filter scaled by radius) and
// contacts_STEP.vtu (one line per contact, from a grain to its partner's
// nearest image, with fn, ft and the sliding flag); series.pvd lists both
// as parts of each time step. ASCII XML, so any VTK reader takes it.
#include <filesystem>

#include "grainlog/reanalysis/snapshot_export.h"
#include "text_output.h"

namespace grainlog::reanalysis {
namespace {

void writeGrains(const SnapshotView& v, const std::string& path) {
  const size_t n = v.grainCount();
  const log::StateRecord& s = v.state();
  TextFile f(path);
  f.print("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n<Points>\n"
          "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
          n, n);
  for (size_t k = 0; k < n; ++k) {
    const Vec2 r = v.position(k);
    f.print("%.17g %.17g 0\n", r[0], r[1]);
  }
  f.write("</DataArray>\n</Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  f.write("<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.print("%.17g\n", s.radius[k]);
  f.write("</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) {
    const Vec2 u = v.velocity(k);
    f.print("%.17g %.17g 0\n", u[0], u[1]);
  }
  f.write("</DataArray>\n<DataArray type=\"Float64\" Name=\"fluctuating_velocity\" NumberOfComponents=\"3\" "
          "format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.print("%.17g %.17g 0\n", s.ux[k], s.uy[k]);
  f.write("</DataArray>\n<DataArray type=\"Float64\" Name=\"spin\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.print("%.17g\n", s.spin[k]);
  f.write("</DataArray>\n<DataArray type=\"UInt32\" Name=\"id\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.print("%u\n", s.id[k]);
  f.write("</DataArray>\n</PointData>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.print("%zu\n", k);
  f.write("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.print("%zu\n", k + 1);
  f.write("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t k = 0; k < n; ++k) f.write("1\n");  // VTK_VERTEX
  f.write("</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  f.close();
}

void writeContacts(const SnapshotView& v, const std::string& path) {
  const auto& contacts = v.contacts();
  const size_t m = contacts.size();
  TextFile f(path);
  f.print("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n<Points>\n"
          "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
          2 * m, m);
  for (const ContactView& c : contacts) {
    const Vec2 a = v.position(c.a);
    f.print("%.17g %.17g 0\n%.17g %.17g 0\n", a[0], a[1], a[0] + c.branch[0], a[1] + c.branch[1]);
  }
  f.write("</DataArray>\n</Points>\n<CellData Scalars=\"normal_force\">\n");
  f.write("<DataArray type=\"Float64\" Name=\"normal_force\" format=\"ascii\">\n");
  for (const ContactView& c : contacts) f.print("%.17g\n", c.fn);
  f.write("</DataArray>\n<DataArray type=\"Float64\" Name=\"tangential_force\" format=\"ascii\">\n");
  for (const ContactView& c : contacts) f.print("%.17g\n", c.ft);
  f.write("</DataArray>\n<DataArray type=\"UInt8\" Name=\"sliding\" format=\"ascii\">\n");
  for (const ContactView& c : contacts) f.print("%d\n", c.sliding ? 1 : 0);
  f.write("</DataArray>\n</CellData>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (size_t p = 0; p < m; ++p) f.print("%zu %zu\n", 2 * p, 2 * p + 1);
  f.write("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (size_t p = 0; p < m; ++p) f.print("%zu\n", 2 * p + 2);
  f.write("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t p = 0; p < m; ++p) f.write("3\n");  // VTK_LINE
  f.write("</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  f.close();
}

class VtkExporter : public SnapshotExporter {
 public:
  explicit VtkExporter(const std::string& dir) : dir_(dir) { std::filesystem::create_directories(dir); }

  void add(const SnapshotView& v, double time) override {
    const int64_t step = v.state().step;
    const std::string grains = stepName("grains_", step, ".vtu"), contacts = stepName("contacts_", step, ".vtu");
    writeGrains(v, dir_ + "/" + grains);
    writeContacts(v, dir_ + "/" + contacts);
    files_.push_back(dir_ + "/" + grains);
    files_.push_back(dir_ + "/" + contacts);
    char entry[512];
    std::snprintf(entry, sizeof entry,
                  "<DataSet timestep=\"%.17g\" part=\"0\" file=\"%s\"/>\n<DataSet timestep=\"%.17g\" part=\"1\" "
                  "file=\"%s\"/>\n",
                  time, grains.c_str(), time, contacts.c_str());
    series_ += entry;
  }

  std::vector<std::string> finish() override {
    TextFile pvd(dir_ + "/series.pvd");
    pvd.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
    pvd.write(series_);
    pvd.write("</Collection>\n</VTKFile>\n");
    pvd.close();
    files_.push_back(pvd.path());
    return files_;
  }

 private:
  std::string dir_;
  std::string series_;
  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<SnapshotExporter> makeVtkExporter(const std::string& out_dir) {
  return std::make_unique<VtkExporter>(out_dir);
}

}  // namespace grainlog::reanalysis
