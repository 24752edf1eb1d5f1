#include "swiftlet/ground/page_messages.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "swiftlet/ground/json_text.h"

namespace swiftlet::ground {

namespace {

using nlohmann::json;

PageMessageResult refuse(std::string why) { return {false, {}, std::move(why)}; }

// Number fields: present, a number and finite (as a float, for those read into one); the gate
// checks the ranges.
bool read_number(const json& o, const char* key, double& out, std::string& error,
                 double limit = 1.7e308) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number()) {
    error = std::string("'") + key + "' must be a number";
    return false;
  }
  const double v = it->get<double>();
  if (!std::isfinite(v) || std::fabs(v) > limit) {
    error = std::string("'") + key + "' is not finite";
    return false;
  }
  out = v;
  return true;
}

bool read_number(const json& o, const char* key, float& out, std::string& error) {
  double v = 0.0;
  if (!read_number(o, key, v, error, 3.4e38)) return false;
  out = static_cast<float>(v);
  return true;
}

bool read_bool(const json& o, const char* key, bool& out, std::string& error) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_boolean()) {
    error = std::string("'") + key + "' must be true or false";
    return false;
  }
  out = it->get<bool>();
  return true;
}

bool read_name(const json& o, std::string& out, std::string& error) {
  const auto it = o.find("name");
  if (it == o.end() || !it->is_string()) {
    error = "'name' must be a string";
    return false;
  }
  out = it->get<std::string>();
  if (out.empty() || out.size() > link::kMaxNameLength) {
    error = "'name' must be 1 to " + std::to_string(link::kMaxNameLength) + " characters";
    return false;
  }
  return true;
}

PageMessageResult parse_pilot(const json& o) {
  PilotMessage m;
  std::string e;
  PilotInput& in = m.input;
  if (!read_number(o, "throttle", in.throttle, e) || !read_number(o, "roll", in.roll, e) ||
      !read_number(o, "pitch", in.pitch, e) || !read_number(o, "yaw", in.yaw, e) ||
      !read_bool(o, "arm", in.arm, e) || !read_bool(o, "deadman", in.deadman, e)) {
    return refuse(e);
  }
  const auto mode = o.find("mode");
  if (mode != o.end()) {
    if (*mode == "angle")
      in.mode = FlightMode::kAngle;
    else if (*mode == "rate")
      in.mode = FlightMode::kRate;
    else
      return refuse("'mode' must be \"angle\" or \"rate\"");
  }
  return {true, m, {}};
}

}  // namespace

PageMessageResult parse_page_message(std::string_view text) {
  const json o = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (o.is_discarded()) return refuse("not JSON");
  if (!o.is_object()) return refuse("not a JSON object");
  const auto t = o.find("t");
  if (t == o.end() || !t->is_string()) return refuse("no message type 't'");
  const std::string& type = t->get_ref<const std::string&>();
  std::string e;
  if (type == "pilot") return parse_pilot(o);
  if (type == "kill") return {true, KillMessage{}, {}};
  if (type == "param_list") return {true, ParamListRequest{}, {}};
  if (type == "clock") {
    ClockRequest r;
    if (!read_number(o, "page_ms", r.page_ms, e)) return refuse(e);
    return {true, r, {}};
  }
  if (type == "param_get") {
    ParamGetRequest r;
    if (!read_name(o, r.name, e)) return refuse(e);
    return {true, r, {}};
  }
  if (type == "param_set") {
    ParamSetRequest r;
    if (!read_name(o, r.name, e) || !read_number(o, "value", r.value, e)) return refuse(e);
    return {true, r, {}};
  }
  // Quoted back in the refusal, cut short, and never inside a UTF-8 character.
  return refuse("unknown message type '" + std::string(utf8_prefix(type, 32)) + "'");
}

}  // namespace swiftlet::ground
