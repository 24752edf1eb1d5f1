#include "swiftlet/drivers/motor_protocol.h"

#include <cmath>

namespace swiftlet::motor_protocol {

namespace {
float clamp01(float c) { return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f; }  // NaN -> 0
}  // namespace

std::uint32_t brushed_duty(float command, unsigned resolution_bits) {
  if (resolution_bits == 0 || resolution_bits > 20) return 0;
  const float full = static_cast<float>((1u << resolution_bits) - 1u);
  return static_cast<std::uint32_t>(std::lround(clamp01(command) * full));
}

float esc_pwm_pulse_us(float command) { return 1000.0f + 1000.0f * clamp01(command); }
float oneshot125_pulse_us(float command) { return 125.0f + 125.0f * clamp01(command); }

std::uint32_t pulse_duty(float pulse_us, float frequency_hz, unsigned resolution_bits) {
  if (resolution_bits == 0 || resolution_bits > 20 || !(frequency_hz > 0.0f) || !(pulse_us > 0.0f))
    return 0;
  const float period_us = 1e6f / frequency_hz;
  const float fraction = pulse_us < period_us ? pulse_us / period_us : 1.0f;
  return static_cast<std::uint32_t>(
      std::lround(fraction * static_cast<float>(1u << resolution_bits)));
}

std::uint16_t dshot_throttle(float command, bool armed) {
  if (!armed) return kDshotStop;
  const float span = static_cast<float>(kDshotMaxThrottle - kDshotMinThrottle);
  return static_cast<std::uint16_t>(kDshotMinThrottle + std::lround(clamp01(command) * span));
}

std::uint16_t dshot_frame(std::uint16_t value, bool telemetry) {
  if (value > kDshotMaxThrottle) value = kDshotMaxThrottle;
  const std::uint16_t packet = static_cast<std::uint16_t>((value << 1) | (telemetry ? 1 : 0));
  const std::uint16_t crc = (packet ^ (packet >> 4) ^ (packet >> 8)) & 0x0F;
  return static_cast<std::uint16_t>((packet << 4) | crc);
}

bool dshot_crc_ok(std::uint16_t frame) {
  const std::uint16_t packet = frame >> 4;
  return ((packet ^ (packet >> 4) ^ (packet >> 8)) & 0x0F) == (frame & 0x0F);
}

DshotTiming dshot_timing(DshotSpeed speed, std::uint32_t tick_hz) {
  DshotTiming t;
  const double bit = static_cast<double>(tick_hz) / (1000.0 * static_cast<double>(speed));
  t.bit_ticks = static_cast<std::uint32_t>(std::lround(bit));
  const auto one_high = static_cast<std::uint16_t>(std::lround(bit * 0.75));
  const auto zero_high = static_cast<std::uint16_t>(std::lround(bit * 0.375));
  t.one = {one_high, static_cast<std::uint16_t>(t.bit_ticks - one_high)};
  t.zero = {zero_high, static_cast<std::uint16_t>(t.bit_ticks - zero_high)};
  return t;
}

void dshot_pulses(std::uint16_t frame, const DshotTiming& t, PulseTicks out[16]) {
  for (int i = 0; i < 16; ++i) out[i] = (frame & (0x8000u >> i)) != 0 ? t.one : t.zero;
}

}  // namespace swiftlet::motor_protocol
