// Spreadsheets: per snapshot grains_STEP.csv (every grain column: position,
// radius, mass, total and fluctuating velocity, spin, images, unwrapped
// position, net force and torque) and contacts_STEP.csv, and snapshots.csv
// listing step, time and the cell of each.
#include <filesystem>

#include "grainlog/reanalysis/export/snapshot_export.h"
#include "text_output.h"

namespace grainlog::reanalysis {
namespace {

class CsvExporter : public SnapshotExporter {
 public:
  explicit CsvExporter(const std::string& dir)
      : dir_(dir), index_((std::filesystem::create_directories(dir), dir + "/snapshots.csv")) {
    index_.write("step,time,hx,hy,hdot_x,hdot_y,grains_file,contacts_file\n");
  }

  void add(const SnapshotView& v, double time) override {
    const log::StateRecord& s = v.state();
    const std::string grains = stepName("grains_", s.step, ".csv"), contacts = stepName("contacts_", s.step, ".csv");
    TextFile g(dir_ + "/" + grains);
    g.write("id,x,y,radius,mass,vx,vy,ux,uy,spin,image_x,image_y,x_unwrapped,y_unwrapped,fx,fy,torque\n");
    for (size_t k = 0; k < v.grainCount(); ++k) {
      const Vec2 r = v.position(k), vel = v.velocity(k), w = v.unwrapped(k);
      g.print("%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.id[k],
              r[0], r[1], s.radius[k], s.mass[k], vel[0], vel[1], s.ux[k], s.uy[k], s.spin[k], s.image_x[k],
              s.image_y[k], w[0], w[1], s.fx[k], s.fy[k], s.torque[k]);
    }
    g.close();
    TextFile c(dir_ + "/" + contacts);
    c.write("i,j,fn,ft,sliding,branch_x,branch_y\n");
    for (const ContactView& k : v.contacts())
      c.print("%u,%u,%.17g,%.17g,%d,%.17g,%.17g\n", k.id_a, k.id_b, k.fn, k.ft, k.sliding ? 1 : 0, k.branch[0],
              k.branch[1]);
    c.close();
    index_.print("%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%s\n", static_cast<long long>(s.step), time, s.cell.h[0],
                 s.cell.h[1], s.cell.hdot[0], s.cell.hdot[1], grains.c_str(), contacts.c_str());
    files_.push_back(g.path());
    files_.push_back(c.path());
  }

  std::vector<std::string> finish() override {
    index_.close();
    files_.push_back(index_.path());
    return files_;
  }

 private:
  std::string dir_;
  TextFile index_;
  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<SnapshotExporter> makeCsvExporter(const std::string& out_dir) {
  return std::make_unique<CsvExporter>(out_dir);
}

}  // namespace grainlog::reanalysis
