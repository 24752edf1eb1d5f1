// The parameter table as a blob for persistent storage (the S3's NVS): "SWP1", a count, then per
// parameter its name (NUL-padded to 25 bytes) and value (float, little-endian), and a CRC-32 of
// everything before it. Stored by name, so a firmware that adds, removes or reorders parameters
// keeps every value it still knows. Restoring goes through ParameterTable::set, so a stored
// value outside its (possibly new) range is refused rather than flown.
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/params/parameters.h"

namespace swiftlet {

inline constexpr std::size_t kParameterRecordSize = 25 + 4;
inline constexpr std::size_t kParameterBlobCapacity =
    4 + 2 + kParamCount * kParameterRecordSize + 4;

// Returns the blob's size, 0 if `capacity` is too small.
std::size_t encode_parameters(const ParameterTable& table, std::uint8_t* out, std::size_t capacity);

struct ParameterRestore {
  bool valid = false;  // magic, length and CRC all right
  int restored = 0;    // values set
  int unknown = 0;     // names this firmware does not have
  int refused = 0;     // values the table refused (out of range, not whole...)
};
ParameterRestore decode_parameters(const std::uint8_t* blob, std::size_t size,
                                   ParameterTable& table);

std::uint32_t crc32(const std::uint8_t* data, std::size_t size);  // IEEE 802.3, reflected

}  // namespace swiftlet
