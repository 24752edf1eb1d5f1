// Test doubles for the link: a keyed toy MAC and an in-memory UDP.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "swiftlet/hal/udp.h"
#include "swiftlet/link/authenticator.h"

namespace swiftlet::testing {

// Deterministic keyed MAC for framing tests (the real HMAC is tested in ports/tests).
struct ToyMac final : link::MessageAuthenticator {
  std::uint8_t key;
  explicit ToyMac(std::uint8_t k) : key(k) {}
  void tag(const std::uint8_t* data, std::size_t size, std::uint8_t out[link::kTagSize]) const override {
    for (std::size_t i = 0; i < link::kTagSize; ++i) out[i] = static_cast<std::uint8_t>(key + i);
    for (std::size_t i = 0; i < size; ++i) {
      out[i % link::kTagSize] = static_cast<std::uint8_t>(out[i % link::kTagSize] * 31u + data[i]);
    }
  }
};

struct Datagram {
  hal::Endpoint peer;
  std::vector<std::uint8_t> bytes;
};

// Inbound datagrams are queued by the test; outbound ones are recorded.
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

}  // namespace swiftlet::testing
