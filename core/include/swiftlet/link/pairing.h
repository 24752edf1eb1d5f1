// Pairing a drone with a ground station, portable parts: the serial console's "key" line that
// stores the host's link key on the drone (`swiftlet pair` or by hand over `idf.py monitor`),
// and the drone's Wi-Fi access point name and WPA2 password, both derived so that the ground
// station, which holds the same key, can print them too (`swiftlet link wifi`).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "swiftlet/link/authenticator.h"

namespace swiftlet::link {

using PairingKey = std::array<std::uint8_t, 32>;

enum class ConsoleCommand : std::uint8_t { kNone, kKey, kStatus, kReboot, kUnknown, kMalformed };

struct ConsoleLine {
  ConsoleCommand command = ConsoleCommand::kNone;
  PairingKey key{};  // for kKey
};

// 64 hex digits (either case) to the key; false, key untouched, for any other length or digit.
// The key file on the host and the drone's console line both use it.
bool parse_key_hex(const char* text, std::size_t length, PairingKey& key);
// The key as 64 lowercase hex digits and a NUL.
void key_to_hex(const PairingKey& key, char out[65]);

// "key <64 hex digits>", "status", "reboot"; surrounding spaces and a trailing \r are ignored.
// A key line with anything but exactly 64 hex digits is kMalformed (nothing stored).
ConsoleLine parse_console_line(const char* line, std::size_t length);

// 16 characters from the HMAC of "swiftlet wifi ap" (8 bytes, 64 bits of the key's secrecy), as
// lowercase hex, NUL-terminated: long enough for WPA2, typed once on a phone.
void wifi_password(const MessageAuthenticator& mac, char out[17]);
// "swiftlet-" and the last two bytes of the access point's MAC address in hex.
void wifi_ssid(const std::uint8_t mac_address[6], char out[14]);

}  // namespace swiftlet::link
