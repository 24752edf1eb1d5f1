// TruthEstimator: an AttitudeEstimator that reports the attitude it is told (the plant's true
// attitude). For tests and the self-test of everything downstream of estimation.
#pragma once

#include "swiftlet/estimation/attitude_estimator.h"

namespace swiftlet::testing {

class TruthEstimator final : public AttitudeEstimator {
 public:
  void reset() override { updates_ = 0; }
  void update(const ImuSample&, float) override { ++updates_; }
  Quaternion attitude() const override { return attitude_; }
  bool ready() const override { return ready_; }

  void set_attitude(const Quaternion& q) { attitude_ = q; }
  void set_ready(bool ready) { ready_ = ready; }
  int updates() const { return updates_; }

 private:
  Quaternion attitude_;
  bool ready_ = true;
  int updates_ = 0;
};

}  // namespace swiftlet::testing
