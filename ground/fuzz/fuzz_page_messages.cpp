// libFuzzer target for a page's WebSocket message as the ground station handles it: parsed
// (page_messages.h), then the reply it would send -- the refusal with its reason, or the echo
// of a parameter name -- serialised with json_text. Any throw is a finding: one message once
// ended the ground station through json::dump() on a reason cut inside a UTF-8 character.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "swiftlet/ground/json_text.h"
#include "swiftlet/ground/page_messages.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swiftlet::ground;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const PageMessageResult r = parse_page_message(text);
  nlohmann::json reply;
  if (!r.ok) {
    reply = {{"t", "error"}, {"why", r.error}};
  } else if (const auto* get = std::get_if<ParamGetRequest>(&r.message)) {
    reply = {{"t", "param"}, {"name", get->name}};
  } else if (const auto* set = std::get_if<ParamSetRequest>(&r.message)) {
    reply = {{"t", "param"}, {"name", set->name}, {"value", set->value}};
  } else {
    reply = {{"t", "ok"}};
  }
  const std::string out = json_text(reply);
  // The same cut on the raw bytes, as a status text from the drone would be.
  const std::string_view cut = utf8_prefix(text, size / 2);
  if (cut.size() > size / 2) __builtin_trap();
  (void)json_text(nlohmann::json{{"text", std::string(cut)}});
  return out.empty() ? 1 : 0;
}
