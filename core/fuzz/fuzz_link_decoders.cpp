// libFuzzer target for every link decoder: the input is either a whole datagram (parsed,
// verified and decoded as its header says) or, with the first byte's top bit set, a raw payload
// for the decoder the low bits select -- so decoders are fuzzed even behind a broken header.
#include <cstddef>
#include <cstdint>

#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/messages.h"
#include "swiftlet/link/sender_table.h"

namespace {
using namespace swiftlet::link;

struct FixedMac final : MessageAuthenticator {
  void tag(const std::uint8_t* data, std::size_t size, std::uint8_t out[kTagSize]) const override {
    std::uint8_t acc = 0x5a;
    for (std::size_t i = 0; i < size; ++i) acc = static_cast<std::uint8_t>(acc * 33u ^ data[i]);
    for (std::size_t i = 0; i < kTagSize; ++i) out[i] = static_cast<std::uint8_t>(acc + i);
  }
};

void decode_as(MessageType type, const std::uint8_t* p, std::size_t n) {
  switch (type) {
    case MessageType::kCommand: {
      CommandMessage m;
      decode(p, n, m);
      break;
    }
    case MessageType::kTelemetry: {
      TelemetryMessage m;
      decode(p, n, m);
      break;
    }
    case MessageType::kParamGet: {
      ParamGetMessage m;
      decode(p, n, m);
      break;
    }
    case MessageType::kParamSet: {
      ParamSetMessage m;
      decode(p, n, m);
      break;
    }
    case MessageType::kParamValue: {
      ParamValueMessage m;
      decode(p, n, m);
      break;
    }
    case MessageType::kHeartbeat: {
      HeartbeatMessage m;
      decode(p, n, m);
      break;
    }
    case MessageType::kStatusText: {
      StatusTextMessage m;
      decode(p, n, m);
      break;
    }
    default:
      break;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 0 && (data[0] & 0x80) != 0) {
    decode_as(static_cast<MessageType>(data[0] & 0x0f), data + 1, size - 1);
    return 0;
  }
  Header h;
  if (parse_header(data, size, h) != LinkError::kOk) return 0;
  static SenderTable senders;  // both directions' admission, and the table's bookkeeping
  static const FixedMac mac;
  for (const bool from_drone : {false, true}) {
    AdmissionPolicy policy;
    policy.from_drone = from_drone;
    policy.session = from_drone ? 0 : 7;
    Header admitted;
    if (admit(data, size, mac, senders, policy, admitted) == LinkError::kOk) {
      senders.accept(admitted.sender, admitted.counter);
    }
  }
  decode_as(h.type, data + kHeaderSize, h.payload_length);
  return 0;
}
