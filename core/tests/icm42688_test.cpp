// The ICM-42688-P driver against a register-level fake of the chip.
#include "swiftlet/drivers/icm42688.h"

#include <gtest/gtest.h>

#include "swiftlet/drivers/icm42688_registers.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/testing/fake_icm42688.h"

namespace swiftlet {
namespace {

using testing::FakeIcm42688;
namespace reg = icm42688;

struct Rig {
  FakeIcm42688 chip;
  testing::FakeIcm42688Clock clock;
  Icm42688 imu;
  explicit Rig(const Icm42688Settings& s = {}) : imu(chip, clock, s) { clock.chip = &chip; }
};

TEST(Icm42688, StartUpResetsAndConfiguresBothSensors) {
  Icm42688Settings s;
  s.gyro_range = Icm42688GyroRange::k1000dps;
  s.accel_range = Icm42688AccelRange::k4g;
  Rig r(s);
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  EXPECT_EQ(r.imu.identity(), 0x47);
  EXPECT_EQ(r.chip.resets, 1);
  EXPECT_EQ(r.chip.reg(reg::kPwrMgmt0), 0x0F);                 // gyro and accel low-noise
  EXPECT_EQ(r.chip.reg(reg::kGyroConfig0), (1 << 5) | 0x06);   // ±1000 deg/s, 1 kHz
  EXPECT_EQ(r.chip.reg(reg::kAccelConfig0), (2 << 5) | 0x06);  // ±4 g, 1 kHz
  EXPECT_GE(r.chip.now_ms, reg::kStartupWaitMs);
}

// Data-ready on INT1 (pulsed, push-pull, active high, INT_ASYNC_RESET cleared) and a sample rate
// that is one of the chip's: 500 Hz yes, 400 Hz no.
TEST(Icm42688, DataReadyOnInt1AtAnOutputDataRate) {
  Icm42688Settings s;
  ASSERT_TRUE(sample_at_control_rate(s, 500.0f));
  EXPECT_EQ(s.sample_rate_hz, 500.0f);
  Rig r(s);
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  EXPECT_EQ(r.chip.reg(reg::kGyroConfig0) & 0x0F, 15);  // the 500 Hz code
  EXPECT_EQ(r.chip.reg(reg::kAccelConfig0) & 0x0F, 15);
  EXPECT_EQ(r.chip.reg(reg::kIntConfig), 0x03);
  EXPECT_EQ(r.chip.reg(reg::kIntConfig1), 0x00);
  EXPECT_EQ(r.chip.reg(reg::kIntSource0), 0x08);
  Icm42688Settings t;
  EXPECT_FALSE(sample_at_control_rate(t, 400.0f));
  EXPECT_EQ(t.sample_rate_hz, 1000.0f);  // untouched
  EXPECT_TRUE(sample_at_control_rate(t, 2000.0f));
  t.sample_rate_hz = 400.0f;  // not a rate of the chip: refused at start-up, not rounded
  Rig bad(t);
  EXPECT_EQ(bad.imu.init(), ImuStatus::kConfigMismatch);
}

class Icm42688Ranges : public ::testing::TestWithParam<int> {};

TEST_P(Icm42688Ranges, ScalesToSiUnits) {
  Icm42688Settings s;
  s.gyro_range = static_cast<Icm42688GyroRange>(GetParam());
  s.accel_range = static_cast<Icm42688AccelRange>(GetParam());
  s.remap = {{0, 1, 2}, {1, 1, 1}};
  Rig r(s);
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  const float full_dps = 2000.0f / static_cast<float>(1 << GetParam());
  const float full_g = 16.0f / static_cast<float>(1 << GetParam());
  r.chip.gyro_dps[1] = 0.5f * full_dps;
  r.chip.accel_g[0] = -0.25f * full_g;
  r.chip.temperature_c = 41.0f;
  ImuSample out;
  ASSERT_TRUE(r.imu.read(out));
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.y), 0.5f * full_dps, 0.01f * full_dps);
  EXPECT_NEAR(out.accel_m_s2.x, -0.25f * full_g * kGravity, 0.01f);
  EXPECT_NEAR(r.imu.temperature_c(), 41.0f, 0.01f);
}

INSTANTIATE_TEST_SUITE_P(GyroAndAccelRanges, Icm42688Ranges, ::testing::Range(0, 4));

TEST(Icm42688, FailuresAtStartUpAndNoDataAreSaid) {
  {
    Rig r;
    r.chip.unplugged = true;
    EXPECT_EQ(r.imu.init(), ImuStatus::kNoAnswer);
  }
  {
    Rig r;
    r.chip.who_am_i = 0x68;  // an MPU-6050 on the SPI pins
    EXPECT_EQ(r.imu.init(), ImuStatus::kWrongIdentity);
  }
  {
    Rig r;
    ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
    r.chip.write_register(reg::kPwrMgmt0, 0x00);  // sensors off (a brown-out reset, say)
    ImuSample out;
    EXPECT_FALSE(r.imu.read(out));  // "no data" is not a zero reading
    EXPECT_FALSE(out.healthy);
    EXPECT_EQ(r.imu.read_errors(), 1u);
  }
}

TEST(Icm42688, CalibratesAtRestAndRefusesMotion) {
  Rig r;
  ASSERT_EQ(r.imu.init(), ImuStatus::kOk);
  r.chip.gyro_dps[2] = -1.25f;
  ASSERT_EQ(r.imu.calibrate_gyro(), ImuStatus::kOk);
  ImuSample out;
  ASSERT_TRUE(r.imu.read(out));
  EXPECT_NEAR(rad_to_deg(out.gyro_rad_s.z), 0.0f, 0.07f);
  EXPECT_NEAR(rad_to_deg(r.imu.gyro_bias().z), 1.25f, 0.07f);  // body z = -chip z
  r.chip.gyro_dps[2] = 30.0f;
  EXPECT_EQ(r.imu.calibrate_gyro(), ImuStatus::kBiasTooLarge);
}

}  // namespace
}  // namespace swiftlet
