// The messages a browser page sends the ground station over its WebSocket (JSON text, one
// object per message; docs/ground-station.md lists them). Parsing never throws: anything
// malformed — not JSON, not an object, an unknown "t", a missing or mistyped field, a name too
// long for the link — comes back as an error with its reason, to be counted and answered.
#pragma once

#include <string>
#include <string_view>
#include <variant>

#include "swiftlet/ground/pilot_gate.h"

namespace swiftlet::ground {

struct PilotMessage {
  PilotInput input;
};
struct KillMessage {};
struct ParamListRequest {};
struct ParamGetRequest {
  std::string name;
};
struct ParamSetRequest {
  std::string name;
  float value = 0.0f;
};
// The page's clock (performance.now(), ms), answered with the station's: the page estimates the
// offset between the two from the round trip, to time the video it draws (web/js/clock.js).
struct ClockRequest {
  double page_ms = 0.0;
};

using PageMessage = std::variant<PilotMessage, KillMessage, ParamListRequest, ParamGetRequest,
                                 ParamSetRequest, ClockRequest>;

struct PageMessageResult {
  bool ok = false;
  PageMessage message;
  std::string error;  // why not, when !ok
};

PageMessageResult parse_page_message(std::string_view text);

}  // namespace swiftlet::ground
