#include "hdf5_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "atomic_file.h"

#include "grainlog/log_format/hdf5_lock.h"
#include "grainlog/log_format/state_file.h"

namespace grainlog::log {

std::unique_lock<std::recursive_mutex> lockHdf5() {
  static std::recursive_mutex library;
  return std::unique_lock<std::recursive_mutex>(library);
}

}  // namespace grainlog::log

namespace grainlog::log::h5 {
namespace {

// Native memory type and fixed little-endian file type of each element type.
template <typename T>
struct Types;
template <>
struct Types<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct Types<uint64_t> {
  static hid_t memory() { return H5T_NATIVE_UINT64; }
  static hid_t file() { return H5T_STD_U64LE; }
};
template <>
struct Types<int64_t> {
  static hid_t memory() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
};
template <>
struct Types<uint32_t> {
  static hid_t memory() { return H5T_NATIVE_UINT32; }
  static hid_t file() { return H5T_STD_U32LE; }
};
template <>
struct Types<int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <>
struct Types<uint8_t> {
  static hid_t memory() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
};

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw FormatError(file + ": " + what);
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw FormatError("HDF5 write failed: " + what);
}

// Object creation properties with time stamps off (byte-identical files).
Handle untimedCreationList(hid_t cls) {
  Handle plist(H5Pcreate(cls), H5Pclose);
  H5Pset_obj_track_times(plist.id(), 0);
  return plist;
}

Handle simpleSpace(size_t rows, size_t cols) {
  hsize_t dims[2] = {rows, cols};
  return Handle(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
}

}  // namespace

void silenceLibraryErrors() {
  // Before the library starts (this is the first call of every path into
  // it): no termination handler at exit. A file whose flush failed (a full
  // disk) cannot be closed, and HDF5 1.10's exit handler crashes closing
  // it; every file that can be closed is closed by its Handle.
  static const bool no_exit_handler = H5dont_atexit() >= 0;
  (void)no_exit_handler;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Handle createFile(const std::string& path) {
  Handle fcpl = untimedCreationList(H5P_FILE_CREATE);
  // The 1.10 file format indexes a single-chunk dataset without a B-tree:
  // small compressed snapshots stay small (readable by HDF5 >= 1.10).
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.valid() || H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V110, H5F_LIBVER_LATEST) < 0)
    throw FormatError(path + ": cannot set the HDF5 format version");
  errno = 0;
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id()), H5Fclose);
  // HDF5 leaves the failed system call's errno (a full disk: ENOSPC).
  if (!file.valid())
    throw FormatError(path + ": cannot create the file" +
                      (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
  return file;
}

Handle createGroup(hid_t parent, const std::string& name) {
  Handle gcpl = untimedCreationList(H5P_GROUP_CREATE);
  Handle group(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) throw FormatError("HDF5 write failed: group " + name);
  return group;
}

// Every array is stored as one chunk with a Fletcher-32 checksum, so a
// damaged byte is a read error, never a wrong value (HDF5 checksums its
// own metadata); arrays of a grain or contact per row are also
// byte-shuffled and deflated (h5py and h5dump read them transparently):
// snapshots are written thousands of times per run.
void protectAndCompress(hid_t dcpl, size_t rows, size_t cols, Storage storage) {
  if (rows * cols == 0) return;  // nothing to protect; HDF5 cannot chunk it
  constexpr size_t kCompressFrom = 64;
  const hsize_t chunk[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  if (H5Pset_chunk(dcpl, cols > 1 ? 2 : 1, chunk) < 0) throw FormatError("HDF5: cannot set up chunks");
  if (storage == Storage::kDeflate && rows * cols >= kCompressFrom &&
      (H5Pset_shuffle(dcpl) < 0 || H5Pset_deflate(dcpl, 1) < 0))
    throw FormatError("HDF5: cannot set up compression");
  if (H5Pset_fletcher32(dcpl) < 0) throw FormatError("HDF5: cannot set up checksums");
}

namespace {

// A dataset of file type `file_type` from memory of type `memory_type`
// (HDF5 converts between them).
void writeDataset(hid_t parent, const std::string& name, const void* data, size_t rows, size_t cols, Storage storage,
                  hid_t file_type, hid_t memory_type) {
  Handle space = simpleSpace(rows, cols);
  Handle dcpl = untimedCreationList(H5P_DATASET_CREATE);
  protectAndCompress(dcpl.id(), rows, cols, storage);
  Handle set(H5Dcreate2(parent, name.c_str(), file_type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) throw FormatError("HDF5 write failed: dataset " + name);
  if (rows * cols > 0) check(H5Dwrite(set.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

}  // namespace

template <typename T>
void writeArray(hid_t parent, const std::string& name, const T* data, size_t rows, size_t cols, Storage storage) {
  writeDataset(parent, name, data, rows, cols, storage, Types<T>::file(), Types<T>::memory());
}

void writeFloatArray(hid_t parent, const std::string& name, const double* data, size_t rows, size_t cols,
                     Storage storage, FloatWidth width) {
  // HDF5 rounds to nearest when it converts float64 to float32.
  writeDataset(parent, name, data, rows, cols, storage, width == FloatWidth::k32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE,
               H5T_NATIVE_DOUBLE);
}

template <typename T>
void writeAttribute(hid_t object, const std::string& name, const T* data, size_t count) {
  Handle space = simpleSpace(count, 1);
  Handle attr(H5Acreate2(object, name.c_str(), Types<T>::file(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) throw FormatError("HDF5 write failed: attribute " + name);
  check(H5Awrite(attr.id(), Types<T>::memory(), data), name);
}

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.id(), H5T_STR_NULLPAD);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(object, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) throw FormatError("HDF5 write failed: attribute " + name);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr.id(), type.id(), padded.data()), name);
}

Handle openFile(const std::string& path) {
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail(path, "not a readable HDF5 file (missing, truncated or damaged)");
  return file;
}

Handle openGroup(hid_t parent, const std::string& name, const std::string& file) {
  if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) fail(file, "missing group /" + name);
  Handle group(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail(file, "cannot open group /" + name);
  return group;
}

template <typename T>
std::vector<T> readArray(hid_t parent, const std::string& name, const std::string& file, long rows, size_t cols) {
  if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) fail(file, "missing dataset " + name);
  Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail(file, "cannot open dataset " + name);
  Handle space(H5Dget_space(set.id()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id(), dims, nullptr) < 0)
    fail(file, "dataset " + name + " has an unexpected shape");
  const size_t got_cols = rank == 2 ? dims[1] : 1;
  if (got_cols != cols || (rows >= 0 && dims[0] != static_cast<hsize_t>(rows)))
    fail(file, "dataset " + name + " has " + std::to_string(dims[0]) + " x " + std::to_string(got_cols) +
                   " elements, expected " + std::to_string(rows) + " x " + std::to_string(cols));
  std::vector<T> out(dims[0] * cols);
  if (!out.empty() && H5Dread(set.id(), Types<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(file, "cannot read dataset " + name + " (damaged?)");
  return out;
}

bool hasAttribute(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

template <typename T>
void readAttribute(hid_t object, const std::string& name, const std::string& file, T* data, size_t count) {
  if (!hasAttribute(object, name)) fail(file, "missing attribute " + name);
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(attr.id()), H5Sclose);
  if (static_cast<size_t>(H5Sget_simple_extent_npoints(space.id())) != count)
    fail(file, "attribute " + name + " has the wrong number of values");
  if (H5Aread(attr.id(), Types<T>::memory(), data) < 0) fail(file, "cannot read attribute " + name);
}

std::string readStringAttribute(hid_t object, const std::string& name, const std::string& file) {
  if (!hasAttribute(object, name)) fail(file, "missing attribute " + name);
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.id()), H5Tclose);
  if (H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()) > 0)
    fail(file, "attribute " + name + " is not a fixed-length string");
  constexpr size_t kMaxString = 16u << 20;  // a damaged size must not allocate gigabytes
  const size_t size = H5Tget_size(type.id());
  if (size == 0 || size > kMaxString) fail(file, "attribute " + name + " has an impossible length");
  std::string value(size, '\0');
  if (H5Aread(attr.id(), type.id(), value.data()) < 0) fail(file, "cannot read attribute " + name);
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

void writeFileAtomically(const std::string& path, const std::function<void(hid_t root)>& fill) {
  silenceLibraryErrors();
  const std::string temporary = temporaryPathFor(path);
  try {
    Handle file = createFile(temporary);
    fill(file.id());
    if (H5Fflush(file.id(), H5F_SCOPE_GLOBAL) < 0)
      throw FormatError(temporary + ": flush failed (" + std::strerror(errno) + ")");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  publishFile(temporary, path);
}

namespace {

// The root attribute format_version (major, minor) of a file of ours;
// throws FormatError naming both versions if the major is newer than
// `reader_major`. `what` names the format ("state format").
std::array<int32_t, 2> checkedFormatVersion(hid_t root, const std::string& path, const std::string& what,
                                            int reader_major) {
  std::array<int32_t, 2> version{};
  readAttribute(root, "format_version", path, version);
  if (version[0] > reader_major)
    throw FormatError(path + ": " + what + " " + std::to_string(version[0]) + "." + std::to_string(version[1]) +
                      " is newer than this build reads (" + std::to_string(reader_major) + ".x); use a newer grainlog");
  return version;
}

}  // namespace

Handle openOurFile(const std::string& path, const OurFormat& kind, std::array<int32_t, 2>* version) {
  silenceLibraryErrors();
  if (!looksLikeHdf5(path)) throw FormatError(path + ": " + kind.if_not_hdf5);
  Handle file = openFile(path);
  const hid_t root = file.id();
  if (!hasAttribute(root, "format") || readStringAttribute(root, "format", path) != kind.format)
    throw FormatError(path + ": an HDF5 file, but not " + kind.name + " (no format = " + kind.format + ")");
  const std::array<int32_t, 2> found = checkedFormatVersion(root, path, kind.version_label, kind.reader_major);
  if (version) *version = found;
  return file;
}

#define GRAINLOG_INSTANTIATE(T)                                                                      \
  template void writeArray<T>(hid_t, const std::string&, const T*, size_t, size_t, Storage);         \
  template void writeAttribute<T>(hid_t, const std::string&, const T*, size_t);                      \
  template std::vector<T> readArray<T>(hid_t, const std::string&, const std::string&, long, size_t); \
  template void readAttribute<T>(hid_t, const std::string&, const std::string&, T*, size_t);
GRAINLOG_INSTANTIATE(double)
GRAINLOG_INSTANTIATE(uint64_t)
GRAINLOG_INSTANTIATE(int64_t)
GRAINLOG_INSTANTIATE(uint32_t)
GRAINLOG_INSTANTIATE(int32_t)
GRAINLOG_INSTANTIATE(uint8_t)
#undef GRAINLOG_INSTANTIATE

}  // namespace grainlog::log::h5
