// PosixUdp: the HAL's UDP with POSIX sockets (the host; the ESP32-S3 uses lwIP's BSD sockets the
// same way). Non-blocking; oversized datagrams are detected with MSG_TRUNC and reported as such.
#pragma once

#include <string>

#include "swiftlet/hal/udp.h"

namespace swiftlet::ports {

// "a.b.c.d:port" or "a.b.c.d" (with default_port) to an endpoint; false on a malformed string.
bool parse_endpoint(const std::string& text, std::uint16_t default_port, hal::Endpoint& out);
std::string to_string(const hal::Endpoint& e);

class PosixUdp final : public hal::Udp {
 public:
  PosixUdp() = default;
  ~PosixUdp();
  PosixUdp(const PosixUdp&) = delete;
  PosixUdp& operator=(const PosixUdp&) = delete;

  // Binds to `local` (port 0: any free port). Returns false and sets error() on failure.
  bool open(const hal::Endpoint& local);
  const std::string& error() const { return error_; }
  hal::Endpoint local() const;
  int fd() const { return fd_; }

  bool send(const hal::Endpoint& to, const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, hal::Endpoint& from) override;
  // Waits up to timeout_ms for a datagram (for client loops; the drone never waits).
  bool wait_readable(int timeout_ms) const;

 private:
  int fd_ = -1;
  std::string error_;
};

}  // namespace swiftlet::ports
