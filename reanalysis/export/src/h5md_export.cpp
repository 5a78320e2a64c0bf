// MDAnalysis and VMD: one H5MD 1.1 file, trajectory.h5md, with the group
// /particles/trajectory (the name MDAnalysis looks for when it counts the
// atoms of a file opened alone, `Universe(path)`) holding the box with
// time-dependent edges and the time-dependent position, image, velocity
// (total: affine plus fluctuating) and force of every grain (each an H5MD
// element: step, time, value), plus the fixed id, radius and mass.
//
// The box is 3D, as MDAnalysis requires, and its edges the 3 x 3 matrix of
// box vectors (H5MD's general form, the one MDAnalysis reads): x and y
// periodic with the cell's sides, z not periodic ("none") with the largest
// diameter as its side;
// every z coordinate, velocity and force is 0. The units are the model's
// reduced ones (docs/model.md), named in /parameters attribute `units`:
// H5MD `unit` attributes would have to be SI names for MDAnalysis, which
// opens the file with convert_units=False.
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "grainlog/log_format/hdf5_lock.h"
#include "grainlog/reanalysis/export/snapshot_export.h"
#include "grainlog/vocabulary/units.h"

namespace grainlog::reanalysis {
namespace {

void check(herr_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("H5MD export: " + what + " failed");
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("H5MD export: " + what + " failed");
  return id;
}

void stringAttribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = checked(H5Tcopy(H5T_C_S1), "string type");
  H5Tset_size(type, value.size() + 1);
  const hid_t space = checked(H5Screate(H5S_SCALAR), "space");
  const hid_t attr = checked(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Awrite(attr, type, value.c_str()), name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

void fixedArray(hid_t parent, const char* name, hid_t type, const void* data, std::vector<hsize_t> dims) {
  const hid_t space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), name);
  const hid_t set = checked(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
  H5Dclose(set);
  H5Sclose(space);
}

// A dataset growing by one frame along its first axis.
class GrowingDataset {
 public:
  GrowingDataset(hid_t parent, const char* name, hid_t type, std::vector<hsize_t> frame)
      : type_(type), frame_(std::move(frame)) {
    std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{1};
    for (hsize_t d : frame_) {
      dims.push_back(d);
      max.push_back(d);
      chunk.push_back(d == 0 ? 1 : d);
    }
    const hid_t space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), name);
    const hid_t dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), name);
    check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), name);
    set_ = checked(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), name);
    H5Pclose(dcpl);
    H5Sclose(space);
  }
  ~GrowingDataset() { H5Dclose(set_); }
  GrowingDataset(const GrowingDataset&) = delete;
  GrowingDataset& operator=(const GrowingDataset&) = delete;

  void append(const void* data) {
    std::vector<hsize_t> dims{frames_ + 1}, start{frames_}, count{1};
    for (hsize_t d : frame_) {
      dims.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    check(H5Dset_extent(set_, dims.data()), "extend");
    const hid_t file_space = checked(H5Dget_space(set_), "space");
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), "select");
    const hid_t memory = checked(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), "space");
    check(H5Dwrite(set_, type_, memory, file_space, H5P_DEFAULT, data), "write");
    H5Sclose(memory);
    H5Sclose(file_space);
    ++frames_;
  }

 private:
  hid_t set_ = -1;
  hid_t type_;
  std::vector<hsize_t> frame_;
  hsize_t frames_ = 0;
};

// An H5MD time-dependent element: step, time and value.
class Element {
 public:
  Element(hid_t parent, const char* name, hid_t type, std::vector<hsize_t> frame)
      : group_(checked(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name)),
        step_(group_, "step", H5T_NATIVE_INT64, {}),
        time_(group_, "time", H5T_NATIVE_DOUBLE, {}),
        value_(group_, "value", type, std::move(frame)) {}
  ~Element() { H5Gclose(group_); }
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  void append(int64_t step, double time, const void* value) {
    step_.append(&step);
    time_.append(&time);
    value_.append(value);
  }

 private:
  hid_t group_;
  GrowingDataset step_, time_, value_;
};

