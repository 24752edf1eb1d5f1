// Motor outputs on the wire: PWM duties and pulses, DShot values, frames and bit timings.
#include "swiftlet/drivers/motor_protocol.h"

#include <cmath>

#include <gtest/gtest.h>

namespace swiftlet::motor_protocol {
namespace {

TEST(MotorProtocol, BrushedDuty) {
  EXPECT_EQ(brushed_duty(0.0f, 11), 0u);
  EXPECT_EQ(brushed_duty(1.0f, 11), 2047u);
  EXPECT_EQ(brushed_duty(0.5f, 11), 1024u);
  EXPECT_EQ(brushed_duty(1.7f, 11), 2047u);
  EXPECT_EQ(brushed_duty(-0.2f, 11), 0u);
  EXPECT_EQ(brushed_duty(NAN, 11), 0u);  // a NaN command must stop the motor, not spin it
  EXPECT_EQ(brushed_duty(0.5f, 0), 0u);
}

TEST(MotorProtocol, EscPulses) {
  EXPECT_FLOAT_EQ(esc_pwm_pulse_us(0.0f), 1000.0f);
  EXPECT_FLOAT_EQ(esc_pwm_pulse_us(1.0f), 2000.0f);
  EXPECT_FLOAT_EQ(oneshot125_pulse_us(0.5f), 187.5f);
  EXPECT_FLOAT_EQ(oneshot125_pulse_us(NAN), 125.0f);
  // 1500 us at 400 Hz (2500 us period), 14 bits: 0.6 of 16384.
  EXPECT_EQ(pulse_duty(1500.0f, 400.0f, 14), 9830u);
  // OneShot125 at 2 kHz (500 us): 250 us is half.
  EXPECT_EQ(pulse_duty(250.0f, 2000.0f, 12), 2048u);
  EXPECT_EQ(pulse_duty(5000.0f, 400.0f, 12), 4096u);  // longer than the period: always high
  EXPECT_EQ(pulse_duty(1500.0f, 0.0f, 12), 0u);
}

TEST(MotorProtocol, DshotThrottle) {
  EXPECT_EQ(dshot_throttle(0.8f, false), 0);  // disarmed: stop, whatever the command
  EXPECT_EQ(dshot_throttle(0.0f, true), 48);  // armed idle: the lowest throttle, not a command
  EXPECT_EQ(dshot_throttle(1.0f, true), 2047);
  EXPECT_EQ(dshot_throttle(0.5f, true), 1048);
  EXPECT_EQ(dshot_throttle(NAN, true), 48);
}

TEST(MotorProtocol, DshotFrameAndCrc) {
  // 1046 without telemetry: 10000010110 0 0110 (the usual worked example of the DShot frame).
  EXPECT_EQ(dshot_frame(1046, false), 0x82C6);
  EXPECT_TRUE(dshot_crc_ok(0x82C6));
  EXPECT_FALSE(dshot_crc_ok(0x82C7));
  EXPECT_EQ(dshot_frame(0, false), 0x0000);
  const std::uint16_t cmd = dshot_frame(kDshotSaveSettings, true);
  EXPECT_EQ(cmd >> 5, kDshotSaveSettings);
  EXPECT_EQ((cmd >> 4) & 1, 1);
  EXPECT_TRUE(dshot_crc_ok(cmd));
  EXPECT_EQ(dshot_frame(5000, false) >> 5, 2047);  // clamped
  // Every single-bit error in the value or telemetry bit is caught by the CRC.
  for (std::uint16_t v = 0; v <= 2047; v += 89) {
    const std::uint16_t f = dshot_frame(v, v & 1);
    for (int bit = 4; bit < 16; ++bit)
      EXPECT_FALSE(dshot_crc_ok(static_cast<std::uint16_t>(f ^ (1u << bit))));
  }
}

TEST(MotorProtocol, DshotTimingAtTheRmtClock) {
  // The S3's RMT at 40 MHz (80 MHz APB / 2): DShot600 bits of 66.7 ticks = 1.67 us.
  const DshotTiming t600 = dshot_timing(DshotSpeed::kDshot600, 40'000'000);
  EXPECT_EQ(t600.bit_ticks, 67u);
  EXPECT_EQ(t600.one.high, 50);   // 1.25 us
  EXPECT_EQ(t600.zero.high, 25);  // 0.625 us
  EXPECT_EQ(t600.one.high + t600.one.low, 67);
  EXPECT_EQ(t600.zero.high + t600.zero.low, 67);
  const DshotTiming t300 = dshot_timing(DshotSpeed::kDshot300, 40'000'000);
  EXPECT_EQ(t300.bit_ticks, 133u);  // 3.33 us
  EXPECT_EQ(t300.one.high, 100);    // 2.5 us
  PulseTicks p[16];
  dshot_pulses(0x82C6, t600, p);
  EXPECT_EQ(p[0].high, t600.one.high);  // MSB first
  EXPECT_EQ(p[1].high, t600.zero.high);
  EXPECT_EQ(p[15].high, t600.zero.high);  // ...0110
  EXPECT_EQ(p[14].high, t600.one.high);
}

}  // namespace
}  // namespace swiftlet::motor_protocol
