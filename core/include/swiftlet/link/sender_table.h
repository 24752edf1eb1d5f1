// SenderTable: the anti-replay state of every sender a receiver has heard, one ReplayWindow per
// sender id (the id is inside the signed header, never a UDP address, which anyone can forge),
// as MAVLink 2 signing keeps one timestamp per (link id, system, component) stream.
//
// Bounded: kCapacity senders; a new one evicts the least recently heard (counted). An evicted or
// new sender's first counter must be no older than kFreshnessSpan behind the newest counter seen
// from anyone (MAVLink's one-minute rule), so a recorded datagram cannot come back as "new".
// check() changes nothing; only accept() -- called for a datagram that is valid in every
// respect -- moves a window.
#pragma once

#include <array>
#include <cstdint>

#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/framing.h"

namespace swiftlet::link {

class SenderTable {
 public:
  static constexpr int kCapacity = 8;
  // One minute of host counters (microseconds since 1970 x 1024, ports::host_counter_start).
  static constexpr std::uint64_t kFreshnessSpan = 60ull * 1'000'000ull * 1024ull;

  // The sender's slot, -1 when unknown.
  int find(std::uint32_t sender) const;
  // kOk, kReplayed or kStale for a signed datagram's counter.
  LinkError check(std::uint32_t sender, std::uint64_t counter) const;

  struct Accepted {
    int slot = -1;
    bool is_new = false;  // the sender was not in the table (the slot's previous owner is gone)
  };
  // Records a datagram that passed check() and every other test. counter 0: an unsigned
  // datagram (signing off): the sender gets a slot, no window moves.
  Accepted accept(std::uint32_t sender, std::uint64_t counter);

  bool used(int slot) const { return entries_[slot].used; }
  std::uint32_t sender(int slot) const { return entries_[slot].sender; }
  std::uint32_t evictions() const { return evictions_; }
  std::uint64_t newest() const { return newest_; }

 private:
  struct Entry {
    bool used = false;
    std::uint32_t sender = 0;
    ReplayWindow window;
    std::uint64_t last_use = 0;  // accept() order, for least-recently-heard eviction
  };
  Entry entries_[kCapacity] = {};  // indexed by slot (an int: -1 means none)
  std::uint64_t newest_ = 0;       // highest counter accepted from any sender
  std::uint64_t uses_ = 0;
  std::uint32_t evictions_ = 0;
};

}  // namespace swiftlet::link
