#include "esp_udp.h"

#include <cstring>

#include "lwip/sockets.h"

namespace swiftlet::firmware {

bool EspUdp::open(std::uint16_t port) {
  fd_ = socket(AF_INET, SOCK_DGRAM, IPPROTO_UDP);
  if (fd_ < 0) return false;
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(port);
  at.sin_addr.s_addr = htonl(INADDR_ANY);
  if (bind(fd_, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) return false;
  const int flags = fcntl(fd_, F_GETFL, 0);
  return fcntl(fd_, F_SETFL, flags | O_NONBLOCK) == 0;
}

bool EspUdp::send(const hal::Endpoint& to, const std::uint8_t* data, std::size_t size) {
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(to.port);
  at.sin_addr.s_addr = htonl(to.ipv4);
  return sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&at), sizeof at) ==
         static_cast<int>(size);
}

std::size_t EspUdp::receive(std::uint8_t* buffer, std::size_t capacity, hal::Endpoint& from) {
  sockaddr_in at{};
  socklen_t len = sizeof at;
  const int n = recvfrom(fd_, scratch_, sizeof scratch_, MSG_DONTWAIT,
                         reinterpret_cast<sockaddr*>(&at), &len);
  if (n < 0) return hal::kNoDatagram;  // nothing pending (EAGAIN); 0 is an empty datagram
  from.ipv4 = ntohl(at.sin_addr.s_addr);
  from.port = ntohs(at.sin_port);
  if (static_cast<std::size_t>(n) > capacity) return capacity + 1;
  std::memcpy(buffer, scratch_, static_cast<std::size_t>(n));
  return static_cast<std::size_t>(n);
}

}  // namespace swiftlet::firmware
