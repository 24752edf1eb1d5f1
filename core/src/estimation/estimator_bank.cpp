#include "swiftlet/estimation/estimator_bank.h"

namespace swiftlet {

void EstimatorBank::configure(const EstimatorBankSettings& s) {
  madgwick_.configure(s.madgwick);
  const InertialLowPassSettings& old = inertial_.settings();
  const bool redesign =
      old.sample_rate_hz != s.inertial.sample_rate_hz || old.tau_acc != s.inertial.tau_acc;
  inertial_.configure(s.inertial);
  if (redesign && inertial_.ready()) inertial_.start_from(inertial_.attitude());
  if (s.kind != kind_) {
    const bool had_estimate = active().ready();
    const Quaternion current = active().attitude();
    kind_ = s.kind;
    if (had_estimate) {
      if (kind_ == EstimatorKind::kMadgwick) {
        madgwick_.set_attitude(current);
      } else {
        inertial_.start_from(current);
      }
    }
  }
}

void EstimatorBank::reset() {
  madgwick_.reset();
  inertial_.reset();
}

}  // namespace swiftlet
