#include "swiftlet/runtime/control_task.h"

namespace swiftlet {

ControlTask::ControlTask(hal::Imu& imu, hal::Motors& motors, const hal::Clock& clock,
                         FlightController& controller, TripleBuffer<PilotCommand>& commands,
                         TripleBuffer<FlightTelemetry>& telemetry, ParameterChannel& parameters)
    : controller_(controller),
      loop_(imu, motors, clock, controller, commands, telemetry),
      parameters_(parameters) {}

float ControlTask::start(WakeSource wanted) {
  ParameterTable& table = controller_.parameters();
  table.start();
  loop_.configure();
  parameters_.publish(table);
  rate_hz_ = table.get(ParamId::kCtlRateHz);
  wake_.start(wanted, rate_hz_);
  controller_.set_wake_source(wake_.source());
  return rate_hz_;
}

bool ControlTask::on_wait(bool woken) {
  if (!wake_.on_wait(woken)) return false;
  controller_.set_wake_source(wake_.source());
  return true;
}

void ControlTask::step() {
  loop_.tick();
  parameters_.apply(controller_.parameters(), controller_.state() == FlightState::kDisarmed);
}

}  // namespace swiftlet
