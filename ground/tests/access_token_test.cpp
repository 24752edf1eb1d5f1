#include "swiftlet/ground/access_token.h"

#include <set>

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

TEST(AccessToken, IsRandomHex) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string t = make_access_token();
    ASSERT_EQ(t.size(), 32u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos);
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(AccessToken, MatchesOnlyTheSameToken) {
  EXPECT_TRUE(token_matches("abc123", "abc123"));
  EXPECT_FALSE(token_matches("abc124", "abc123"));
  EXPECT_FALSE(token_matches("abc12", "abc123"));
  EXPECT_FALSE(token_matches("", ""));  // no token configured never matches
}

TEST(AccessToken, FindsQueryAndCookieValues) {
  EXPECT_EQ(query_value("/?token=abc", "token"), "abc");
  EXPECT_EQ(query_value("/x?a=1&token=abc&b=2", "token"), "abc");
  EXPECT_EQ(query_value("/x?a=1&mytoken=abc", "token"), "");
  EXPECT_EQ(query_value("/x?token=abc#frag", "token"), "abc");
  EXPECT_EQ(query_value("/x", "token"), "");
  EXPECT_EQ(cookie_value("a=1; swiftlet_token=abc; b=2", kTokenCookie), "abc");
  EXPECT_EQ(cookie_value("swiftlet_token=abc", kTokenCookie), "abc");
  EXPECT_EQ(cookie_value("xswiftlet_token=abc", kTokenCookie), "");
  EXPECT_EQ(cookie_value("", kTokenCookie), "");
}

}  // namespace
}  // namespace swiftlet::ground