class H5mdExporter : public SnapshotExporter {
 public:
  H5mdExporter(const std::string& dir, ExportProvenance provenance)
      : path_(dir + "/trajectory.h5md"), provenance_(std::move(provenance)) {
    std::filesystem::create_directories(dir);
    const auto hdf5 = log::lockHdf5();
    file_ = checked(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), path_);
  }
  ~H5mdExporter() override { close(); }

  void add(const SnapshotView& v, double time) override {
    const auto hdf5 = log::lockHdf5();
    const log::StateRecord& s = v.state();
    const size_t n = v.grainCount();
    if (!position_) start(v);
    if (n != grains_) throw std::runtime_error("H5MD export: snapshots with different grain counts");
    std::vector<double> r(3 * n, 0.0), vel(3 * n, 0.0), f(3 * n, 0.0);
    std::vector<int32_t> image(3 * n, 0);
    for (size_t k = 0; k < n; ++k) {
      const Vec2 p = v.position(k), u = v.velocity(k);
      r[3 * k] = p[0];
      r[3 * k + 1] = p[1];
      vel[3 * k] = u[0];
      vel[3 * k + 1] = u[1];
      f[3 * k] = s.fx[k];
      f[3 * k + 1] = s.fy[k];
      image[3 * k] = s.image_x[k];
      image[3 * k + 1] = s.image_y[k];
    }
    const Vec2 h = v.cellSize();
    const double edges[9] = {h[0], 0.0, 0.0, 0.0, h[1], 0.0, 0.0, 0.0, thickness_};
    edges_->append(s.step, time, edges);
    position_->append(s.step, time, r.data());
    image_->append(s.step, time, image.data());
    velocity_->append(s.step, time, vel.data());
    force_->append(s.step, time, f.data());
  }

  std::vector<std::string> finish() override {
    close();
    return {path_};
  }

 private:
  void start(const SnapshotView& v) {
    grains_ = v.grainCount();
    const hid_t h5md = checked(H5Gcreate2(file_, "h5md", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "h5md");
    const std::array<int32_t, 2> version{1, 1};
    const hsize_t two = 2;
    const hid_t vspace = checked(H5Screate_simple(1, &two, nullptr), "space");
    const hid_t vattr = checked(H5Acreate2(h5md, "version", H5T_NATIVE_INT32, vspace, H5P_DEFAULT, H5P_DEFAULT), "v");
    check(H5Awrite(vattr, H5T_NATIVE_INT32, version.data()), "version");
    H5Aclose(vattr);
    H5Sclose(vspace);
    const hid_t author = checked(H5Gcreate2(h5md, "author", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "author");
    stringAttribute(author, "name", provenance_.author);
    H5Gclose(author);
    const hid_t creator = checked(H5Gcreate2(h5md, "creator", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "creator");
    stringAttribute(creator, "name", "grainlog-reanalyze");
    stringAttribute(creator, "version", provenance_.creator_version);
    H5Gclose(creator);
    H5Gclose(h5md);
    const log::StateRecord& state = v.state();
    const hid_t parameters =
        checked(H5Gcreate2(file_, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "parameters");
    stringAttribute(parameters, "units",
                    log::unitsDescription(state.radius, state.mass) +
                        "; time unit Dmax sqrt(rho / sigma3); velocity: total (affine plus fluctuating); z: none (2D)");
    H5Gclose(parameters);
    thickness_ = 2.0 * *std::max_element(state.radius.begin(), state.radius.end());
    particles_ = checked(H5Gcreate2(file_, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "particles");
    all_ = checked(H5Gcreate2(particles_, "trajectory", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "trajectory");
    box_ = checked(H5Gcreate2(all_, "box", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "box");
    const int32_t dimension = 3;
    const hid_t scalar = checked(H5Screate(H5S_SCALAR), "space");
    const hid_t dattr = checked(H5Acreate2(box_, "dimension", H5T_NATIVE_INT32, scalar, H5P_DEFAULT, H5P_DEFAULT), "d");
    check(H5Awrite(dattr, H5T_NATIVE_INT32, &dimension), "dimension");
    H5Aclose(dattr);
    H5Sclose(scalar);
    const hid_t stype = checked(H5Tcopy(H5T_C_S1), "type");
    H5Tset_size(stype, 9);
    const hsize_t three = 3;
    const hid_t bspace = checked(H5Screate_simple(1, &three, nullptr), "space");
    const hid_t battr = checked(H5Acreate2(box_, "boundary", stype, bspace, H5P_DEFAULT, H5P_DEFAULT), "boundary");
    const char boundary[3][9] = {"periodic", "periodic", "none"};
    check(H5Awrite(battr, stype, boundary), "boundary");
    H5Aclose(battr);
    H5Sclose(bspace);
    H5Tclose(stype);
    const hsize_t n = grains_;
    edges_ = std::make_unique<Element>(box_, "edges", H5T_NATIVE_DOUBLE, std::vector<hsize_t>{3, 3});
    position_ = std::make_unique<Element>(all_, "position", H5T_NATIVE_DOUBLE, std::vector<hsize_t>{n, 3});
    image_ = std::make_unique<Element>(all_, "image", H5T_NATIVE_INT32, std::vector<hsize_t>{n, 3});
    velocity_ = std::make_unique<Element>(all_, "velocity", H5T_NATIVE_DOUBLE, std::vector<hsize_t>{n, 3});
    force_ = std::make_unique<Element>(all_, "force", H5T_NATIVE_DOUBLE, std::vector<hsize_t>{n, 3});
    fixedArray(all_, "id", H5T_NATIVE_UINT32, state.id.data(), {n});
    fixedArray(all_, "radius", H5T_NATIVE_DOUBLE, state.radius.data(), {n});
    fixedArray(all_, "mass", H5T_NATIVE_DOUBLE, state.mass.data(), {n});
  }

  void close() {
    const auto hdf5 = log::lockHdf5();
    edges_.reset();
    position_.reset();
    image_.reset();
    velocity_.reset();
    force_.reset();
    for (hid_t* g : {&box_, &all_, &particles_})
      if (*g >= 0) {
        H5Gclose(*g);
        *g = -1;
      }
    if (file_ >= 0) {
      H5Fclose(file_);
      file_ = -1;
    }
  }

  std::string path_;
  ExportProvenance provenance_;
  hid_t file_ = -1, particles_ = -1, all_ = -1, box_ = -1;
  size_t grains_ = 0;
  double thickness_ = 1.0;  // the box's z side: the largest diameter
  std::unique_ptr<Element> edges_, position_, image_, velocity_, force_;
};

}  // namespace

std::unique_ptr<SnapshotExporter> makeH5mdExporter(const std::string& out_dir, const ExportProvenance& provenance) {
  return std::make_unique<H5mdExporter>(out_dir, provenance);
}

}  // namespace grainlog::reanalysis
