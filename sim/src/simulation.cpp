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

double imu_period_us(float rate_hz, const ImuClockConfig& c) {
  return 1e6 / static_cast<double>(rate_hz) * (1.0 + c.drift_ppm * 1e-6);
}

// The control period: a whole number of microseconds on the timer; woken by data-ready, the
// IMU's period.
double control_period_s(float rate_hz, const ImuClockConfig& c) {
  if (c.timing == ImuTiming::kDataReady) return imu_period_us(rate_hz, c) * 1e-6;
  return static_cast<double>(std::lround(1e6 / static_cast<double>(rate_hz))) * 1e-6;
}

float physics_dt(const Vehicle& v, const SimConfig& c) {
  const float rate = control_rate(v);
  const int n = substeps_for(rate, c.physics_hz);
  if (c.imu_clock.timing == ImuTiming::kDataReady)
    return static_cast<float>(control_period_s(rate, c.imu_clock) / n);
  return 1.0f / (rate * static_cast<float>(n));
}
}  // namespace

const char* to_string(ImuTiming t) {
  switch (t) {
    case ImuTiming::kAtTick:
      return "at-tick";
    case ImuTiming::kTimer:
      return "timer";
    case ImuTiming::kDataReady:
      return "data-ready";
  }
  return "?";
}

void apply_vehicle_parameters(const Vehicle& v, ParameterTable& p) {
  for (const auto& [name, value] : v.parameters) {
    const ParamError e = p.set(name.c_str(), static_cast<float>(value));
    if (e != ParamError::kOk) {
      throw std::runtime_error("vehicle '" + v.name + "': parameter '" + name +
                               "': " + to_string(e));
    }
  }
}

Simulation::Simulation(const Vehicle& vehicle, const SimConfig& config)
    : config_(config),
      model_(vehicle, physics_dt(vehicle, config)),
      imu_model_(spec_for(vehicle, config.sensor_noise), model_.dt(), control_rate(vehicle),
                 config.seed),
      control_(imu_, motors_, clock_, controller_, commands_, telemetry_, parameter_channel_),
      wind_rng_(config.seed, 0x3a7) {
  apply_vehicle_parameters(vehicle, controller_.parameters());
  const bool data_ready = config.imu_clock.timing == ImuTiming::kDataReady;
  const float rate = control_.start(data_ready ? WakeSource::kDataReady : WakeSource::kTimer);
  substeps_ = substeps_for(rate, config.physics_hz);
  imu_period_us_ = imu_period_us(rate, config.imu_clock);
  control_period_s_ = control_period_s(rate, config.imu_clock);
  control_period_us_ = static_cast<std::uint64_t>(std::llround(control_period_s_ * 1e6));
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

std::uint64_t Simulation::imu_instant_at_or_before(std::uint64_t t_us) const {
  const double first = static_cast<double>(kStartUs) + config_.imu_clock.phase_us;
  const double k = std::floor((static_cast<double>(t_us) - first) / imu_period_us_);
  return static_cast<std::uint64_t>(std::llround(first + k * imu_period_us_));
}

std::uint64_t Simulation::imu_instant_after(std::uint64_t t_us) const {
  const double first = static_cast<double>(kStartUs) + config_.imu_clock.phase_us;
  const double k = std::floor((static_cast<double>(t_us) - first) / imu_period_us_) + 1.0;
  return static_cast<std::uint64_t>(std::llround(first + k * imu_period_us_));
}

bool Simulation::data_ready_present(std::uint64_t t_us) const {
  const double lost = config_.imu_clock.data_ready_lost_s;
  return lost < 0.0 || static_cast<double>(t_us) < static_cast<double>(kStartUs) + lost * 1e6;
}

// Lockstep: ticks every control period; woken by data-ready, at each IMU instant plus the wake
// latency.
std::uint64_t Simulation::now_us() const {
  if (time_source_) return time_source_();
  const ImuClockConfig& c = config_.imu_clock;
  if (c.timing != ImuTiming::kDataReady) return kStartUs + tick_count_ * control_period_us_;
  const double t =
      c.phase_us + c.wake_latency_us + static_cast<double>(tick_count_) * imu_period_us_;
  return kStartUs + static_cast<std::uint64_t>(std::llround(t));
}

void Simulation::tick() {
  const std::uint64_t now = now_us();
  if (!time_source_ && wake_source() == WakeSource::kDataReady && !data_ready_present(now)) {
    // Lockstep, data-ready gone: the platform's wait times out (two periods, no control step,
    // the motors hold their command) until the supervisor moves the loop to the timer.
    advance_physics(0);
    advance_physics(0);
    on_wait(false);
    return;
  }
  clock_.now = now;
  if (captures_samples()) {
    // Lockstep on the timer: the newest sample advance_physics() took at its instant (the first
    // tick takes one at the instant before it).
    if (next_capture_us_ == 0) {
      imu_.current =
          imu_model_.sample(std::min(now, imu_instant_at_or_before(now)), model_.state().attitude);
      imu_.current.measured = true;
      next_capture_us_ = imu_instant_after(now);
    }
  } else {
    // The tick itself, or the IMU clock's newest instant: woken by data-ready that is the tick
    // less the wake latency; in real time on the timer the content is the state at the tick.
    const bool on_imu_clock =
        config_.imu_clock.timing != ImuTiming::kAtTick &&
        (wake_source() == WakeSource::kDataReady || config_.imu_clock.timing == ImuTiming::kTimer);
    const std::uint64_t instant = on_imu_clock ? std::min(now, imu_instant_at_or_before(now)) : now;
    imu_.current = imu_model_.sample(instant, model_.state().attitude);
    imu_.current.measured = on_imu_clock;
  }
  last_sample_age_us_ = static_cast<std::uint32_t>(now - imu_.current.timestamp_us);
  if (link_up_) {
    PilotCommand c = pilot_;
    c.received_us = now;
    c.sequence = static_cast<std::uint32_t>(tick_count_);
    commands_.write(c);
  }
  control_.step();
  advance_physics(now);
}

bool Simulation::captures_samples() const {
  return !time_source_ && config_.imu_clock.timing == ImuTiming::kTimer;
}

void Simulation::advance_physics(std::uint64_t tick_us) {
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
    // On the timer the IMU samples at its own instants: taken at the first sub-step that reaches
    // one (at most 1 / physics_hz after it), stamped with the instant.
    if (!captures_samples() || tick_us == 0) continue;
    const auto step_end = tick_us + static_cast<std::uint64_t>(std::llround(
                                        static_cast<double>(i + 1) * static_cast<double>(h) * 1e6));
    while (next_capture_us_ != 0 && next_capture_us_ <= step_end) {
      imu_.current = imu_model_.sample(next_capture_us_, model_.state().attitude);
      imu_.current.measured = true;
      next_capture_us_ = imu_instant_after(next_capture_us_);
    }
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
