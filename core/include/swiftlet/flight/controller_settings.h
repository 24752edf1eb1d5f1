// Derives each component's settings from the parameter table. The control law choice lives
// here: classical, hybrid and Betaflight-style are configurations of the same objects.
#pragma once

#include "swiftlet/control/attitude_controller.h"
#include "swiftlet/control/mixer.h"
#include "swiftlet/estimation/estimator_bank.h"
#include "swiftlet/flight/flight_state.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet {

AttitudeControllerSettings attitude_settings(const ParameterTable& p);
MixerSettings mixer_settings(const ParameterTable& p);
FlightStateSettings flight_state_settings(const ParameterTable& p);
EstimatorBankSettings estimator_settings(const ParameterTable& p);

}  // namespace swiftlet
