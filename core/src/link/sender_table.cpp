#include "swiftlet/link/sender_table.h"

namespace swiftlet::link {

int SenderTable::find(std::uint32_t sender) const {
  for (int i = 0; i < kCapacity; ++i) {
    if (entries_[i].used && entries_[i].sender == sender) return i;
  }
  return -1;
}

LinkError SenderTable::check(std::uint32_t sender, std::uint64_t counter) const {
  const int slot = find(sender);
  if (slot >= 0) return entries_[slot].window.check(counter);
  if (counter == 0) return LinkError::kReplayed;  // never a valid counter
  if (newest_ > kFreshnessSpan && counter < newest_ - kFreshnessSpan) return LinkError::kStale;
  return LinkError::kOk;
}

SenderTable::Accepted SenderTable::accept(std::uint32_t sender, std::uint64_t counter) {
  Accepted a;
  a.slot = find(sender);
  if (a.slot < 0) {
    a.is_new = true;
    a.slot = 0;
    for (int i = 0; i < kCapacity; ++i) {
      if (!entries_[i].used) {
        a.slot = i;
        break;
      }
      if (entries_[i].last_use < entries_[a.slot].last_use) a.slot = i;
    }
    Entry& e = entries_[a.slot];
    if (e.used) ++evictions_;
    e = Entry{};
    e.used = true;
    e.sender = sender;
  }
  Entry& e = entries_[a.slot];
  e.last_use = ++uses_;
  if (counter != 0) {
    e.window.accept(counter);
    if (counter > newest_) newest_ = counter;
  }
  return a;
}

}  // namespace swiftlet::link
