// Readable names for the core's enums in GoogleTest failure messages.
#pragma once

#include <ostream>

#include "swiftlet/flight/flight_state.h"

namespace swiftlet {

inline void PrintTo(FlightState v, std::ostream* os) { *os << to_string(v); }
inline void PrintTo(ArmRefusal v, std::ostream* os) { *os << to_string(v); }
inline void PrintTo(FailsafePhase v, std::ostream* os) { *os << to_string(v); }
inline void PrintTo(DisarmReason v, std::ostream* os) { *os << to_string(v); }

}  // namespace swiftlet
