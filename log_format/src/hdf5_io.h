// Thin RAII over the HDF5 C API, internal to log_format. The C API is used
// because the 1.10 C++ API cannot switch off object time stamps on groups,
// and time stamps would make two identical runs write different bytes.
#pragma once

#include <hdf5.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace grainlog::log::h5 {

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = -1;
    return *this;
  }
  ~Handle() { reset(); }
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

// Silences HDF5's own error printing; our errors say what went wrong.
void silenceLibraryErrors();

// What marks a file as one of our formats: its root attribute `format`, and
// a major version this build reads.
struct OurFormat {
  std::string format;         // the root attribute's value, "grainlog-state"
  std::string name;           // in messages: "a grainlog state file"
  std::string if_not_hdf5;    // the message when the file is no HDF5 file at all
  std::string version_label;  // in messages: "state format"
  int reader_major;
};

// Opens `path` for reading as a file of `kind`; throws FormatError naming
// the file when it is not one, or is too new. `version`, if given, gets
// the file's (major, minor).
Handle openOurFile(const std::string& path, const OurFormat& kind, std::array<int32_t, 2>* version = nullptr);

// --- writing -------------------------------------------------------------
Handle createFile(const std::string& path);

// Writes an HDF5 file atomically: `fill` writes the root group of a
// temporary file beside `path`, which is then flushed, closed and published
// (atomic_file.h); on failure the temporary is removed.
void writeFileAtomically(const std::string& path, const std::function<void(hid_t root)>& fill);
Handle createGroup(hid_t parent, const std::string& name);

// Every array carries a Fletcher-32 checksum. kDeflate also shuffles and
// deflates it; kRaw is for float64 data with random mantissas (positions,
// velocities, contact forces), which deflate shrinks by under 15% at most of
// a snapshot's writing time (docs/log.md).
enum class Storage { kDeflate, kRaw };

// How wide a float64 array is kept in the file. k32 rounds each value to
// the nearest float32 (reduced-precision snapshots); reading it back with
// readArray<double> gives that float32 value as a double.
enum class FloatWidth { k64, k32 };

template <typename T>
void writeArray(hid_t parent, const std::string& name, const T* data, size_t rows, size_t cols = 1,
                Storage storage = Storage::kDeflate);
void writeFloatArray(hid_t parent, const std::string& name, const double* data, size_t rows, size_t cols,
                     Storage storage, FloatWidth width);
inline void writeFloatArray(hid_t parent, const std::string& name, const std::vector<double>& v, Storage storage,
                            FloatWidth width) {
  writeFloatArray(parent, name, v.data(), v.size(), 1, storage, width);
}
template <typename T>
void writeArray(hid_t parent, const std::string& name, const std::vector<T>& v, Storage storage = Storage::kDeflate) {
  writeArray(parent, name, v.data(), v.size(), 1, storage);
}
template <typename T>
void writeAttribute(hid_t object, const std::string& name, const T* data, size_t count);
template <typename T>
void writeAttribute(hid_t object, const std::string& name, const T& value) {
  writeAttribute(object, name, &value, 1);
}
template <typename T, size_t N>
void writeAttribute(hid_t object, const std::string& name, const std::array<T, N>& value) {
  writeAttribute(object, name, value.data(), N);
}
void writeStringAttribute(hid_t object, const std::string& name, const std::string& value);

// --- reading (throws FormatError naming the file and the object) ----------
Handle openFile(const std::string& path);
Handle openGroup(hid_t parent, const std::string& name, const std::string& file);

// Reads a dataset of `rows` x `cols` elements; rows = -1 accepts any.
template <typename T>
std::vector<T> readArray(hid_t parent, const std::string& name, const std::string& file, long rows, size_t cols = 1);
template <typename T>
void readAttribute(hid_t object, const std::string& name, const std::string& file, T* data, size_t count);
template <typename T>
T readAttribute(hid_t object, const std::string& name, const std::string& file) {
  T value{};
  readAttribute(object, name, file, &value, 1);
  return value;
}
template <typename T, size_t N>
void readAttribute(hid_t object, const std::string& name, const std::string& file, std::array<T, N>& value) {
  readAttribute(object, name, file, value.data(), N);
}
std::string readStringAttribute(hid_t object, const std::string& name, const std::string& file);
bool hasAttribute(hid_t object, const std::string& name);

}  // namespace grainlog::log::h5
