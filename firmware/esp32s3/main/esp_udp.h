// hal::Udp on lwIP's BSD sockets, non-blocking. Datagrams are taken into a 1500-byte scratch
// buffer first, so one larger than the caller's capacity is reported as such (capacity + 1),
// as the HAL asks: lwIP would otherwise truncate it silently.
#pragma once

#include "swiftlet/hal/udp.h"

namespace swiftlet::firmware {

class EspUdp final : public hal::Udp {
 public:
  bool open(std::uint16_t port);  // on every interface
  bool send(const hal::Endpoint& to, const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, hal::Endpoint& from) override;

 private:
  int fd_ = -1;
  std::uint8_t scratch_[1500];
};

}  // namespace swiftlet::firmware
