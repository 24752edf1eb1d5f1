// JSON text for the pages and the CLI. Its strings may come from a page or from the drone
// (status texts, parameter names) and need not be valid UTF-8. nlohmann's dump() throws on
// invalid UTF-8 by default; json_text replaces each bad byte with U+FFFD, so no input can make
// serialising throw. Every JSON the ground side writes goes through it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace swiftlet::ground {

inline std::string json_text(const nlohmann::json& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The longest prefix of `s` of at most `max` bytes that does not end inside a UTF-8 sequence:
// a cut that would split a character backs off to the character's lead byte.
inline std::string_view utf8_prefix(std::string_view s, std::size_t max) {
  if (s.size() <= max) return s;
  std::size_t end = max;
  // Continuation bytes are 10xxxxxx; at most 3 of them follow a lead byte.
  for (int back = 0; back < 4 && end > 0 && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80;
       ++back)
    --end;
  return s.substr(0, end);
}

}  // namespace swiftlet::ground
