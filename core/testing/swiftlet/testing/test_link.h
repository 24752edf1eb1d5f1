// Test doubles for the link: a keyed toy MAC and an in-memory UDP.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "swiftlet/hal/udp.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/messages.h"

namespace swiftlet::testing {

// Deterministic keyed MAC for framing tests (the real HMAC is tested in ports/tests).
struct ToyMac final : link::MessageAuthenticator {
  std::uint8_t key;
  explicit ToyMac(std::uint8_t k) : key(k) {}
  void tag(const std::uint8_t* data, std::size_t size,
           std::uint8_t out[link::kTagSize]) const override {
    for (std::size_t i = 0; i < link::kTagSize; ++i) out[i] = static_cast<std::uint8_t>(key + i);
    for (std::size_t i = 0; i < size; ++i) {
      out[i % link::kTagSize] = static_cast<std::uint8_t>(out[i % link::kTagSize] * 31u + data[i]);
    }
  }
};

// A ground program's datagram header (type, sender id, the drone session it is for).
inline link::Header ground_header(link::MessageType type, std::uint32_t sender,
                                  std::uint32_t session, bool signed_packet = true) {
  link::Header h;
  h.type = type;
  h.flags = signed_packet ? link::kFlagSigned : 0;
  h.sender = sender;
  h.session = session;
  return h;
}

// One datagram framed under `h`, signed with `counter` when h says signed.
inline std::vector<std::uint8_t> datagram(const link::Header& h, const std::uint8_t* payload,
                                          std::size_t n, std::uint64_t counter,
                                          const link::MessageAuthenticator& mac) {
  std::vector<std::uint8_t> p(link::kMaxPacket);
  const std::size_t size = link::frame(h, payload, n, p.data(), p.size());
  p.resize(size == 0 ? 0 : (h.is_signed() ? link::sign(p.data(), size, counter, mac) : size));
  return p;
}

struct Datagram {
  hal::Endpoint peer;
  std::vector<std::uint8_t> bytes;
};

// The decoded payload of a datagram a test captured (default-constructed if it does not parse).
template <typename M>
M sent_payload(const Datagram& d) {
  link::Header h;
  M m{};
  if (link::parse_header(d.bytes.data(), d.bytes.size(), h) == link::LinkError::kOk) {
    link::decode(d.bytes.data() + link::kHeaderSize, h.payload_length, m);
  }
  return m;
}

// Inbound datagrams are queued by the test; outbound ones are recorded.
// The payloads of every captured datagram of message type `type`, decoded, in order.
template <typename M>
std::vector<M> sent_of(const std::vector<Datagram>& sent, link::MessageType type) {
  std::vector<M> out;
  for (const Datagram& d : sent) {
    link::Header h;
    if (link::parse_header(d.bytes.data(), d.bytes.size(), h) == link::LinkError::kOk &&
        h.type == type) {
      out.push_back(sent_payload<M>(d));
    }
  }
  return out;
}

struct FakeUdp final : hal::Udp {
  std::deque<Datagram> inbox;
  std::vector<Datagram> sent;
  bool fail_sends = false;

  bool send(const hal::Endpoint& to, const std::uint8_t* data, std::size_t size) override {
    if (fail_sends) return false;
    sent.push_back({to, std::vector<std::uint8_t>(data, data + size)});
    return true;
  }
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, hal::Endpoint& from) override {
    if (inbox.empty()) return hal::kNoDatagram;
    Datagram d = inbox.front();
    inbox.pop_front();
    from = d.peer;
    if (d.bytes.size() > capacity) return capacity + 1;
    std::copy(d.bytes.begin(), d.bytes.end(), buffer);
    return d.bytes.size();
  }
};

// A message sealed as `sealer` would send it, queued in `udp` as if it came from `from`.
template <typename M>
void deliver(FakeUdp& udp, link::PacketSealer& sealer, const hal::Endpoint& from,
             link::MessageType type, const M& m, std::uint32_t timestamp_us) {
  std::uint8_t payload[link::kMaxPacket], packet[link::kMaxPacket];
  const std::size_t n = link::encode(m, payload, sizeof payload);
  const std::size_t size = sealer.seal(type, payload, n, timestamp_us, packet, sizeof packet);
  udp.inbox.push_back({from, std::vector<std::uint8_t>(packet, packet + size)});
}

}  // namespace swiftlet::testing
