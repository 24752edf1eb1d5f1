#include "swiftlet/sim/replay.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "swiftlet/testing/temp_file.h"

namespace swiftlet::sim {
namespace {

TEST(Replay, FullThrottleClimbsAndZeroFalls) {
  std::string csv = "t,m1,m2,m3,m4\n";
  for (int i = 0; i <= 200; ++i) {  // 2 s: 0.5 s of full throttle, then off
    const double t = i * 0.01;
    const double u = t < 0.5 ? 1.0 : 0.0;
    csv += std::to_string(t) + "," + std::to_string(u) + "," + std::to_string(u) + "," +
           std::to_string(u) + "," + std::to_string(u) + "\n";
  }
  const auto samples = load_motor_csv(testing::write_temp_file("motors.csv", csv));
  ASSERT_EQ(samples.size(), 201u);
  Vehicle v = load_vehicle(preset_path("micro_s3_cam"));
  std::ostringstream out;
  EXPECT_EQ(replay(v, samples, 1000.0f, BodyState{}, out), 201u);
  std::istringstream rows(out.str());
  std::string header, row, last, mid;
  std::getline(rows, header);
  EXPECT_EQ(header.rfind("t,px,py,pz,", 0), 0u);
  for (int i = 0; std::getline(rows, row); ++i) {
    if (i == 50) mid = row;
    last = row;
  }
  auto z_of = [](const std::string& r) {
    std::istringstream f(r);
    std::string cell;
    for (int c = 0; c <= 3; ++c) std::getline(f, cell, ',');
    return std::stod(cell);
  };
  EXPECT_LT(z_of(mid), -0.05);       // climbed (NED z negative)
  EXPECT_GT(z_of(last), z_of(mid));  // and came back down once the motors stopped
}

TEST(Replay, BadLogsAreRejectedWithTheLine) {
  auto error = [](const std::string& body) {
    return testing::load_error("bad.csv", body,
                               [](const std::string& path) { load_motor_csv(path); });
  };
  EXPECT_NE(error("time,a,b\n").find("header must be"), std::string::npos);
  EXPECT_NE(error("t,m1,m2,m3,m4\n0,0.1,0.1\n").find(":2: expected 5 fields"), std::string::npos);
  EXPECT_NE(error("t,m1,m2,m3,m4\n0,0.1,x,0.1,0.1\n").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(error("t,m1,m2,m3,m4\n0,1.5,0,0,0\n").find("outside [0, 1]"), std::string::npos);
  EXPECT_NE(error("t,m1,m2,m3,m4\n0,0,0,0,0\n0,0,0,0,0\n").find("time does not increase"),
            std::string::npos);
  EXPECT_NE(error("t,m1,m2,m3,m4\n").find("no samples"), std::string::npos);
}

}  // namespace
}  // namespace swiftlet::sim
