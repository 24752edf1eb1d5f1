// Which Host and Origin headers the ground station answers (DNS rebinding).
#include "swiftlet/ground/host_policy.h"

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

TEST(HostPolicy, HostNameDropsThePortAndRefusesMalformedHeaders) {
  EXPECT_EQ(host_name("127.0.0.1:8080"), "127.0.0.1");
  EXPECT_EQ(host_name("localhost"), "localhost");
  EXPECT_EQ(host_name("[::1]:8080"), "[::1]");
  EXPECT_EQ(host_name(""), "");
  EXPECT_EQ(host_name("127.0.0.1:80x"), "");
  EXPECT_EQ(host_name("127.0.0.1:123456"), "");
  EXPECT_EQ(host_name("[::1"), "");
  EXPECT_EQ(host_name("[::1]x"), "");
  EXPECT_EQ(host_name("a b"), "");
  EXPECT_EQ(host_name("evil.example/x"), "");
}

TEST(HostPolicy, OnLocalhostOnlyTheLoopbackNamesAreAnswered) {
  const HostPolicy local;
  for (const char* ok :
       {"127.0.0.1", "127.0.0.1:8080", "localhost:8080", "LocalHost", "[::1]:8080"}) {
    EXPECT_TRUE(host_allowed(ok, local)) << ok;
  }
  // A rebinding name resolves to 127.0.0.1 but is not one of ours; an IP literal is not either.
  for (const char* bad : {"evil.example", "evil.example:8080", "192.168.4.2:8080",
                          "localhost.evil.example", "", "127.0.0.1.", "x"}) {
    EXPECT_FALSE(host_allowed(bad, local)) << bad;
  }
}

TEST(HostPolicy, BeyondLocalhostIpLiteralsAndTheAllowedNames) {
  HostPolicy field;
  field.any_ip_literal = true;
  field.extra_names = {"gcs.local"};
  for (const char* ok : {"192.168.4.2:8080", "10.0.0.1", "GCS.local:8080", "localhost"}) {
    EXPECT_TRUE(host_allowed(ok, field)) << ok;
  }
  for (const char* bad :
       {"evil.example", "256.1.1.1", "1.2.3", "1.2.3.4.5", "1..2.3", "gcs.local.evil"}) {
    EXPECT_FALSE(host_allowed(bad, field)) << bad;
  }
}

TEST(HostPolicy, OriginMustBeExactlyTheHostsOwn) {
  EXPECT_TRUE(origin_allowed("", "127.0.0.1:8080"));  // not a browser
  EXPECT_TRUE(origin_allowed("http://127.0.0.1:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(origin_allowed("http://127.0.0.1:8081", "127.0.0.1:8080"));
  EXPECT_FALSE(origin_allowed("https://127.0.0.1:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(origin_allowed("http://evil.example", "127.0.0.1:8080"));
  EXPECT_FALSE(origin_allowed("null", "127.0.0.1:8080"));
}

}  // namespace
}  // namespace swiftlet::ground
