// ParameterTable: the current value of every parameter in parameter_list.h, range-checked on
// every write. Values are stored as float (ints, bools and enums are whole numbers, exact in a
// float up to 2^24). The table is owned by the control task; `version()` changes on every
// successful write so consumers re-derive their settings only when something changed.
//
// Boot-only parameters (ParamDef::boot_only): until start() a write changes them like any other;
// from start() on, get() keeps the value this run started with and a write only changes the
// value stored for the next start (stored(), what storage saves). Whether a write is allowed at
// all while armed is the parameter service's decision (params/parameter_service.h).
#pragma once

#include <cstdint>

#include "swiftlet/params/param_types.h"
#include "swiftlet/params/parameter_list.h"

namespace swiftlet {

enum class ParamId : std::uint16_t {
#define SWIFTLET_PARAM_ID(id, ...) id,
  SWIFTLET_PARAMETERS(SWIFTLET_PARAM_ID)
#undef SWIFTLET_PARAM_ID
      kCount
};

inline constexpr int kParamCount = static_cast<int>(ParamId::kCount);

struct ParamDef {
  const char* name;
  ParamType type;
  float default_value;
  float min;
  float max;
  const char* unit;
  const char* description;
  bool boot_only;  // takes effect at the next start (SWIFTLET_BOOT_ONLY_PARAMETERS)
};

// Definitions in id order; index with static_cast<int>(ParamId).
const ParamDef& param_def(ParamId id);
const ParamDef& param_def(int index);

// Index of the parameter named `name`, or -1. Linear scan over ~70 names: only the link's
// parameter service calls it, never the control loop.
int find_param(const char* name);

class ParameterTable {
 public:
  ParameterTable();  // every value at its default

  float get(ParamId id) const { return values_[static_cast<int>(id)]; }
  bool get_bool(ParamId id) const { return get(id) != 0.0f; }
  int get_int(ParamId id) const { return static_cast<int>(get(id)); }

  ParamError set(ParamId id, float value);
  ParamError set(const char* name, float value);
  void reset_to_defaults();

  // The run starts with the values held now: boot-only parameters are fixed from here on.
  void start() { started_ = true; }
  // The value the next start uses: get() except for a boot-only parameter changed since start().
  float stored(ParamId id) const { return stored_[static_cast<int>(id)]; }
  bool pending(ParamId id) const { return stored(id) != get(id); }

  std::uint32_t version() const { return version_; }

 private:
  float values_[kParamCount];
  float stored_[kParamCount];
  std::uint32_t version_ = 0;
  bool started_ = false;
};

}  // namespace swiftlet
