#include "swiftlet/params/parameters.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

TEST(Parameters, NamesAreUniqueGroupedAndDocumented) {
  std::set<std::string> names;
  for (int i = 0; i < kParamCount; ++i) {
    const ParamDef& d = param_def(i);
    EXPECT_TRUE(names.insert(d.name).second) << "duplicate " << d.name;
    EXPECT_NE(std::string(d.name).find('.'), std::string::npos) << d.name << " has no group";
    EXPECT_LE(std::string(d.name).size(), 24u) << d.name << " too long for the link";
    EXPECT_GT(std::string(d.description).size(), 8u) << d.name;
    EXPECT_EQ(find_param(d.name), i);
  }
}

TEST(Parameters, DefaultsAreInRangeAndWholeWhereRequired) {
  const ParameterTable t;
  for (int i = 0; i < kParamCount; ++i) {
    const ParamDef& d = param_def(i);
    const float v = t.get(static_cast<ParamId>(i));
    EXPECT_EQ(v, d.default_value);
    EXPECT_LE(d.min, v) << d.name;
    EXPECT_LE(v, d.max) << d.name;
    if (d.type != ParamType::kFloat) {
      EXPECT_EQ(std::floor(v), v) << d.name;
    }
  }
}

TEST(Parameters, PaperConstantsAreTheDefaults) {
  const ParameterTable t;
  EXPECT_FLOAT_EQ(t.get(ParamId::kSdRollCenter), 3.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kSdRollSigma), 0.2f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kSdPitchCenter), 5.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kSdPitchSigma), 0.067f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kSdNumerator), 10.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kSdGain), 5.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kFsTimeout), 0.5f);
  EXPECT_FLOAT_EQ(t.get(ParamId::kArmMaxTilt), 25.0f);
  EXPECT_EQ(t.get_int(ParamId::kBrakePulseTicks), 1);
}

TEST(Parameters, SetValidatesAndCountsVersions) {
  ParameterTable t;
  const std::uint32_t v0 = t.version();
  EXPECT_EQ(t.set("ang.roll.kp", 4.5f), ParamError::kOk);
  EXPECT_FLOAT_EQ(t.get(ParamId::kAngRollKp), 4.5f);
  EXPECT_EQ(t.version(), v0 + 1);
  EXPECT_EQ(t.set("ang.roll.kp", 4.5f), ParamError::kOk);
  EXPECT_EQ(t.version(), v0 + 1);  // unchanged value: no reconfiguration
  EXPECT_EQ(t.set("no.such", 1.0f), ParamError::kUnknownName);
  EXPECT_EQ(t.set(nullptr, 1.0f), ParamError::kUnknownName);
  EXPECT_EQ(t.set("ang.roll.kp", std::numeric_limits<float>::quiet_NaN()), ParamError::kNotANumber);
  EXPECT_EQ(t.set("ang.roll.kp", std::numeric_limits<float>::infinity()), ParamError::kNotANumber);
  EXPECT_EQ(t.set("ang.roll.kp", -1.0f), ParamError::kOutOfRange);
  EXPECT_EQ(t.set("ctl.law", 1.5f), ParamError::kNotWhole);
  EXPECT_EQ(t.set("ctl.law", 3.0f), ParamError::kOutOfRange);
  EXPECT_FLOAT_EQ(t.get(ParamId::kAngRollKp), 4.5f);  // rejected writes changed nothing
  EXPECT_EQ(t.version(), v0 + 1);
  t.reset_to_defaults();
  EXPECT_FLOAT_EQ(t.get(ParamId::kAngRollKp), param_def(ParamId::kAngRollKp).default_value);
}

TEST(Parameters, ErrorsHaveMessages) {
  for (ParamError e : {ParamError::kOk, ParamError::kUnknownName, ParamError::kNotANumber,
                       ParamError::kOutOfRange, ParamError::kNotWhole}) {
    EXPECT_STRNE(to_string(e), "?");
  }
}

}  // namespace
}  // namespace swiftlet
