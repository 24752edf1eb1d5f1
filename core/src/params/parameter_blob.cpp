#include "swiftlet/params/parameter_blob.h"

#include <bit>
#include <cstring>

#include "swiftlet/link/byte_io.h"

namespace swiftlet {

namespace {
constexpr std::uint8_t kMagic[4] = {'S', 'W', 'P', '1'};
constexpr std::size_t kNameField = 25;
}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::size_t encode_parameters(const ParameterTable& table, std::uint8_t* out,
                              std::size_t capacity) {
  link::ByteWriter w(out, capacity);
  w.bytes(kMagic, sizeof kMagic);
  w.u16(static_cast<std::uint16_t>(kParamCount));
  for (int i = 0; i < kParamCount; ++i) {
    char name[kNameField] = {};
    std::strncpy(name, param_def(i).name, kNameField - 1);
    w.bytes(name, kNameField);
    w.u32(std::bit_cast<std::uint32_t>(table.stored(static_cast<ParamId>(i))));
  }
  if (!w.ok()) return 0;
  const std::uint32_t crc = crc32(out, w.size());
  w.u32(crc);
  return w.ok() ? w.size() : 0;
}

ParameterRestore decode_parameters(const std::uint8_t* blob, std::size_t size,
                                   ParameterTable& table) {
  ParameterRestore r;
  if (size < 4 + 2 + 4 || std::memcmp(blob, kMagic, sizeof kMagic) != 0) return r;
  link::ByteReader header(blob + 4, 2);
  const std::size_t count = header.u16();
  if (size != 4 + 2 + count * kParameterRecordSize + 4) return r;
  link::ByteReader tail(blob + size - 4, 4);
  if (tail.u32() != crc32(blob, size - 4)) return r;
  r.valid = true;
  link::ByteReader records(blob + 6, count * kParameterRecordSize);
  for (std::size_t i = 0; i < count; ++i) {
    char name[kNameField];
    records.bytes(name, kNameField);
    name[kNameField - 1] = '\0';
    const float value = std::bit_cast<float>(records.u32());
    if (find_param(name) < 0) {
      ++r.unknown;
      continue;
    }
    if (table.set(name, value) == ParamError::kOk)
      ++r.restored;
    else
      ++r.refused;
  }
  return r;
}

}  // namespace swiftlet
