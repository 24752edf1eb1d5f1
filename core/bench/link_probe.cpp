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
#include "swiftlet/link/messages.h"
#include "swiftlet/link/sender_table.h"

namespace swiftlet::bench {

constexpr std::uint32_t kSession = 0x5E55A001u;

// What DroneLink does per datagram before the payload: admit, and record a valid counter.
__attribute__((noinline)) link::LinkError measure_admit(const std::uint8_t* packet,
                                                        std::size_t size,
                                                        const link::MessageAuthenticator& mac,
                                                        link::SenderTable& senders) {
  link::Header h;
  link::AdmissionPolicy policy;
  policy.session = kSession;
  const link::LinkError e = link::admit(packet, size, mac, senders, policy, h);
  if (e == link::LinkError::kOk) senders.accept(h.sender, h.counter);
  return e;
}

}  // namespace swiftlet::bench

int main(int argc, char** argv) {
  using namespace swiftlet;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: link_probe accept|bad-tag|replayed|garbage|reflected|old-session [N]\n");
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
  link::SenderTable senders;
  std::vector<std::uint8_t> packet(link::kMaxPacket);
  long refused = 0;
  auto is = [mode](const char* m) { return std::strcmp(mode, m) == 0; };
  for (long i = 0; i < n; ++i) {
    link::Header h;
    h.type = link::MessageType::kCommand;
    h.flags =
        static_cast<std::uint8_t>(link::kFlagSigned | (is("reflected") ? link::kFlagFromDrone : 0));
    h.sequence = static_cast<std::uint32_t>(i);
    h.sender = 0x6A0D0001u;
    h.session = is("old-session") ? bench::kSession + 1 : bench::kSession;
    const std::uint64_t counter = is("replayed") ? 1 : static_cast<std::uint64_t>(i) + 2;
    const std::size_t framed = link::frame(h, payload, payload_size, packet.data(), packet.size());
    std::size_t size = link::sign(packet.data(), framed, counter, mac);
    if (is("bad-tag")) packet[size - 1] ^= 0x5a;
    if (is("garbage")) packet[0] ^= 0xff;
    if (i == 0 && is("replayed")) senders.accept(h.sender, 1);
    refused +=
        bench::measure_admit(packet.data(), size, mac, senders) != link::LinkError::kOk ? 1 : 0;
  }
  std::printf("%s: %ld of %ld refused\n", mode, refused, n);
  return 0;
}
