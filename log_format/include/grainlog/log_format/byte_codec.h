// Little-endian byte encoding with variable-length integers, for the
// stream's record payloads. The reader checks every bound and throws
// FormatError instead of reading past the end.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace grainlog::log {

class ByteWriter {
 public:
  void putU8(uint8_t v) { bytes_.push_back(v); }
  void putU16(uint16_t v) { putFixed(v, 2); }
  void putU32(uint32_t v) { putFixed(v, 4); }
  void putU64(uint64_t v) { putFixed(v, 8); }
  void putI64(int64_t v) { putU64(static_cast<uint64_t>(v)); }
  void putF32(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    putU32(bits);
  }
  void putF64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    putU64(bits);
  }
  // LEB128: 7 bits a byte, high bit set on all but the last.
  void putVarint(uint64_t v) {
    while (v >= 0x80) {
      bytes_.push_back(static_cast<uint8_t>(v | 0x80));
      v >>= 7;
    }
    bytes_.push_back(static_cast<uint8_t>(v));
  }
  // Zig-zag maps small negative numbers to small codes.
  void putSigned(int64_t v) { putVarint((static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63)); }
  void putBytes(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  void putString(const std::string& s) {
    putVarint(s.size());
    putBytes(s.data(), s.size());
  }

  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  void putFixed(uint64_t v, int n) {
    for (int k = 0; k < n; ++k) bytes_.push_back(static_cast<uint8_t>(v >> (8 * k)));
  }
  std::vector<uint8_t> bytes_;
};

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size, std::string what)
      : p_(data), end_(data + size), what_(std::move(what)) {}
  explicit ByteReader(const std::vector<uint8_t>& v, std::string what)
      : ByteReader(v.data(), v.size(), std::move(what)) {}

  uint8_t getU8() { return static_cast<uint8_t>(getFixed(1)); }
  uint16_t getU16() { return static_cast<uint16_t>(getFixed(2)); }
  uint32_t getU32() { return static_cast<uint32_t>(getFixed(4)); }
  uint64_t getU64() { return getFixed(8); }
  int64_t getI64() { return static_cast<int64_t>(getU64()); }
  float getF32() {
    const uint32_t bits = getU32();
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
  }
  double getF64() {
    const uint64_t bits = getU64();
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  uint64_t getVarint();
  int64_t getSigned() {
    const uint64_t z = getVarint();
    return static_cast<int64_t>(z >> 1) ^ -static_cast<int64_t>(z & 1);
  }
  void getBytes(void* out, size_t n) {
    need(n);
    if (n > 0) std::memcpy(out, p_, n);  // an empty vector's data() may be null
    p_ += n;
  }
  std::string getString();
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }

 private:
  void need(size_t n) const;
  uint64_t getFixed(int n) {
    need(static_cast<size_t>(n));
    uint64_t v = 0;
    for (int k = 0; k < n; ++k) v |= static_cast<uint64_t>(p_[k]) << (8 * k);
    p_ += n;
    return v;
  }
  const uint8_t* p_;
  const uint8_t* end_;
  std::string what_;
};

}  // namespace grainlog::log
