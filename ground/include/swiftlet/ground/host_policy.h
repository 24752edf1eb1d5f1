// Which Host and Origin headers the ground station answers. DNS rebinding: a web page served
// from a name the attacker controls can re-point that name at 127.0.0.1, and the browser then
// sends Host = Origin = that name to the ground station on localhost, where no token is needed.
// So the server answers only requests whose Host names it by an address — the loopback names,
// an IP literal when it serves beyond localhost, or a name the user allowed — and a WebSocket
// only from the origin of such a Host (docs/ground-station.md, "Who may connect").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace swiftlet::ground {

struct HostPolicy {
  bool any_ip_literal = false;           // serving beyond localhost: the machine's own addresses
  std::vector<std::string> extra_names;  // e.g. "groundstation.local" (--allow-host)
};

// The host part of a Host header: "127.0.0.1:8080" -> "127.0.0.1", "[::1]:80" -> "[::1]";
// empty when it is malformed (empty, bad port, stray characters).
std::string_view host_name(std::string_view host_header);

// True when the Host header names this server: 127.0.0.1, localhost, [::1], or with the policy's
// leave an IPv4 literal or one of its extra names (case-insensitive). Any port.
bool host_allowed(std::string_view host_header, const HostPolicy& policy);

// True when a WebSocket upgrade's Origin may talk to the server: absent (not a browser: scripts
// and tests, held off by the token when one is set), or exactly "http://" + the request's Host.
bool origin_allowed(std::string_view origin, std::string_view host_header);

}  // namespace swiftlet::ground
