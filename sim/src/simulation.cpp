#include "swiftlet/sim/simulation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swiftlet::sim {

namespace {
// Sim time starts here so that no timestamp is 0 (0 means "never" to the flight core).
constexpr std::uint64_t kStartUs = 1'000'000;

ImuSpec spec_for(const Vehicle& v, bool noisy) {
  if (noisy) return v.imu;
  ImuSpec ideal = v.imu;
  ideal.gyro_noise_density = ideal.accel_noise_density = 0.0;
  ideal.gyro_bias_random_walk = ideal.accel_bias_random_walk = 0.0;
  ideal.gyro_turn_on_bias = ideal.accel_turn_on_bias = 0.0;
  ideal.vibration = ideal.mag_noise = 0.0;
  ideal.bits = 24;
  return ideal;
}

float control_rate(const Vehicle& v) {
  const auto it = v.parameters.find("ctl.rate_hz");
  return it != v.parameters.end() ? static_cast<float>(it->second)
                                  : param_def(ParamId::kCtlRateHz).default_value;
}

int substeps_for(float control_hz, float physics_hz) {
  return std::max(1, static_cast<int>(std::ceil(physics_hz / control_hz - 1e-6f)));
}
}  // namespace

void apply_vehicle_parameters(const Vehicle& v, ParameterTable& p) {
  for (const auto& [name, value] : v.parameters) {
    const ParamError e = p.set(name.c_str(), static_cast<float>(value));
    if (e != ParamError::kOk) {
      throw std::runtime_error("vehicle '" + v.name + "': parameter '" + name + "': " + to_string(e));
    }
  }
}

Simulation::Simulation(const Vehicle& vehicle, const SimConfig& config)
    : config_(config),
      model_(vehicle, 1.0f / (control_rate(vehicle) *
                              static_cast<float>(substeps_for(control_rate(vehicle), config.physics_hz)))),
      imu_model_(spec_for(vehicle, config.sensor_noise), model_.dt(), control_rate(vehicle), config.seed),
      control_(imu_, motors_, clock_, controller_, commands_, telemetry_, parameter_channel_),
      wind_rng_(config.seed, 0x3a7) {
  apply_vehicle_parameters(vehicle, controller_.parameters());
  const float rate = control_.start();
  substeps_ = substeps_for(rate, config.physics_hz);
  control_period_us_ = static_cast<std::uint64_t>(std::lround(1e6 / static_cast<double>(rate)));
  control_period_s_ = static_cast<double>(control_period_us_) * 1e-6;
  model_.set_mount(config.mount, config.rig);
  // Let the sensor filters start from the resting state.
  imu_model_.observe(model_.state().rate, model_.specific_force_body(), model_.rotor_speed());
}

void Simulation::external_force(double t, Vec3& force, Vec3& point) const {
  force = {};
  point = {};
  for (const Impulse& i : config_.impulses) {
    if (t >= i.start_s && t < i.start_s + i.duration_s) {
      force += i.force_world;
      point = i.point_body;  // overlapping impulses share the last one's point
    }
  }
}

void Simulation::tick() {
  const std::uint64_t now = time_source_ ? time_source_() : kStartUs + tick_count_ * control_period_us_;
  clock_.now = now;
  imu_.current = imu_model_.sample(now, model_.state().attitude);
  if (link_up_) {
    PilotCommand c = pilot_;
    c.received_us = now;
    c.sequence = static_cast<std::uint32_t>(tick_count_);
    commands_.write(c);
  }
  control_.step();

  if (config_.wind.gust_sigma > 0.0f) {
    // Exact OU update over one control period: g <- g e^{-dt/tau} + sigma sqrt(1 - e^{-2dt/tau}) n.
    const float decay = std::exp(-static_cast<float>(control_period_s_) / config_.wind.gust_tau);
    const float kick = config_.wind.gust_sigma * std::sqrt(1.0f - decay * decay);
    gust_ = gust_ * decay + Vec3{wind_rng_.normal(), wind_rng_.normal(), wind_rng_.normal()} * kick;
  }
  model_.set_wind(config_.wind.mean + gust_);

  const float h = model_.dt();
  for (int i = 0; i < substeps_; ++i) {
    const double t = time() + static_cast<double>(i) * static_cast<double>(h);
    Vec3 force, point;
    external_force(t, force, point);
    model_.step(motors_.last, force, point);
    imu_model_.observe(model_.state().rate, model_.specific_force_body(), model_.rotor_speed());
  }
  ++tick_count_;
}

void Simulation::run(double seconds, const std::function<void(const Simulation&)>& observer) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds / control_period_s_));
  for (std::uint64_t i = 0; i < n; ++i) {
    tick();
    if (observer) observer(*this);
  }
}

}  // namespace swiftlet::sim
