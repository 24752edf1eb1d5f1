#include "broad_trial.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "orientation_error.h"
#include "swiftlet/testing/temp_file.h"

namespace swiftlet::ahrs {
namespace {

constexpr const char* kHeader = "t,gx,gy,gz,ax,ay,az,mx,my,mz,qw,qx,qy,qz,movement";

// Writes `body` to a temporary CSV and returns its path.

std::string row(double t, const char* imu = "0.01,0.02,0.03,0.1,0.2,9.8,20,0,-40",
                const char* ref = "1,0,0,0", int movement = 1) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%g,%s,%s,%d\n", t, imu, ref, movement);
  return buf;
}

TEST(BroadCsv, ReadsSamplesRateAndMask) {
  const std::string path = testing::write_temp_file(
      "ok.csv", std::string("# trial; sampling_rate_hz=200.0; units\n") + kHeader + "\n" +
                    row(0.0, "0.01,0.02,0.03,0.1,0.2,9.8,20,0,-40", "nan,nan,nan,nan", 0) +
                    row(0.005) + row(0.010));
  const LoadResult r = load_broad_csv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.trial.sample_rate_hz, 200.0);
  ASSERT_EQ(r.trial.samples.size(), 3u);
  EXPECT_FALSE(r.trial.samples[0].reference_valid);  // NaN reference: kept, not scored
  EXPECT_FALSE(r.trial.samples[0].movement);
  EXPECT_TRUE(r.trial.samples[1].reference_valid);
  EXPECT_FLOAT_EQ(r.trial.samples[1].accel.z, 9.8f);
  EXPECT_FLOAT_EQ(r.trial.samples[2].mag.z, -40.0f);
  EXPECT_EQ(r.trial.name, "ok");
}

TEST(BroadCsv, ColumnsMayComeInAnyOrder) {
  const std::string path = testing::write_temp_file(
      "order.csv",
      "movement,t,qw,qx,qy,qz,gx,gy,gz,ax,ay,az,mx,my,mz\n"
      "1,0,1,0,0,0,0.5,0,0,0,0,9.8,1,0,0\n1,0.01,1,0,0,0,0.5,0,0,0,0,9.8,1,0,0\n");
  const LoadResult r = load_broad_csv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FLOAT_EQ(r.trial.samples[0].gyro.x, 0.5f);
  EXPECT_NEAR(r.trial.sample_rate_hz, 100.0, 1e-9);  // no comment: from the median spacing
}

TEST(BroadCsv, NanSensorRowsAreCountedAndNotFed) {
  const std::string path =
      testing::write_temp_file("nan.csv", std::string(kHeader) + "\n" + row(0) +
                                              row(0.01, "nan,0,0,0,0,9.8,1,0,0") + row(0.02));
  const LoadResult r = load_broad_csv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.trial.invalid_imu_rows, 1u);
  EXPECT_FALSE(r.trial.samples[1].imu_valid);
}

struct BadCase {
  const char* name;
  std::string body;
  const char* message;
};

class BroadCsvErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(BroadCsvErrors, GiveAClearMessage) {
  const LoadResult r = load_broad_csv(
      testing::write_temp_file(std::string(GetParam().name) + ".csv", GetParam().body));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(GetParam().message), std::string::npos) << r.error;
  EXPECT_TRUE(r.trial.samples.empty() || !r.ok);
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, BroadCsvErrors,
    ::testing::Values(
        BadCase{"empty", "", "no header"},
        BadCase{"missing_column",
                "t,gx,gy,gz,ax,ay,az,mx,my,mz,qw,qx,qy,qz\n0,0,0,0,0,0,9.8,1,0,0,1,0,0,0\n",
                "lacks column 'movement'"},
        BadCase{"wrong_header", "time;gyro;acc\n0;1;2\n", "lacks column 't'"},
        BadCase{"short_row", std::string(kHeader) + "\n0,1,2\n", ":2: 3 fields"},
        BadCase{"not_a_number", std::string(kHeader) + "\n" + row(0, "0.1,abc,0,0,0,9.8,1,0,0"),
                "column 'gy': not a number: 'abc'"},
        BadCase{"one_sample", std::string(kHeader) + "\n" + row(0), "fewer than two samples"},
        BadCase{"time_stuck", std::string(kHeader) + "\n" + row(0) + row(0) + row(0),
                "'t' does not increase"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(BroadCsv, MissingFileIsAnError) {
  const LoadResult r = load_broad_csv("/nonexistent/trial.csv");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot open"), std::string::npos);
}

// BROAD's error decomposition, hand-checked: a rotation about the vertical is pure heading
// error, about a horizontal axis pure inclination error.
TEST(OrientationError, DecomposesHeadingAndInclination) {
  const double h = std::sin(0.5 * 10.0 * M_PI / 180.0), c = std::cos(0.5 * 10.0 * M_PI / 180.0);
  const ErrorAngles yaw = orientation_error({c, 0, 0, h}, {1, 0, 0, 0});
  EXPECT_NEAR(yaw.total_deg, 10.0, 1e-9);
  EXPECT_NEAR(yaw.heading_deg, 10.0, 1e-9);
  EXPECT_NEAR(yaw.inclination_deg, 0.0, 1e-6);
  const ErrorAngles tilt = orientation_error({c, h, 0, 0}, {1, 0, 0, 0});
  EXPECT_NEAR(tilt.total_deg, 10.0, 1e-9);
  EXPECT_NEAR(tilt.heading_deg, 0.0, 1e-9);
  EXPECT_NEAR(tilt.inclination_deg, 10.0, 1e-9);
  const ErrorAngles none = orientation_error({0.5, 0.5, 0.5, 0.5}, {-0.5, -0.5, -0.5, -0.5});
  EXPECT_NEAR(none.total_deg, 0.0, 1e-6);  // q and -q are the same rotation
}

TEST(OrientationError, NedToEnuSwapsNorthEastAndFlipsDown) {
  // Identity in NED (body x north, z down) is, in ENU, x along north = +y_enu, z down = -z_enu.
  const ReferenceQuaternion q = ned_to_enu(Quaternion::identity());
  // Rotate body x = (1,0,0) by q: expect (0,1,0).
  const double x = 1 - 2 * (q.y * q.y + q.z * q.z), y = 2 * (q.x * q.y + q.w * q.z),
               z = 2 * (q.x * q.z - q.w * q.y);
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(y, 1.0, 1e-12);
  EXPECT_NEAR(z, 0.0, 1e-12);
}

}  // namespace
}  // namespace swiftlet::ahrs
