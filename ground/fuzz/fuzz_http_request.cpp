// libFuzzer target for what the ground station's HTTP server reads from a request before it
// answers: the target through the web root's traversal guard, the Host and Origin headers
// through the DNS-rebinding policy, and the token from the query and the cookie. The input is
// split at its first three newlines into target, Host, Origin and Cookie.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "swiftlet/ground/access_token.h"
#include "swiftlet/ground/host_policy.h"
#include "swiftlet/ground/static_files.h"

namespace {
std::string_view next_line(std::string_view& rest) {
  const std::size_t end = rest.find('\n');
  const std::string_view line = rest.substr(0, end);
  rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  return line;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swiftlet::ground;
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  const std::string_view target = next_line(rest), host = next_line(rest), origin = next_line(rest),
                         cookie = rest;
  const Resolution r = resolve_static_target(target);
  if (r.file) {
    // Never a way out of the web root, whatever the escapes.
    const std::string_view p = r.file->relative_path;
    if (p.empty() || p.front() == '/' || p.find('\\') != std::string::npos) __builtin_trap();
    for (std::string_view walk = p; !walk.empty();) {
      const std::size_t slash = walk.find('/');
      const std::string_view segment = walk.substr(0, slash);
      if (segment == ".." || segment == "." || segment.empty()) __builtin_trap();
      walk = slash == std::string_view::npos ? std::string_view() : walk.substr(slash + 1);
    }
  }
  HostPolicy policy;
  policy.any_ip_literal = size % 2 == 0;
  policy.extra_names = {"gcs.local"};
  const bool host_ok = host_allowed(host, policy);
  const std::string_view name = host_name(host);
  if (host_ok && name.empty()) __builtin_trap();
  (void)origin_allowed(origin, host);
  (void)token_matches(query_value(target, "token"), "0123456789abcdef0123456789abcdef");
  (void)token_matches(cookie_value(cookie, kTokenCookie), "0123456789abcdef0123456789abcdef");
  return 0;
}
