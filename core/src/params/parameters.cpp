#include "swiftlet/params/parameters.h"

#include <cmath>
#include <cstring>

namespace swiftlet {

namespace {
constexpr bool is_boot_only(ParamId id) {
#define SWIFTLET_BOOT_ONLY_CASE(boot_id) \
  if (id == ParamId::boot_id) return true;
  SWIFTLET_BOOT_ONLY_PARAMETERS(SWIFTLET_BOOT_ONLY_CASE)
#undef SWIFTLET_BOOT_ONLY_CASE
  return false;
}

constexpr ParamDef kDefs[] = {
#define SWIFTLET_PARAM_DEF(id, name, type, def, lo, hi, unit, desc) \
  {name,                                                            \
   ParamType::type,                                                 \
   static_cast<float>(def),                                         \
   static_cast<float>(lo),                                          \
   static_cast<float>(hi),                                          \
   unit,                                                            \
   desc,                                                            \
   is_boot_only(ParamId::id)},
    SWIFTLET_PARAMETERS(SWIFTLET_PARAM_DEF)
#undef SWIFTLET_PARAM_DEF
};
static_assert(sizeof(kDefs) / sizeof(kDefs[0]) == kParamCount);

constexpr bool defaults_in_range() {
  for (const ParamDef& d : kDefs) {
    if (!(d.min <= d.default_value && d.default_value <= d.max)) return false;
  }
  return true;
}
static_assert(defaults_in_range(), "a parameter default lies outside its own range");
}  // namespace

const char* to_string(ParamError e) {
  switch (e) {
    case ParamError::kOk:
      return "ok";
    case ParamError::kUnknownName:
      return "unknown parameter";
    case ParamError::kNotANumber:
      return "value is not a finite number";
    case ParamError::kOutOfRange:
      return "value outside the parameter's range";
    case ParamError::kNotWhole:
      return "value must be a whole number for this parameter";
    case ParamError::kBootOnlyArmed:
      return "takes effect at the next start: disarm to change it";
  }
  return "?";
}

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::kFloat:
      return "float";
    case ParamType::kInt:
      return "int";
    case ParamType::kBool:
      return "bool";
    case ParamType::kEnum:
      return "enum";
  }
  return "?";
}

const ParamDef& param_def(ParamId id) { return kDefs[static_cast<int>(id)]; }
const ParamDef& param_def(int index) { return kDefs[index]; }

int find_param(const char* name) {
  if (name == nullptr) return -1;
  for (int i = 0; i < kParamCount; ++i) {
    if (std::strcmp(kDefs[i].name, name) == 0) return i;
  }
  return -1;
}

ParameterTable::ParameterTable() { reset_to_defaults(); }

void ParameterTable::reset_to_defaults() {
  for (int i = 0; i < kParamCount; ++i) {
    stored_[i] = kDefs[i].default_value;
    if (!(started_ && kDefs[i].boot_only)) values_[i] = stored_[i];
  }
  ++version_;
}

ParamError ParameterTable::set(ParamId id, float value) {
  const ParamDef& d = param_def(id);
  if (!std::isfinite(value)) return ParamError::kNotANumber;
  if (d.type != ParamType::kFloat && std::floor(value) != value) return ParamError::kNotWhole;
  if (value < d.min || value > d.max) return ParamError::kOutOfRange;
  const int i = static_cast<int>(id);
  if (stored_[i] != value) {
    stored_[i] = value;
    ++version_;
  }
  if (!(started_ && d.boot_only)) values_[i] = value;
  return ParamError::kOk;
}

ParamError ParameterTable::set(const char* name, float value) {
  const int index = find_param(name);
  if (index < 0) return ParamError::kUnknownName;
  return set(static_cast<ParamId>(index), value);
}

}  // namespace swiftlet
