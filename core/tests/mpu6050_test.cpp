// The MPU-6050 driver against a register-level fake of the chip: the start-up sequence and what
// it leaves in the registers, scaling at every range, the axis remap, the failures a builder
// meets (no chip, a clone, a register that will not take a value, a read error), and the gyro
// calibration at rest and refused in motion.
#include "swiftlet/drivers/mpu6050.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "swiftlet/drivers/mpu6050_registers.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/testing/fake_mpu6050.h"

namespace swiftlet {
namespace {

using testing::FakeMpu6050;
namespace reg = mpu6050;

struct Rig {
  FakeMpu6050 chip;
  testing::FakeMpu6050Clock clock;
  Mpu6050 imu;
  explicit Rig(const Mpu6050Settings& s = {}) : imu(chip, clock, s) { clock.chip = &chip; }
};

TEST(Mpu6050, StartUpSequenceLeavesTheChipConfigured) {
  Mpu6050Settings s;
  s.gyro_range = GyroRange::k1000dps;
  s.accel_range = AccelRange::k4g;
  s.low_pass = GyroLowPass::k42Hz;
  s.sample_rate_hz = 500.0f;
  Rig r(s);
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  EXPECT_EQ(r.imu.identity(), 0x68);
  EXPECT_EQ(r.chip.reg(reg::kPwrMgmt1), 0x01);  // awake, PLL on the X gyro
  EXPECT_EQ(r.chip.reg(reg::kConfig), 3);       // DLPF_CFG 3
  EXPECT_EQ(r.chip.reg(reg::kSmplrtDiv), 1);    // 1 kHz / (1 + 1)
  EXPECT_EQ(r.chip.reg(reg::kGyroConfig), 2 << 3);
  EXPECT_EQ(r.chip.reg(reg::kAccelConfig), 1 << 3);
  EXPECT_EQ(r.chip.reg(reg::kIntEnable), 1);
  EXPECT_FLOAT_EQ(r.imu.sample_rate_hz(), 500.0f);
  // Reset came first, and the driver waited out the chip's 100 ms reset before configuring.
  ASSERT_GE(r.chip.write_count, 2u);
  EXPECT_EQ(r.chip.written[0], reg::kPwrMgmt1);
  EXPECT_GE(r.chip.now_ms, 2 * reg::kResetWaitMs);
}

TEST(Mpu6050, SampleRateDivider) {
  float actual = 0.0f;
  EXPECT_EQ(sample_rate_divider(GyroLowPass::k98Hz, 1000.0f, actual), 0);
  EXPECT_FLOAT_EQ(actual, 1000.0f);
  // 400 Hz is not 1 kHz / (1 + div) for any whole div: the nearest is 333 Hz (the firmware
  // samples at 1 kHz and the 400 Hz loop reads the newest sample).
  EXPECT_EQ(sample_rate_divider(GyroLowPass::k98Hz, 400.0f, actual), 2);
  EXPECT_NEAR(actual, 333.3f, 0.1f);
  EXPECT_EQ(sample_rate_divider(GyroLowPass::k256Hz, 8000.0f, actual), 0);  // 8 kHz, DLPF off
  EXPECT_EQ(sample_rate_divider(GyroLowPass::k98Hz, 1.0f, actual), 255);    // clamped
  EXPECT_NEAR(actual, 3.906f, 0.001f);
}

// Woken by data-ready, the chip must sample at the control rate itself.
TEST(Mpu6050, SamplesAtTheControlRateForDataReady) {
  Mpu6050Settings s;  // 98 Hz low-pass: 1 kHz / n
  ASSERT_TRUE(sample_at_control_rate(s, 500.0f));
  EXPECT_EQ(s.low_pass, GyroLowPass::k98Hz);  // 1 kHz / 2 keeps the low-pass
  EXPECT_EQ(s.sample_rate_hz, 500.0f);
  Mpu6050Settings t;
  ASSERT_TRUE(sample_at_control_rate(t, 400.0f));
  EXPECT_EQ(t.low_pass, GyroLowPass::k256Hz);  // only 8 kHz / 20 makes 400 Hz
  Rig r(t);
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  EXPECT_EQ(r.chip.reg(reg::kSmplrtDiv), 19);
  EXPECT_EQ(r.chip.reg(reg::kConfig), 0);
  EXPECT_EQ(r.chip.reg(reg::kIntPinCfg), 0);  // active high, push-pull, 50 us pulse
  EXPECT_FLOAT_EQ(r.imu.sample_rate_hz(), 400.0f);
  Mpu6050Settings u;
  EXPECT_FALSE(sample_at_control_rate(u, 450.0f));  // neither 1 kHz / n nor 8 kHz / n
  EXPECT_EQ(u.sample_rate_hz, 1000.0f);             // untouched
  EXPECT_FALSE(sample_at_control_rate(u, 0.0f));
}

// A read carries the data-ready time it was given, once; without one, the time it was made.
TEST(Mpu6050, ReadIsStampedWithTheDataReadyTime) {
  Rig r;
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  r.imu.stamp_next_read(123'456);
  ImuSample a, b;
  ASSERT_TRUE(r.imu.read(a));
  EXPECT_TRUE(a.measured);
  EXPECT_EQ(a.timestamp_us, 123'456u);
  ASSERT_TRUE(r.imu.read(b));
  EXPECT_FALSE(b.measured);
  EXPECT_EQ(b.timestamp_us, r.clock.now_us());
}

TEST(Mpu6050, ParsesTheBigEndianBurst) {
  const std::uint8_t b[14] = {0x12, 0x34, 0xFF, 0xFE, 0x80, 0x00, 0x01,
                              0x00, 0x7F, 0xFF, 0x00, 0x01, 0xC0, 0x00};
  const RawInertial r = parse_mpu6050_burst(b);
  EXPECT_EQ(r.accel[0], 0x1234);
  EXPECT_EQ(r.accel[1], -2);
  EXPECT_EQ(r.accel[2], -32768);
  EXPECT_EQ(r.temperature, 256);
  EXPECT_EQ(r.gyro[0], 32767);
  EXPECT_EQ(r.gyro[1], 1);
  EXPECT_EQ(r.gyro[2], -16384);
}

class EveryRange : public ::testing::TestWithParam<int> {};

TEST_P(EveryRange, ScalesToSiUnits) {
  Mpu6050Settings s;
  s.gyro_range = static_cast<GyroRange>(GetParam());
  s.accel_range = static_cast<AccelRange>(GetParam());
  s.remap = {{0, 1, 2}, {1, 1, 1}};  // identity, to check the scaling alone
  Rig r(s);
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  const float full_dps = 250.0f * static_cast<float>(1 << GetParam());
  const float full_g = 2.0f * static_cast<float>(1 << GetParam());
  r.chip.gyro_dps[0] = 0.5f * full_dps;
  r.chip.gyro_dps[1] = -0.25f * full_dps;
  r.chip.gyro_dps[2] = 1.5f * full_dps;  // beyond the range: saturates
  r.chip.accel_g[0] = 0.5f * full_g;
  r.chip.accel_g[2] = -0.75f * full_g;
  r.chip.temperature_c = 40.0f;
  ImuSample out;
  ASSERT_TRUE(r.imu.read(out));
  EXPECT_TRUE(out.healthy);
  const float lsb_dps = 1.0f / gyro_lsb_per_dps(s.gyro_range);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.x), 0.5f * full_dps, lsb_dps + 0.01f * full_dps);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.y), -0.25f * full_dps, lsb_dps + 0.01f * full_dps);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.z), full_dps, 0.01f * full_dps);  // 32767 LSB
  EXPECT_NEAR(out.accel_m_s2.x, 0.5f * full_g * kGravity, 0.01f);
  EXPECT_NEAR(out.accel_m_s2.z, -0.75f * full_g * kGravity, 0.01f);
  EXPECT_NEAR(r.imu.temperature_c(), 40.0f, 0.01f);
  EXPECT_EQ(out.timestamp_us, r.chip.now_ms * 1000);
}

