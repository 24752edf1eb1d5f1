// FlightLoop: one control tick against the HAL. Reads the IMU, takes the newest command from
// the comms side, steps the FlightController, writes the motors, publishes the telemetry
// snapshot at loop.telemetry_hz, and times itself. The platform calls tick() at the control
// rate, through the control task's body (runtime/control_task.h).
#pragma once

#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/flight/flight_controller.h"
#include "swiftlet/hal/hal.h"
#include "swiftlet/timing/rate_scheduler.h"

namespace swiftlet {

class FlightLoop {
 public:
  FlightLoop(hal::Imu& imu, hal::Motors& motors, const hal::Clock& clock,
             FlightController& controller, TripleBuffer<PilotCommand>& commands,
             TripleBuffer<FlightTelemetry>& telemetry);

  // Sets the rates up from the table (the constructor does too): after the table's values for
  // this run are in (stored parameters loaded, boot-only ones fixed by ParameterTable::start).
  void configure();
  void tick();

  std::uint64_t ticks() const { return scheduler_.tick(); }

 private:
  hal::Imu& imu_;
  hal::Motors& motors_;
  const hal::Clock& clock_;
  FlightController& controller_;
  TripleBuffer<PilotCommand>& commands_;
  TripleBuffer<FlightTelemetry>& telemetry_;
  RateScheduler scheduler_;
  int telemetry_task_ = -1;
  float telemetry_hz_ = 0.0f;
  PilotCommand command_;  // newest command seen (kept when none arrives this tick)
  ImuSample sample_;
};

}  // namespace swiftlet
