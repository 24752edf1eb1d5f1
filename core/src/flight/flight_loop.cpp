#include "swiftlet/flight/flight_loop.h"

namespace swiftlet {

FlightLoop::FlightLoop(hal::Imu& imu, hal::Motors& motors, const hal::Clock& clock,
                       FlightController& controller, TripleBuffer<PilotCommand>& commands,
                       TripleBuffer<FlightTelemetry>& telemetry)
    : imu_(imu),
      motors_(motors),
      clock_(clock),
      controller_(controller),
      commands_(commands),
      telemetry_(telemetry) {
  configure();
}

void FlightLoop::configure() {
  const ParameterTable& p = controller_.parameters();
  scheduler_.configure(p.get(ParamId::kCtlRateHz));
  telemetry_hz_ = p.get(ParamId::kLoopTelemetryHz);
  telemetry_task_ = scheduler_.add_task(telemetry_hz_);
}

void FlightLoop::tick() {
  const std::uint64_t start_us = clock_.now_us();
  if (!imu_.read(sample_)) sample_.healthy = false;
  commands_.read(command_);
  const MotorOutputs out = controller_.step(sample_, command_, start_us);
  motors_.write(out);

  const float wanted_hz = controller_.parameters().get(ParamId::kLoopTelemetryHz);
  if (wanted_hz != telemetry_hz_) {
    telemetry_hz_ = wanted_hz;
    scheduler_.set_rate(telemetry_task_, wanted_hz);
  }
  if (scheduler_.due(telemetry_task_)) telemetry_.write(controller_.telemetry());
  scheduler_.advance();

  const std::uint64_t end_us = clock_.now_us();
  controller_.record_execution(
      static_cast<std::uint32_t>(end_us > start_us ? end_us - start_us : 0));
}

}  // namespace swiftlet
