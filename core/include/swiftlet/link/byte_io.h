// Little-endian, bounds-checked byte reading and writing over caller-owned buffers. A read or
// write past the end never touches memory: it sets a sticky failure flag and yields zeros, so
// a decoder checks once at the end instead of after every field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace swiftlet::link {

class ByteWriter {
 public:
  ByteWriter(std::uint8_t* data, std::size_t capacity) : data_(data), capacity_(capacity) {}

  void u8(std::uint8_t v) { put(&v, 1); }
  void u16(std::uint16_t v) {
    const std::uint8_t b[2] = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8)};
    put(b, 2);
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void u64(std::uint64_t v) {
    u32(static_cast<std::uint32_t>(v));
    u32(static_cast<std::uint32_t>(v >> 32));
  }
  void bytes(const void* p, std::size_t n) { put(p, n); }
  void fail() { ok_ = false; }  // the caller found the value unencodable

  std::size_t size() const { return size_; }
  bool ok() const { return ok_; }
  std::uint8_t* data() const { return data_; }

 private:
  void put(const void* p, std::size_t n) {
    if (n == 0) return;  // an empty payload may come as a null pointer, which memcpy must not get
    if (!ok_ || n > capacity_ - size_) {
      ok_ = false;
      return;
    }
    std::memcpy(data_ + size_, p, n);
    size_ += n;
  }
  std::uint8_t* data_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool ok_ = true;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t u8() {
    std::uint8_t v = 0;
    get(&v, 1);
    return v;
  }
  std::uint16_t u16() {
    std::uint8_t b[2] = {0, 0};
    get(b, 2);
    return static_cast<std::uint16_t>(b[0] | (b[1] << 8));
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  std::uint64_t u64() {
    const std::uint64_t lo = u32();
    return lo | (static_cast<std::uint64_t>(u32()) << 32);
  }
  void bytes(void* out, std::size_t n) { get(out, n); }

  std::size_t remaining() const { return ok_ ? size_ - pos_ : 0; }
  std::size_t position() const { return pos_; }
  bool ok() const { return ok_; }

 private:
  void get(void* out, std::size_t n) {
    if (n == 0) return;
    if (!ok_ || n > size_ - pos_) {
      ok_ = false;
      std::memset(out, 0, n);
      return;
    }
    std::memcpy(out, data_ + pos_, n);
    pos_ += n;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace swiftlet::link
