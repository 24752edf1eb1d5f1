#include "swiftlet/mavlink/codec.h"

namespace swiftlet::mavlink {

namespace {

template <class... M>
std::array<MessageInfo, sizeof...(M)> make_table(MessageList<M...>) {
  return {MessageInfo{M::kId, M::kName, M::kCrcExtra,
                      static_cast<std::uint8_t>(payload_lengths<M>().base),
                      static_cast<std::uint8_t>(payload_lengths<M>().full)}...};
}

const auto& table() {
  static const auto t = make_table(KnownMessages{});
  return t;
}

}  // namespace

const MessageInfo* find_message(std::uint32_t id) {
  for (const MessageInfo& m : table()) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

}  // namespace swiftlet::mavlink