INSTANTIATE_TEST_SUITE_P(GyroAndAccelRanges, EveryRange, ::testing::Range(0, 4));

TEST(Mpu6050, DefaultMountReadsLevelAndRotatesIntoTheBodyFrame) {
  Rig r;  // chip flat, component side up, X forward: body = (x, -y, -z)
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  r.chip.gyro_dps[0] = 10.0f;  // rolling right about the chip's X (forward)
  r.chip.gyro_dps[1] = 20.0f;  // about the chip's Y (left): body -y
  r.chip.gyro_dps[2] = 30.0f;  // about the chip's Z (up): yawing left, body -z
  ImuSample out;
  ASSERT_TRUE(r.imu.read(out));
  EXPECT_NEAR(out.accel_m_s2.z, -kGravity, 0.01f);  // level, at rest: (0, 0, -g) in FRD
  EXPECT_NEAR(out.accel_m_s2.x, 0.0f, 0.01f);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.x), 10.0f, 0.1f);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.y), -20.0f, 0.1f);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.z), -30.0f, 0.1f);
}

TEST(Mpu6050, RemapRefusesMirrorImages) {
  EXPECT_TRUE(is_valid(AxisRemap{}));
  EXPECT_TRUE(is_valid(AxisRemap{{1, 0, 2}, {1, 1, -1}}));   // 90 degrees about z, upside down
  EXPECT_FALSE(is_valid(AxisRemap{{1, 0, 2}, {1, 1, 1}}));   // a swap alone is a mirror
  EXPECT_FALSE(is_valid(AxisRemap{{0, 1, 2}, {1, 1, -1}}));  // one flipped axis is a mirror
  EXPECT_FALSE(is_valid(AxisRemap{{0, 0, 2}, {1, 1, 1}}));
  EXPECT_FALSE(is_valid(AxisRemap{{0, 1, 3}, {1, 1, 1}}));
  Mpu6050Settings s;
  s.remap = {{0, 1, 2}, {1, 1, -1}};
  Rig r(s);
  EXPECT_EQ(r.imu.init(), ImuStatus::kConfigMismatch);
}

