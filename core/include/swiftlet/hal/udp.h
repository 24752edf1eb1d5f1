// The network part of the HAL: non-blocking UDP datagrams. POSIX sockets on the host
// (ports/posix), lwIP sockets on the ESP32-S3.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::hal {

struct Endpoint {
  std::uint32_t ipv4 = 0;  // host byte order
  std::uint16_t port = 0;
  bool valid() const { return port != 0; }
  bool operator==(const Endpoint&) const = default;
};

// What receive() returns when no datagram is waiting. (0 is an empty datagram: it was taken, and
// the caller counts it as malformed like any other that is too short.)
inline constexpr std::size_t kNoDatagram = static_cast<std::size_t>(-1);

class Udp {
 public:
  // Sends one datagram; false if it could not be queued (the caller counts it, never waits).
  virtual bool send(const Endpoint& to, const std::uint8_t* data, std::size_t size) = 0;
  // Takes one pending datagram into `buffer`; returns its size (0 for an empty one), kNoDatagram
  // when none is waiting. Datagrams larger than `capacity` are reported as capacity + 1
  // (truncated: reject them).
  virtual std::size_t receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) = 0;

 protected:
  ~Udp() = default;
};

}  // namespace swiftlet::hal
