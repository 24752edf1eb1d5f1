#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "key_file.h"
#include "udp_socket.h"

namespace swiftlet::ports {
namespace {

TEST(PosixUdp, LoopbackDatagramsBothWaysAndOversizeIsReported) {
  PosixUdp a, b;
  ASSERT_TRUE(a.open({0x7f000001, 0})) << a.error();
  ASSERT_TRUE(b.open({0x7f000001, 0})) << b.error();
  const std::uint8_t msg[5] = {1, 2, 3, 4, 5};
  ASSERT_TRUE(a.send(b.local(), msg, sizeof msg));
  ASSERT_TRUE(b.wait_readable(1000));
  std::uint8_t buf[16];
  hal::Endpoint from;
  EXPECT_EQ(b.receive(buf, sizeof buf, from), 5u);
  EXPECT_EQ(from, a.local());
  EXPECT_EQ(b.receive(buf, sizeof buf, from), hal::kNoDatagram);  // nothing more: never blocks
  std::uint8_t big[64] = {};
  ASSERT_TRUE(a.send(b.local(), big, sizeof big));
  ASSERT_TRUE(b.wait_readable(1000));
  EXPECT_EQ(b.receive(buf, sizeof buf, from), sizeof buf + 1);  // truncated: flagged
}

// An empty datagram is taken and reported as size 0, not mistaken for "nothing waiting": the
// datagram behind it is still there for the same drain loop.
TEST(PosixUdp, AnEmptyDatagramIsReportedAndDoesNotHideTheNext) {
  PosixUdp a, b;
  ASSERT_TRUE(a.open({0x7f000001, 0})) << a.error();
  ASSERT_TRUE(b.open({0x7f000001, 0})) << b.error();
  const std::uint8_t msg[3] = {7, 8, 9};
  ASSERT_TRUE(a.send(b.local(), msg, 0));
  ASSERT_TRUE(a.send(b.local(), msg, sizeof msg));
  ASSERT_TRUE(b.wait_readable(1000));
  std::uint8_t buf[16];
  hal::Endpoint from;
  EXPECT_EQ(b.receive(buf, sizeof buf, from), 0u);
  EXPECT_EQ(from, a.local());
  ASSERT_TRUE(b.wait_readable(1000));
  EXPECT_EQ(b.receive(buf, sizeof buf, from), 3u);
  EXPECT_EQ(b.receive(buf, sizeof buf, from), hal::kNoDatagram);
}

TEST(PosixUdp, BindFailureIsReported) {
  PosixUdp a, b;
  ASSERT_TRUE(a.open({0x7f000001, 0}));
  EXPECT_FALSE(b.open(a.local()));  // port taken
  EXPECT_NE(b.error().find("bind"), std::string::npos);
}

TEST(Endpoint, ParsesAndPrints) {
  hal::Endpoint e;
  ASSERT_TRUE(parse_endpoint("127.0.0.1:14650", 1, e));
  EXPECT_EQ(e.ipv4, 0x7f000001u);
  EXPECT_EQ(e.port, 14650);
  ASSERT_TRUE(parse_endpoint("10.0.0.2", 14651, e));
  EXPECT_EQ(e.port, 14651);
  EXPECT_EQ(to_string(e), "10.0.0.2:14651");
  EXPECT_FALSE(parse_endpoint("localhost:1", 1, e));
  EXPECT_FALSE(parse_endpoint("1.2.3.4:0", 1, e));
  EXPECT_FALSE(parse_endpoint("1.2.3.4:99999", 1, e));
  EXPECT_FALSE(parse_endpoint("1.2.3.4:x", 1, e));
}

TEST(KeyFile, CreatedOnceOwnerOnlyAndReadBackTheSame) {
  const std::string dir = ::testing::TempDir() + "swiftlet_key_test";
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/link.key";
  LinkKey k1{}, k2{};
  std::string error;
  EXPECT_FALSE(load_key(path, false, k1, error));  // absent and not allowed to create
  ASSERT_TRUE(load_key(path, true, k1, error)) << error;
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_TRUE(load_key(path, true, k2, error)) << error;
  EXPECT_EQ(k1, k2);
  EXPECT_NE(k1, LinkKey{});  // random, not zeros
  chmod(path.c_str(), 0644);
  EXPECT_FALSE(load_key(path, true, k2, error));
  EXPECT_NE(error.find("chmod 600"), std::string::npos);
  chmod(path.c_str(), 0600);
  std::ofstream(path) << "zz\n";
  EXPECT_FALSE(load_key(path, true, k2, error));
  EXPECT_NE(error.find("64 hex"), std::string::npos);
}

}  // namespace
}  // namespace swiftlet::ports
