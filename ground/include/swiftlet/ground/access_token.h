// The ground station's access token: when it serves beyond localhost, every request must show
// it — once in the URL printed at start (`?token=...`), then in the cookie the server sets — so
// that another machine on the field's Wi-Fi cannot open the page and arm the drone.
#pragma once

#include <string>
#include <string_view>

namespace swiftlet::ground {

inline constexpr std::string_view kTokenCookie = "swiftlet_token";

// 128 random bits as 32 hex characters (std::random_device: the kernel's generator on Linux).
std::string make_access_token();

// Compares in time independent of where they differ, so timing does not reveal a prefix.
bool token_matches(std::string_view presented, std::string_view expected);

// The value of `name` in a request target's query ("/x?a=1&token=abc" -> "abc"), or empty.
std::string_view query_value(std::string_view target, std::string_view name);
// The value of cookie `name` in a Cookie header ("a=1; swiftlet_token=abc"), or empty.
std::string_view cookie_value(std::string_view header, std::string_view name);

}  // namespace swiftlet::ground
