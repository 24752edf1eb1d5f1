#include "swiftlet/runtime/control_task.h"

namespace swiftlet {

ControlTask::ControlTask(hal::Imu& imu, hal::Motors& motors, const hal::Clock& clock, FlightController& controller,
                         TripleBuffer<PilotCommand>& commands, TripleBuffer<FlightTelemetry>& telemetry,
                         ParameterChannel& parameters)
    : controller_(controller),
      loop_(imu, motors, clock, controller, commands, telemetry),
      parameters_(parameters) {}

float ControlTask::start() {
  ParameterTable& table = controller_.parameters();
  table.start();
  loop_.configure();
  parameters_.publish(table);
  rate_hz_ = table.get(ParamId::kCtlRateHz);
  return rate_hz_;
}

void ControlTask::step() {
  loop_.tick();
  parameters_.apply(controller_.parameters(), controller_.state() == FlightState::kDisarmed);
}

}  // namespace swiftlet
