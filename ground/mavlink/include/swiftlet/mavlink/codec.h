// MAVLink 2 payload codec, driven by each message's field list (messages.h): little-endian
// fields in wire order; extension fields after the base ones; decoding zero-fills whatever a
// (truncated or older) payload leaves out (mavlink-devguide guide/serialization.md).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include <boost/crc.hpp>

#include "swiftlet/mavlink/messages.h"

namespace swiftlet::mavlink {

inline constexpr std::size_t kMaxPayload = 255;

// CRC-16/MCRF4XX (MAVLink's "X.25" checksum: polynomial 0x1021, reflected, initial 0xFFFF,
// no final XOR), on Boost.CRC. Fed in pieces.
class Crc16 {
 public:
  void add(const std::uint8_t* data, std::size_t size) { crc_.process_bytes(data, size); }
  void add(std::uint8_t byte) { crc_.process_byte(byte); }
  std::uint16_t value() const { return crc_.checksum(); }

 private:
  boost::crc_optimal<16, 0x1021, 0xFFFF, 0x0000, true, true> crc_;
};

namespace detail {

template <class T>
struct Element {
  using type = T;
  static constexpr std::size_t count = 1;
};
template <class T, std::size_t N>
struct Element<std::array<T, N>> {
  using type = T;
  static constexpr std::size_t count = N;
};

template <class T>
constexpr const char* mavlink_type_name() {
  if constexpr (std::is_same_v<T, char>)
    return "char";
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return "uint8_t";
  else if constexpr (std::is_same_v<T, std::int8_t>)
    return "int8_t";
  else if constexpr (std::is_same_v<T, std::uint16_t>)
    return "uint16_t";
  else if constexpr (std::is_same_v<T, std::int16_t>)
    return "int16_t";
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return "uint32_t";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "int32_t";
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return "uint64_t";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "int64_t";
  else if constexpr (std::is_same_v<T, float>)
    return "float";
  else
    static_assert(std::is_same_v<T, double>, "not a MAVLink field type");
  return "double";
}

template <class T>
auto as_unsigned(T v) {
  if constexpr (std::is_same_v<T, float>)
    return std::bit_cast<std::uint32_t>(v);
  else if constexpr (std::is_same_v<T, double>)
    return std::bit_cast<std::uint64_t>(v);
  else
    return static_cast<std::make_unsigned_t<T>>(v);
}

struct Sizer {
  std::size_t base = 0, total = 0;
  bool in_extensions = false;
  void operator()(Extensions) { in_extensions = true; }
  template <class T>
  void operator()(const char*, const T&) {
    const std::size_t n = sizeof(typename Element<T>::type) * Element<T>::count;
    total += n;
    if (!in_extensions) base += n;
  }
};

struct Writer {
  std::uint8_t* out;
  std::size_t at = 0;
  void operator()(Extensions) {}
  template <class T>
  void put(T v) {
    auto u = as_unsigned(v);
    for (std::size_t i = 0; i < sizeof u; ++i) out[at++] = static_cast<std::uint8_t>(u >> (8 * i));
  }
  template <class T>
  void operator()(const char*, const T& f) {
    if constexpr (Element<T>::count == 1)
      put(f);
    else
      for (const auto& e : f) put(e);
  }
};

struct Reader {
  const std::uint8_t* in;
  std::size_t size;  // bytes present; the rest read as zero
  std::size_t at = 0;
  void operator()(Extensions) {}
  template <class T>
  T get() {
    using U = decltype(as_unsigned(T{}));
    U u = 0;
    for (std::size_t i = 0; i < sizeof u; ++i, ++at) {
      if (at < size) u = static_cast<U>(u | (static_cast<U>(in[at]) << (8 * i)));
    }
    if constexpr (std::is_floating_point_v<T>)
      return std::bit_cast<T>(u);
    else
      return static_cast<T>(u);
  }
  template <class T>
  void operator()(const char*, T& f) {
    if constexpr (Element<T>::count == 1)
      f = get<T>();
    else
      for (auto& e : f) e = get<typename Element<T>::type>();
  }
};

// CRC_EXTRA (serialization.md): the CRC of "NAME " and, per base field in wire order,
// "type " "name " and (arrays) the length as one byte; the two bytes XOR-ed.
struct CrcExtra {
  Crc16 crc;
  bool in_extensions = false;
  void text(const char* s) {
    for (; *s != '\0'; ++s) crc.add(static_cast<std::uint8_t>(*s));
    crc.add(static_cast<std::uint8_t>(' '));
  }
  void operator()(Extensions) { in_extensions = true; }
  template <class T>
  void operator()(const char* name, const T&) {
    if (in_extensions) return;
    text(mavlink_type_name<typename Element<T>::type>());
    text(name);
    if constexpr (Element<T>::count > 1) {
      crc.add(static_cast<std::uint8_t>(Element<T>::count));
    }
  }
};

}  // namespace detail

// Payload length without / with the extension fields.
struct PayloadLengths {
  std::size_t base = 0, full = 0;
};
template <class M>
PayloadLengths payload_lengths() {
  detail::Sizer s;
  M m{};
  M::fields(m, s);
  return {s.base, s.total};
}

// CRC_EXTRA from the field list (tests compare it with M::kCrcExtra, taken from the XML).
template <class M>
std::uint8_t computed_crc_extra() {
  detail::CrcExtra c;
  c.text(M::kName);
  M m{};
  M::fields(m, c);
  const std::uint16_t crc = c.crc.value();
  return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

// The whole payload, untruncated (the framer trims trailing zeros); returns its length.
template <class M>
std::size_t encode_payload(const M& m, std::uint8_t (&out)[kMaxPayload]) {
  detail::Writer w{out};
  M::fields(m, w);
  return w.at;
}

template <class M>
M decode_payload(const std::uint8_t* payload, std::size_t size) {
  M m{};
  detail::Reader r{payload, size};
  M::fields(m, r);
  return m;
}

// What the parser needs of a message id.
struct MessageInfo {
  std::uint32_t id = 0;
  const char* name = "";
  std::uint8_t crc_extra = 0;
  std::uint8_t base_length = 0, full_length = 0;
};
// nullptr for an id the codec does not know (its CRC cannot be checked).
const MessageInfo* find_message(std::uint32_t id);

// A char[N] field as a string: up to the first NUL, or all N.
template <std::size_t N>
std::string to_string(const std::array<char, N>& a) {
  std::size_t n = 0;
  while (n < N && a[n] != '\0') ++n;
  return std::string(a.data(), n);
}
// Copies s into a char[N] field, NUL-padded; false (field left truncated) when s is longer.
template <std::size_t N>
bool set_text(std::array<char, N>& a, const std::string& s) {
  a.fill('\0');
  for (std::size_t i = 0; i < N && i < s.size(); ++i) a[i] = s[i];
  return s.size() <= N;
}

}  // namespace swiftlet::mavlink
