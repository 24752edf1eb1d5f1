// A parameter's type and the result of a change: what the link's messages carry about a
// parameter, apart from the table itself (parameters.h), so that the link and the ground
// do not depend on the list of parameters.
#pragma once

#include <cstdint>

namespace swiftlet {

enum class ParamType : std::uint8_t { kFloat, kInt, kBool, kEnum };

enum class ParamError : std::uint8_t {
  kOk,
  kUnknownName,
  kNotANumber,
  kOutOfRange,
  kNotWhole,       // an int, bool or enum given a fractional value
  kBootOnlyArmed,  // a boot-only parameter changed while armed
};

const char* to_string(ParamError e);
const char* to_string(ParamType t);

}  // namespace swiftlet
