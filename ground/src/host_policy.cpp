#include "swiftlet/ground/host_policy.h"

#include <cctype>

namespace swiftlet::ground {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

bool is_ipv4_literal(std::string_view s) {
  for (int part = 0; part < 4; ++part) {
    const std::size_t dot = s.find('.');
    const std::string_view octet = s.substr(0, dot);
    if (!all_digits(octet) || octet.size() > 3 || std::stoi(std::string(octet)) > 255) return false;
    if (part < 3) {
      if (dot == std::string_view::npos) return false;
      s.remove_prefix(dot + 1);
    } else if (dot != std::string_view::npos) {
      return false;
    }
  }
  return true;
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

}  // namespace

std::string_view host_name(std::string_view header) {
  std::string_view name = header;
  std::string_view port;
  if (!header.empty() && header.front() == '[') {  // [IPv6]:port
    const std::size_t close = header.find(']');
    if (close == std::string_view::npos) return {};
    name = header.substr(0, close + 1);
    const std::string_view rest = header.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return {};
      port = rest.substr(1);
      if (!all_digits(port)) return {};
    }
    return name;
  }
  const std::size_t colon = header.find(':');
  if (colon != std::string_view::npos) {
    name = header.substr(0, colon);
    port = header.substr(colon + 1);
    if (!all_digits(port) || port.size() > 5) return {};
  }
  for (const char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-';
    if (!ok) return {};
  }
  return name;
}

bool host_allowed(std::string_view header, const HostPolicy& policy) {
  const std::string_view name = host_name(header);
  if (name.empty()) return false;
  if (name == "127.0.0.1" || equal_ignoring_case(name, "localhost") || name == "[::1]") return true;
  if (policy.any_ip_literal && is_ipv4_literal(name)) return true;
  for (const std::string& extra : policy.extra_names) {
    if (equal_ignoring_case(name, extra)) return true;
  }
  return false;
}

bool origin_allowed(std::string_view origin, std::string_view host_header) {
  if (origin.empty()) return true;
  constexpr std::string_view kScheme = "http://";
  return origin.size() == kScheme.size() + host_header.size() &&
         origin.substr(0, kScheme.size()) == kScheme &&
         equal_ignoring_case(origin.substr(kScheme.size()), host_header);
}

}  // namespace swiftlet::ground
