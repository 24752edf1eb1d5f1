// Orientation error as BROAD defines it (../shared/data/broad/README.md), and the run of an
// estimator over a trial.
#pragma once

#include <cstddef>

#include "broad_trial.h"
#include "swiftlet/estimation/attitude_estimator.h"

namespace swiftlet::ahrs {

struct OrientationErrors {
  double total_rmse_deg = 0.0;
  double heading_rmse_deg = 0.0;
  double inclination_rmse_deg = 0.0;
  std::size_t samples_scored = 0;
};

struct ErrorAngles {
  double total_deg, heading_deg, inclination_deg;
};

// q_err = q_est (x) q_ref^-1 (earth frame, both normalised); total 2 acos|w|, heading
// 2 atan|z/w|, inclination 2 acos sqrt(w^2 + z^2).
ErrorAngles orientation_error(const ReferenceQuaternion& estimate_enu,
                              const ReferenceQuaternion& reference_enu);

// The estimator's body->NED attitude as IMU->ENU (BROAD's earth frame).
ReferenceQuaternion ned_to_enu(const Quaternion& body_to_ned);

// Runs the estimator over every valid sample at the trial's rate (it initialises itself from
// the first one) and returns the RMSE over samples with movement = 1 and a tracked reference.
// `use_mag` = false hides the magnetometer (6-axis).
OrientationErrors evaluate(const BroadTrial& trial, AttitudeEstimator& estimator, bool use_mag);

}  // namespace swiftlet::ahrs
