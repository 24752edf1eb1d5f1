#include "swiftlet/ground/static_files.h"

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

std::string served(std::string_view target) {
  const Resolution r = resolve_static_target(target);
  return r.file ? r.file->relative_path : std::string("REFUSED: ") + to_string(r.error);
}

TEST(StaticFiles, MapsTargetsBelowTheWebRoot) {
  EXPECT_EQ(served("/"), "index.html");
  EXPECT_EQ(served("/app.js"), "app.js");
  EXPECT_EQ(served("/vendor/uplot/uPlot.min.css"), "vendor/uplot/uPlot.min.css");
  EXPECT_EQ(served("/vendor/"), "vendor/index.html");
  EXPECT_EQ(served("//a//b"), "a/b");
  EXPECT_EQ(served("/app.js?v=3#x"), "app.js");
  EXPECT_EQ(served("/my%20page.html"), "my page.html");
  EXPECT_EQ(resolve_static_target("/app.js").file->content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(resolve_static_target("/").file->content_type, "text/html; charset=utf-8");
  EXPECT_EQ(content_type_for("blob.bin"), "application/octet-stream");
}

TEST(StaticFiles, RefusesEveryWayOut) {
  for (const char* t : {"/../etc/passwd", "/a/../../etc/passwd", "/%2e%2e/etc/passwd", "/%2E%2e/x",
                        "/a/%2e%2e/%2e%2e/x", "/a%2f..%2fb", "/..", "/.", "/a/./b", "/a\\..\\b",
                        "/a%5c..%5cb", "/a%00.html", "/a\n.html", "/a%7f"}) {
    const Resolution r = resolve_static_target(t);
    EXPECT_FALSE(r.file.has_value()) << t;
    EXPECT_EQ(r.error, TargetError::kForbidden) << t;
  }
  EXPECT_EQ(resolve_static_target("etc/passwd").error, TargetError::kNotAbsolute);
  EXPECT_EQ(resolve_static_target("").error, TargetError::kNotAbsolute);
  EXPECT_EQ(resolve_static_target("http://x/").error, TargetError::kNotAbsolute);
  EXPECT_EQ(resolve_static_target("/a%2").error, TargetError::kBadEscape);
  EXPECT_EQ(resolve_static_target("/a%").error, TargetError::kBadEscape);
  EXPECT_EQ(resolve_static_target("/a%zz").error, TargetError::kBadEscape);
  EXPECT_EQ(resolve_static_target(std::string(2000, '/')).error, TargetError::kTooLong);
  // A dotted name is fine; only whole "." and ".." segments are not.
  EXPECT_EQ(served("/a..b/.hidden"), "a..b/.hidden");
}

}  // namespace
}  // namespace swiftlet::ground
