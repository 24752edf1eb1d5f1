#include "swiftlet/link/pairing.h"

namespace swiftlet::link {

namespace {
constexpr char kHex[] = "0123456789abcdef";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool equals(const char* a, std::size_t n, const char* word) {
  std::size_t i = 0;
  for (; i < n && word[i] != '\0'; ++i) {
    if (a[i] != word[i]) return false;
  }
  return i == n && word[i] == '\0';
}
}  // namespace

bool parse_key_hex(const char* text, std::size_t length, PairingKey& key) {
  if (length != 2 * key.size()) return false;
  PairingKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    const int hi = hex_value(text[2 * i]), lo = hex_value(text[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    k[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  key = k;
  return true;
}

void key_to_hex(const PairingKey& key, char out[65]) {
  for (std::size_t i = 0; i < key.size(); ++i) {
    out[2 * i] = kHex[key[i] >> 4];
    out[2 * i + 1] = kHex[key[i] & 0xF];
  }
  out[64] = '\0';
}

ConsoleLine parse_console_line(const char* line, std::size_t length) {
  ConsoleLine out;
  std::size_t begin = 0, end = length;
  while (begin < end && is_space(line[begin])) ++begin;
  while (end > begin && is_space(line[end - 1])) --end;
  if (begin == end) return out;
  std::size_t word_end = begin;
  while (word_end < end && !is_space(line[word_end])) ++word_end;
  const char* word = line + begin;
  const std::size_t word_length = word_end - begin;
  std::size_t arg = word_end;
  while (arg < end && is_space(line[arg])) ++arg;
  if (equals(word, word_length, "status") && arg == end)
    out.command = ConsoleCommand::kStatus;
  else if (equals(word, word_length, "reboot") && arg == end)
    out.command = ConsoleCommand::kReboot;
  else if (equals(word, word_length, "key")) {
    out.command = parse_key_hex(line + arg, end - arg, out.key) ? ConsoleCommand::kKey
                                                                : ConsoleCommand::kMalformed;
  } else {
    out.command = ConsoleCommand::kUnknown;
  }
  return out;
}

void wifi_password(const MessageAuthenticator& mac, char out[17]) {
  static constexpr char kLabel[] = "swiftlet wifi ap";
  std::uint8_t tag[kTagSize];
  mac.tag(reinterpret_cast<const std::uint8_t*>(kLabel), sizeof kLabel - 1, tag);
  for (std::size_t i = 0; i < kTagSize; ++i) {
    out[2 * i] = kHex[tag[i] >> 4];
    out[2 * i + 1] = kHex[tag[i] & 0xF];
  }
  out[16] = '\0';
}

void wifi_ssid(const std::uint8_t mac_address[6], char out[14]) {
  static constexpr char kPrefix[] = "swiftlet-";
  for (std::size_t i = 0; i < 9; ++i) out[i] = kPrefix[i];
  out[9] = kHex[mac_address[4] >> 4];
  out[10] = kHex[mac_address[4] & 0xF];
  out[11] = kHex[mac_address[5] >> 4];
  out[12] = kHex[mac_address[5] & 0xF];
  out[13] = '\0';
}

}  // namespace swiftlet::link
