// Simulation: the real FlightController (the object the ESP32-S3 runs) flying the physics
// model in lockstep. The simulator owns time: each control tick it samples the IMU model,
// delivers the pilot command as the link would, runs one step of the drone's own control task
// body (runtime/control_task.h) against simulated HAL back-ends (IMU, motors, clock), then
// advances the physics by one control period in equal sub-steps no longer than 1 / physics_hz. Same seed, same inputs: the same trajectory, bit for
// bit (no wall clock, no threads, seeded noise).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/flight/flight_controller.h"
#include "swiftlet/runtime/control_task.h"
#include "swiftlet/sim/imu_model.h"
#include "swiftlet/sim/quad_model.h"
#include "swiftlet/sim/random.h"
#include "swiftlet/sim/vehicle.h"

namespace swiftlet::sim {

// A force applied for a while at a point of the frame: the seed paper's string pulled at an arm.
struct Impulse {
  double start_s = 1.0;
  double duration_s = 0.05;
  Vec3 force_world;  // N
  Vec3 point_body;   // m from the CoM (e.g. a rotor position)
};

// Wind: a mean plus Ornstein-Uhlenbeck gusts per axis (correlation time gust_tau), the usual
// first-order turbulence model (CrazySim uses OU gusts; sim_control_anchors.md 1.7).
struct Wind {
  Vec3 mean;               // m/s, world frame (NED): {2, 0, 0} blows toward north
  float gust_sigma = 0.0f;  // m/s, standard deviation of the gust per axis
  float gust_tau = 2.0f;    // s
};

struct SimConfig {
  float physics_hz = 1000.0f;  // minimum physics rate; sub-steps divide the control period evenly
  std::uint64_t seed = 1;
  Mount mount = Mount::kFree;
  RigSpec rig;
  std::vector<Impulse> impulses;
  bool sensor_noise = true;  // false: ideal IMU (no noise, bias, vibration or quantisation)
  Wind wind;
};

class Simulation {
 public:
  Simulation(const Vehicle& vehicle, const SimConfig& config);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // The command the ground station is sending; while the link is up it arrives every tick.
  void set_pilot(const PilotCommand& command) { pilot_ = command; }
  void set_link(bool up) { link_up_ = up; }

  // Real-time use (`swiftlet sim`): a real link writes the commands and reads the telemetry
  // through these buffers (set_link(false) stops the built-in pilot), and the clock the flight
  // core sees comes from `now_us` instead of the tick count.
  TripleBuffer<PilotCommand>& command_input() { return commands_; }
  TripleBuffer<FlightTelemetry>& telemetry_output() { return telemetry_; }
  // The control side's end of the parameter service: a comms side (the real-time drone's
  // ParameterService) reads and writes the controller's table through it.
  ParameterChannel& parameter_channel() { return parameter_channel_; }
  void set_time_source(std::function<std::uint64_t()> now_us) { time_source_ = std::move(now_us); }

  void tick();  // one control period
  // Runs for `seconds`, calling `observer` after every tick.
  void run(double seconds, const std::function<void(const Simulation&)>& observer = {});

  double time() const { return static_cast<double>(tick_count_) * control_period_s_; }
  std::uint64_t ticks() const { return tick_count_; }
  FlightController& controller() { return controller_; }
  const FlightController& controller() const { return controller_; }
  const QuadModel& model() const { return model_; }
  QuadModel& model() { return model_; }
  const MotorOutputs& motors() const { return motors_.last; }
  int substeps() const { return substeps_; }
  float control_rate_hz() const { return static_cast<float>(1.0 / control_period_s_); }

 private:
  struct Imu final : hal::Imu {
    ImuSample current;
    bool read(ImuSample& out) override {
      out = current;
      return true;
    }
  };
  struct Motors final : hal::Motors {
    MotorOutputs last;
    void write(const MotorOutputs& o) override { last = o; }
  };
  struct Clock final : hal::Clock {
    std::uint64_t now = 0;
    std::uint64_t now_us() const override { return now; }
  };

  void external_force(double t, Vec3& force, Vec3& point) const;

  SimConfig config_;
  QuadModel model_;
  ImuModel imu_model_;
  FlightController controller_;
  TripleBuffer<PilotCommand> commands_;
  TripleBuffer<FlightTelemetry> telemetry_;
  Imu imu_;
  Motors motors_;
  Clock clock_;
  ParameterChannel parameter_channel_;
  ControlTask control_;  // started once the vehicle's parameters are in
  PilotCommand pilot_;
  bool link_up_ = true;
  double control_period_s_ = 0.0025;
  std::uint64_t control_period_us_ = 2500;
  int substeps_ = 3;
  std::uint64_t tick_count_ = 0;
  Random wind_rng_;
  Vec3 gust_;
  std::function<std::uint64_t()> time_source_;
};

// Applies the vehicle file's parameter overrides; throws std::runtime_error on an unknown name
// or a rejected value.
void apply_vehicle_parameters(const Vehicle& v, ParameterTable& p);

}  // namespace swiftlet::sim
