// EstimatorBank: both attitude filters behind the one AttitudeEstimator interface, the active
// one chosen by a parameter (est.kind). Switching in flight seeds the newly chosen filter with
// the current attitude so the controller never sees a jump.
#pragma once

#include <cstdint>

#include "swiftlet/estimation/inertial_lowpass_ahrs.h"
#include "swiftlet/estimation/madgwick.h"

namespace swiftlet {

enum class EstimatorKind : std::uint8_t { kMadgwick = 0, kInertialLowPass = 1 };

struct EstimatorBankSettings {
  EstimatorKind kind = EstimatorKind::kInertialLowPass;
  MadgwickSettings madgwick;
  InertialLowPassSettings inertial;
};

class EstimatorBank final : public AttitudeEstimator {
 public:
  void configure(const EstimatorBankSettings& s);
  EstimatorKind kind() const { return kind_; }

  void reset() override;
  void update(const ImuSample& sample, float dt_s) override { active().update(sample, dt_s); }
  Quaternion attitude() const override { return active().attitude(); }
  bool ready() const override { return active().ready(); }

  const Madgwick& madgwick() const { return madgwick_; }
  const InertialLowPassAhrs& inertial() const { return inertial_; }

 private:
  AttitudeEstimator& active() {
    return kind_ == EstimatorKind::kMadgwick ? static_cast<AttitudeEstimator&>(madgwick_)
                                             : inertial_;
  }
  const AttitudeEstimator& active() const {
    return kind_ == EstimatorKind::kMadgwick ? static_cast<const AttitudeEstimator&>(madgwick_)
                                             : inertial_;
  }

  EstimatorKind kind_ = EstimatorKind::kInertialLowPass;
  Madgwick madgwick_;
  InertialLowPassAhrs inertial_;
};

}  // namespace swiftlet
