// OVITO, VMD and MDAnalysis: one LAMMPS text dump, dump.lammpsdump (the
// extension MDAnalysis reads as a LAMMPS dump without a format argument), a
// frame per snapshot. Ids are 1-based as in LAMMPS (grain id + 1);
// positions are wrapped, ix iy the image counters; z is 0 in a slab of the
// largest diameter (z from -Rmax to Rmax, the H5MD box's side), vz and fz
// 0; mass is the grain's (2D: pi R^2). No ITEM: TIME (LAMMPS's dump_modify
// time): the dump readers of Debian's MDAnalysis take the first line of a
// frame for ITEM: TIMESTEP; the time is the step times the header's dt.
#include <algorithm>
#include <filesystem>

#include "grainlog/reanalysis/export/snapshot_export.h"
#include "text_output.h"

namespace grainlog::reanalysis {
namespace {

class LammpsDumpExporter : public SnapshotExporter {
 public:
  explicit LammpsDumpExporter(const std::string& dir)
      : file_((std::filesystem::create_directories(dir), dir + "/dump.lammpsdump")) {}

  void add(const SnapshotView& v, double) override {
    const log::StateRecord& s = v.state();
    if (largest_radius_ == 0.0) largest_radius_ = *std::max_element(s.radius.begin(), s.radius.end());
    const Vec2 h = v.cellSize();
    file_.print(
        "ITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS pp pp ff\n0 %.17g\n0 %.17g\n"
        "%.17g %.17g\nITEM: ATOMS id type mass radius x y z vx vy vz ix iy omegaz fx fy fz\n",
        static_cast<long long>(s.step), v.grainCount(), h[0], h[1], -largest_radius_, largest_radius_);
    for (size_t k = 0; k < v.grainCount(); ++k) {
      const Vec2 r = v.position(k), u = v.velocity(k);
      file_.print("%u 1 %.17g %.17g %.17g %.17g 0 %.17g %.17g 0 %d %d %.17g %.17g %.17g 0\n", s.id[k] + 1, s.mass[k],
                  s.radius[k], r[0], r[1], u[0], u[1], s.image_x[k], s.image_y[k], s.spin[k], s.fx[k], s.fy[k]);
    }
  }

  std::vector<std::string> finish() override {
    file_.close();
    return {file_.path()};
  }

 private:
  TextFile file_;
  double largest_radius_ = 0.0;  // the slab's half thickness, of the first frame's grains
};

}  // namespace

std::unique_ptr<SnapshotExporter> makeLammpsDumpExporter(const std::string& out_dir) {
  return std::make_unique<LammpsDumpExporter>(out_dir);
}

}  // namespace grainlog::reanalysis
