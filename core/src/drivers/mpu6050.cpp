#include "swiftlet/drivers/mpu6050.h"

#include <cmath>

#include "swiftlet/drivers/mpu6050_registers.h"
#include "swiftlet/math/angle.h"

namespace swiftlet {

namespace reg = mpu6050;

float gyro_lsb_per_dps(GyroRange r) {
  switch (r) {
    case GyroRange::k250dps: return 131.0f;
    case GyroRange::k500dps: return 65.5f;
    case GyroRange::k1000dps: return 32.8f;
    case GyroRange::k2000dps: return 16.4f;
  }
  return 16.4f;
}

float accel_lsb_per_g(AccelRange r) {
  switch (r) {
    case AccelRange::k2g: return 16384.0f;
    case AccelRange::k4g: return 8192.0f;
    case AccelRange::k8g: return 4096.0f;
    case AccelRange::k16g: return 2048.0f;
  }
  return 2048.0f;
}

std::uint8_t sample_rate_divider(GyroLowPass lp, float rate_hz, float& actual_hz) {
  const float output_hz = lp == GyroLowPass::k256Hz ? 8000.0f : 1000.0f;
  float div = rate_hz > 0.0f ? std::round(output_hz / rate_hz) - 1.0f : 0.0f;
  div = div < 0.0f ? 0.0f : (div > 255.0f ? 255.0f : div);
  actual_hz = output_hz / (1.0f + div);
  return static_cast<std::uint8_t>(div);
}

Mpu6050Raw parse_burst(const std::uint8_t b[14]) {
  auto word = [b](int i) { return static_cast<std::int16_t>(static_cast<std::uint16_t>((b[i] << 8) | b[i + 1])); };
  Mpu6050Raw r;
  for (int i = 0; i < 3; ++i) r.accel[i] = word(2 * i);
  r.temperature = word(6);
  for (int i = 0; i < 3; ++i) r.gyro[i] = word(8 + 2 * i);
  return r;
}

const char* to_string(Mpu6050Status s) {
  switch (s) {
    case Mpu6050Status::kOk: return "ok";
    case Mpu6050Status::kNoAnswer: return "no answer on the bus (wiring, address, pull-ups)";
    case Mpu6050Status::kWrongIdentity: return "WHO_AM_I is not 0x68 (not an MPU-6050)";
    case Mpu6050Status::kConfigMismatch: return "configuration did not read back";
    case Mpu6050Status::kNotAtRest: return "moved during gyro calibration";
    case Mpu6050Status::kBiasTooLarge: return "gyro bias beyond its specification";
    case Mpu6050Status::kNotInitialised: return "not initialised";
  }
  return "?";
}

Mpu6050::Mpu6050(hal::RegisterBus& bus, const hal::Clock& clock, const Mpu6050Settings& settings)
    : bus_(bus), clock_(clock), s_(settings) {}

Mpu6050Status Mpu6050::init() {
  ready_ = false;
  if (!is_valid(s_.remap)) return Mpu6050Status::kConfigMismatch;
  if (!bus_.read_registers(reg::kWhoAmI, &identity_, 1)) return Mpu6050Status::kNoAnswer;
  if (identity_ != reg::kWhoAmIValue) return Mpu6050Status::kWrongIdentity;
  // Reset, then reset the signal paths, as the register map's reset procedure asks [RM 4.28].
  if (!bus_.write_register(reg::kPwrMgmt1, reg::kDeviceReset)) return Mpu6050Status::kNoAnswer;
  bus_.delay_ms(reg::kResetWaitMs);
  if (!bus_.write_register(reg::kSignalPathReset, reg::kSignalPathResetAll)) return Mpu6050Status::kNoAnswer;
  bus_.delay_ms(reg::kResetWaitMs);
  float actual = 0.0f;
  const std::uint8_t div = sample_rate_divider(s_.low_pass, s_.sample_rate_hz, actual);
  const struct { std::uint8_t reg, value; } writes[] = {
      {reg::kPwrMgmt1, reg::kClockPllGyroX},  // awake, PLL clock
      {reg::kPwrMgmt2, 0x00},                 // every axis on
      {reg::kConfig, static_cast<std::uint8_t>(s_.low_pass)},
      {reg::kSmplrtDiv, div},
      {reg::kGyroConfig, static_cast<std::uint8_t>(static_cast<std::uint8_t>(s_.gyro_range) << 3)},
      {reg::kAccelConfig, static_cast<std::uint8_t>(static_cast<std::uint8_t>(s_.accel_range) << 3)},
      {reg::kIntEnable, reg::kDataReadyEnable},
  };
  for (const auto& w : writes) {
    if (!bus_.write_register(w.reg, w.value)) return Mpu6050Status::kNoAnswer;
  }
  for (const auto& w : writes) {
    std::uint8_t back = 0;
    if (!bus_.read_registers(w.reg, &back, 1)) return Mpu6050Status::kNoAnswer;
    if (back != w.value) return Mpu6050Status::kConfigMismatch;
  }
  bus_.delay_ms(reg::kStartupWaitMs);
  gyro_scale_ = deg_to_rad(1.0f / gyro_lsb_per_dps(s_.gyro_range));
  accel_scale_ = kGravity / accel_lsb_per_g(s_.accel_range);
  actual_rate_hz_ = actual;
  ready_ = true;
  return Mpu6050Status::kOk;
}

bool Mpu6050::read_raw(Mpu6050Raw& raw) {
  std::uint8_t b[reg::kBurstLength];
  if (!bus_.read_registers(reg::kAccelXoutH, b, sizeof b)) {
    ++read_errors_;
    return false;
  }
  raw = parse_burst(b);
  return true;
}

bool Mpu6050::read(ImuSample& out) {
  out.healthy = false;
  out.has_mag = false;
  Mpu6050Raw raw;
  if (!ready_ || !read_raw(raw)) return false;
  out.timestamp_us = clock_.now_us();
  const Vec3 gyro{raw.gyro[0] * gyro_scale_, raw.gyro[1] * gyro_scale_, raw.gyro[2] * gyro_scale_};
  // The chip's accelerometer reads +1 g up its Z when flat (specific force), as ImuSample wants.
  const Vec3 accel{raw.accel[0] * accel_scale_, raw.accel[1] * accel_scale_, raw.accel[2] * accel_scale_};
  out.gyro_rad_s = apply(s_.remap, gyro) - bias_rad_s_;
  out.accel_m_s2 = apply(s_.remap, accel);
  temperature_c_ = raw.temperature / reg::kTempLsbPerDegC + reg::kTempOffsetDegC;
  out.healthy = true;
  return true;
}

Mpu6050Status Mpu6050::calibrate_gyro() {
  if (!ready_) return Mpu6050Status::kNotInitialised;
  // Welford's running mean and variance per axis (no sample buffer: no heap, small stack;
  // numerically stable in float over the few hundred samples).
  float mean[3] = {0, 0, 0}, m2[3] = {0, 0, 0};
  int n = 0;
  for (int i = 0; i < s_.calibration_samples; ++i) {
    bus_.delay_ms(1);
    Mpu6050Raw raw;
    if (!read_raw(raw)) return Mpu6050Status::kNoAnswer;
    ++n;
    for (int a = 0; a < 3; ++a) {
      const float x = static_cast<float>(raw.gyro[a]) / gyro_lsb_per_dps(s_.gyro_range);
      const float d = x - mean[a];
      mean[a] += d / static_cast<float>(n);
      m2[a] += d * (x - mean[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    const float std_dps = n > 1 ? std::sqrt(m2[a] / static_cast<float>(n - 1)) : 0.0f;
    if (std_dps > s_.max_rest_std_dps) return Mpu6050Status::kNotAtRest;
    if (std::fabs(mean[a]) > s_.max_bias_dps) return Mpu6050Status::kBiasTooLarge;
  }
  const Vec3 sensor_bias{deg_to_rad(mean[0]), deg_to_rad(mean[1]), deg_to_rad(mean[2])};
  bias_rad_s_ = apply(s_.remap, sensor_bias);
  return Mpu6050Status::kOk;
}

}  // namespace swiftlet
