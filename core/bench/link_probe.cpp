// link_probe MODE [N]: N datagrams through the drone's admission path (link::admit with the
// mbedTLS HMAC the host and the S3 both use), for callgrind to count the instructions one
// costs (scripts/count-link-instructions.sh). MODE: accept (a fresh signed command), bad-tag
// (a forged one: full HMAC, then refused), replayed (a counter the window has seen: refused
// before the HMAC), garbage (bad magic: refused by the header parser).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hmac_authenticator.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/protocol.h"

namespace swiftlet::bench {

__attribute__((noinline)) link::LinkError measure_admit(const std::uint8_t* packet, std::size_t size,
                                                        const link::MessageAuthenticator& mac,
                                                        link::ReplayWindow& window) {
  link::Header h;
  return link::admit(packet, size, mac, window, true, h);
}

}  // namespace swiftlet::bench

int main(int argc, char** argv) {
  using namespace swiftlet;
  if (argc < 2) {
    std::fprintf(stderr, "usage: link_probe accept|bad-tag|replayed|garbage [N]\n");
    return 2;
  }
  const char* mode = argv[1];
  const long n = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 10000;
  if (n <= 0) return 2;
  std::array<std::uint8_t, ports::HmacAuthenticator::kKeySize> key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(i * 7 + 1);
  const ports::HmacAuthenticator mac(key);
  link::CommandMessage c;
  c.throttle = 0.4f;
  std::uint8_t payload[64];
  const std::size_t payload_size = link::encode(c, payload, sizeof payload);
  link::ReplayWindow window;
  std::vector<std::uint8_t> packet(link::kMaxPacket);
  long refused = 0;
  for (long i = 0; i < n; ++i) {
    const std::uint64_t counter = std::strcmp(mode, "replayed") == 0 ? 1 : static_cast<std::uint64_t>(i) + 2;
    const std::size_t framed = link::frame(link::MessageType::kCommand, static_cast<std::uint32_t>(i), 0, payload,
                                           payload_size, true, packet.data(), packet.size());
    std::size_t size = link::sign(packet.data(), framed, counter, mac);
    if (std::strcmp(mode, "bad-tag") == 0) packet[size - 1] ^= 0x5a;
    if (std::strcmp(mode, "garbage") == 0) packet[0] ^= 0xff;
    if (i == 0 && std::strcmp(mode, "replayed") == 0) window.accept(1);
    refused += bench::measure_admit(packet.data(), size, mac, window) != link::LinkError::kOk ? 1 : 0;
  }
  std::printf("%s: %ld of %ld refused\n", mode, refused, n);
  return 0;
}
