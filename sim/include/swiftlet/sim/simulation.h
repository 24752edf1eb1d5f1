// Simulation: the real FlightController (the object the ESP32-S3 runs) flying the physics
// model in lockstep. The simulator owns time: each control tick it samples the IMU model,
// delivers the pilot command as the link would, runs one step of the drone's own control task
// body (runtime/control_task.h) against simulated HAL back-ends (IMU, motors, clock), then
// advances the physics by one control period in equal sub-steps no longer than 1 / physics_hz. Same
// seed, same inputs: the same trajectory, bit for bit (no wall clock, no threads, seeded noise).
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
  Vec3 mean;                // m/s, world frame (NED): {2, 0, 0} blows toward north
  float gust_sigma = 0.0f;  // m/s, standard deviation of the gust per axis
  float gust_tau = 2.0f;    // s
};

// When the IMU samples and what wakes the control loop (docs/simulator.md, "IMU clock").
enum class ImuTiming : std::uint8_t {
  kAtTick,     // sampled at the tick itself (age 0): the idealisation, and the default
  kTimer,      // the IMU samples on its own clock, a timer wakes the loop: the sample ages by a
               // beat between the two clocks (the S3 without the IMU's INT line wired)
  kDataReady,  // the IMU's data-ready wakes the loop (the INT line wired)
};
const char* to_string(ImuTiming t);

struct ImuClockConfig {
  ImuTiming timing = ImuTiming::kAtTick;
  // The IMU's clock against the timer's. The MPU-6050's gyro MEMS oscillators vary by +-1 % over
  // temperature (PS-MPU-6000A rev 3.4, 7.15); 0.2 % is a mild case, a beat of 0.8 Hz at 400 Hz.
  double drift_ppm = 2000.0;
  double phase_us = 730.0;          // the first sample this long after start
  double wake_latency_us = 15.0;    // data-ready edge to the control step (ISR and task switch)
  double data_ready_lost_s = -1.0;  // from this time on no data-ready edge comes; < 0: never
};

struct SimConfig {
  float physics_hz = 1000.0f;  // minimum physics rate; sub-steps divide the control period evenly
  std::uint64_t seed = 1;
  Mount mount = Mount::kFree;
  RigSpec rig;
  std::vector<Impulse> impulses;
  bool sensor_noise = true;  // false: ideal IMU (no noise, bias, vibration or quantisation)
  Wind wind;
  ImuClockConfig imu_clock;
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

  // The IMU clock (SimConfig::imu_clock), on the flight core's clock (microseconds from 1 s at
  // start, lockstep or real time). The control task's wake-up: see WakeSupervisor.
  std::uint64_t imu_instant_at_or_before(std::uint64_t t_us) const;
  std::uint64_t imu_instant_after(std::uint64_t t_us) const;
  bool data_ready_present(std::uint64_t t_us) const;
  bool on_wait(bool woken) { return control_.on_wait(woken); }
  std::uint64_t wait_timeout_us() const { return control_.wait_timeout_us(); }
  WakeSource wake_source() const { return control_.wake_source(); }
  // How old the last tick's IMU sample was when the tick used it (0 with ImuTiming::kAtTick).
  std::uint32_t last_sample_age_us() const { return last_sample_age_us_; }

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
  void advance_physics(std::uint64_t tick_us);  // tick_us: the tick's time (0: a missed wait)
  bool captures_samples() const;
  std::uint64_t now_us() const;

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
  double imu_period_us_ = 2500.0;
  std::uint32_t last_sample_age_us_ = 0;
  std::uint64_t next_capture_us_ = 0;  // lockstep on the timer: the next IMU instant to sample
  Random wind_rng_;
  Vec3 gust_;
  std::function<std::uint64_t()> time_source_;
};

// Applies the vehicle file's parameter overrides; throws std::runtime_error on an unknown name
// or a rejected value.
void apply_vehicle_parameters(const Vehicle& v, ParameterTable& p);

}  // namespace swiftlet::sim
