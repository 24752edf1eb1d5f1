// ControlTask: the body of the drone's control task -- core 1 on the ESP32-S3
// (firmware/esp32s3/main/control_task.cpp), the control thread of `swiftlet sim`, the lockstep
// simulation. The platform only waits for the wake-up and calls step(); everything a step does
// is here, so the simulator runs the drone's own loop body.
//
// One step: a FlightLoop tick (IMU -> FlightController -> motors, telemetry hand-over), then the
// parameter changes the comms side has queued, applied by id between two control steps.
// What wakes it -- the IMU's data-ready or a timer -- is the WakeSupervisor's (timing/
// wake_supervisor.h): the platform reports each wait and starts its timer when told.
#pragma once

#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/flight/flight_controller.h"
#include "swiftlet/flight/flight_loop.h"
#include "swiftlet/hal/hal.h"
#include "swiftlet/params/parameter_service.h"
#include "swiftlet/timing/wake_supervisor.h"

namespace swiftlet {

class ControlTask {
 public:
  ControlTask(hal::Imu& imu, hal::Motors& motors, const hal::Clock& clock,
              FlightController& controller, TripleBuffer<PilotCommand>& commands,
              TripleBuffer<FlightTelemetry>& telemetry, ParameterChannel& parameters);

  // Once, after this run's parameter values are in (defaults, vehicle or stored values): fixes
  // the boot-only parameters (ParameterTable::start), sets the loop up from the table and
  // publishes the table to the comms side. `wanted`: data-ready when the IMU's interrupt line is
  // wired (and the IMU set to sample at the control rate), else the timer. Returns the rate the
  // platform must wake it at.
  float start(WakeSource wanted = WakeSource::kTimer);
  // A wait for the wake-up ended (woken, or timed out after wait_timeout_us()). True once, when
  // data-ready has stopped: the platform starts its timer and wakes the task from it from now on.
  bool on_wait(bool woken);
  std::uint64_t wait_timeout_us() const { return wake_.timeout_us(); }
  WakeSource wake_source() const { return wake_.source(); }
  // One wake-up.
  void step();

  float rate_hz() const { return rate_hz_; }
  std::uint64_t ticks() const { return loop_.ticks(); }

 private:
  FlightController& controller_;
  FlightLoop loop_;
  ParameterUpdates parameters_;
  WakeSupervisor wake_;
  float rate_hz_ = 0.0f;
};

}  // namespace swiftlet
