// Parameter names on MAVLink, whose param_id holds at most 16 characters (PARAM_VALUE).
//
// The mapping (docs/mavlink.md, "Parameter names"): a name of 16 characters or fewer is sent as
// it is. A longer one loses the vowels of its last word after the word's first letter, then of
// the word before, and so on (never of the group before the first '.'), until it fits:
// "ctl.angle_rate_limit" -> "ctl.angle_rt_lmt". It depends on the name alone, so it is stable
// across boots and builds; it is reversed by looking the short name up in the drone's own
// table (the hub has it), and a test over the whole table checks that no two names meet.
#pragma once

#include <string>

namespace swiftlet::mavlink {

inline constexpr std::size_t kParamIdLength = 16;

// The MAVLink name of a Swiftlet parameter; empty if the rule cannot make it fit (the table's
// test keeps that from happening).
std::string to_mavlink_name(const std::string& name);

}  // namespace swiftlet::mavlink
