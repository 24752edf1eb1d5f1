// What the link asks of the drone's parameter service and what it sends back: DroneLink turns
// ParamGet/ParamSet/ParamList datagrams into requests and sends every answer as a ParamValue
// to every ground program. Both queues stay on the comms side (params/parameter_service.h).
#pragma once

#include <cstdint>

#include "swiftlet/exchange/spsc_queue.h"
#include "swiftlet/link/messages.h"

namespace swiftlet::link {

struct ParamRequest {
  enum class Kind : std::uint8_t { kGet, kSet } kind = Kind::kGet;
  std::uint16_t index = 0xFFFF;  // 0xFFFF: by name
  char name[kMaxNameLength + 1] = {};
  float value = 0.0f;
};

using ParamRequestQueue = SpscQueue<ParamRequest, 32>;
using ParamReplyQueue = SpscQueue<ParamValueMessage, 32>;

}  // namespace swiftlet::link