TEST(Mpu6050, SaysWhatIsWrongAtStartUp) {
  {
    Rig r;
    r.chip.unplugged = true;
    EXPECT_EQ(r.imu.init(), ImuStatus::kNoAnswer);
  }
  {
    Rig r;
    r.chip.who_am_i = 0x70;  // an MPU-6500 sold as an MPU-6050
    EXPECT_EQ(r.imu.init(), ImuStatus::kWrongIdentity);
    EXPECT_EQ(r.imu.identity(), 0x70);
  }
  {
    Rig r;
    r.chip.ignore_writes_to = reg::kGyroConfig;
    EXPECT_EQ(r.imu.init(), ImuStatus::kConfigMismatch);
    ImuSample out;
    EXPECT_FALSE(r.imu.read(out));  // never reads an unconfigured chip
    EXPECT_FALSE(out.healthy);
  }
}

TEST(Mpu6050, ReadErrorIsCountedAndUnhealthy) {
  Rig r;
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  r.chip.fail_reads_after = 1;
  ImuSample out;
  EXPECT_TRUE(r.imu.read(out));
  EXPECT_FALSE(r.imu.read(out));
  EXPECT_FALSE(out.healthy);
  EXPECT_EQ(r.imu.read_errors(), 1u);
}

TEST(Mpu6050, CalibratesTheGyroBiasAtRest) {
  Rig r;
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  r.chip.gyro_dps[0] = 1.5f;
  r.chip.gyro_dps[1] = -2.0f;
  r.chip.gyro_dps[2] = 0.75f;
  // Noise of a couple of LSB, deterministic.
  r.chip.before_sample = [](FakeMpu6050& c) {
    static int k = 0;
    c.gyro_dps[0] = 1.5f + 0.1f * static_cast<float>((k++ % 5) - 2);
  };
  ASSERT_EQ(r.imu.calibrate_gyro(), ImuStatus::kOk);
  r.chip.before_sample = nullptr;
  r.chip.gyro_dps[0] = 1.5f;
  ImuSample out;
  ASSERT_TRUE(r.imu.read(out));
  // After calibration the drone at rest reads zero rate, in the body frame.
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.x), 0.0f, 0.07f);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.y), 0.0f, 0.07f);
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.z), 0.0f, 0.07f);
  EXPECT_NEAR(rad_to_deg(r.imu.gyro_bias().y), 2.0f, 0.07f);  // body y = -chip y
}

TEST(Mpu6050, CalibrationRefusesWhenMovedOrBiasedBeyondSpec) {
  Rig r;
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  r.chip.before_sample = [](FakeMpu6050& c) {
    static int k = 0;
    c.gyro_dps[2] = 30.0f * std::sin(0.05f * static_cast<float>(k++));  // picked up mid-calibration
  };
  EXPECT_EQ(r.imu.calibrate_gyro(), ImuStatus::kNotAtRest);
  EXPECT_EQ(r.imu.gyro_bias(), Vec3{});  // nothing learnt from a bad run
  r.chip.before_sample = nullptr;
  r.chip.gyro_dps[2] = 25.0f;  // steady but beyond the ±20 deg/s bias specification
  EXPECT_EQ(r.imu.calibrate_gyro(), ImuStatus::kBiasTooLarge);
  Mpu6050 cold(r.chip, r.clock);
  EXPECT_EQ(cold.calibrate_gyro(), ImuStatus::kNotInitialised);
}

}  // namespace
}  // namespace swiftlet
