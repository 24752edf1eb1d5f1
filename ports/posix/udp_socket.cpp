#include "udp_socket.h"

#include <cerrno>
#include <cstring>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace swiftlet::ports {

namespace {
sockaddr_in to_sockaddr(const hal::Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  a.sin_addr.s_addr = htonl(e.ipv4);
  return a;
}
}  // namespace

bool parse_endpoint(const std::string& text, std::uint16_t default_port, hal::Endpoint& out) {
  const std::size_t colon = text.find(':');
  const std::string host = text.substr(0, colon);
  in_addr addr{};
  if (inet_pton(AF_INET, host.c_str(), &addr) != 1) return false;
  unsigned long port = default_port;
  if (colon != std::string::npos) {
    const std::string p = text.substr(colon + 1);
    char* end = nullptr;
    port = std::strtoul(p.c_str(), &end, 10);
    if (p.empty() || *end != '\0' || port == 0 || port > 65535) return false;
  }
  out.ipv4 = ntohl(addr.s_addr);
  out.port = static_cast<std::uint16_t>(port);
  return true;
}

std::string to_string(const hal::Endpoint& e) {
  in_addr a{};
  a.s_addr = htonl(e.ipv4);
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a, buf, sizeof buf);
  return std::string(buf) + ":" + std::to_string(e.port);
}

PosixUdp::~PosixUdp() {
  if (fd_ >= 0) close(fd_);
}

bool PosixUdp::open(const hal::Endpoint& local) {
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error_ = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  // A deeper receive queue (256 KiB) rides out bursts while the comms thread is busy.
  const int rcvbuf = 256 * 1024;
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  const sockaddr_in a = to_sockaddr(local);
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    error_ = "bind " + to_string(local) + ": " + std::strerror(errno);
    close(fd_);
    fd_ = -1;
    return false;
  }
  return true;
}

hal::Endpoint PosixUdp::local() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (fd_ < 0 || getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return {};
  return {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
}

bool PosixUdp::send(const hal::Endpoint& to, const std::uint8_t* data, std::size_t size) {
  if (fd_ < 0) return false;
  const sockaddr_in a = to_sockaddr(to);
  const ssize_t n =
      sendto(fd_, data, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  return n == static_cast<ssize_t>(size);
}

std::size_t PosixUdp::receive(std::uint8_t* buffer, std::size_t capacity, hal::Endpoint& from) {
  if (fd_ < 0) return hal::kNoDatagram;
  sockaddr_in a{};
  socklen_t len = sizeof a;
  // MSG_TRUNC: the return value is the datagram's real length even when it did not fit.
  const ssize_t n = recvfrom(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC,
                             reinterpret_cast<sockaddr*>(&a), &len);
  if (n < 0) return hal::kNoDatagram;  // nothing pending (EAGAIN)
  from = {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
  const auto size = static_cast<std::size_t>(n);
  return size > capacity ? capacity + 1 : size;
}

bool PosixUdp::wait_readable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

}  // namespace swiftlet::ports
