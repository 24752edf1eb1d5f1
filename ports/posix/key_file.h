// The link key on the host: 32 random bytes as 64 hex characters in a file readable only by its
// owner (0600), created on first use. Pairing copies the same key to the drone (docs/protocol.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace swiftlet::ports {

using LinkKey = std::array<std::uint8_t, 32>;

// $SWIFTLET_KEY if set, else $XDG_CONFIG_HOME/swiftlet/link.key, else ~/.config/swiftlet/link.key.
std::string default_key_path();

// Reads the key, or creates it (from /dev/urandom, mode 0600, parent directories 0700) when the
// file does not exist and `create` is true. Refuses a key file that group or others can read, a
// malformed one, or one it cannot read. An empty `path` means default_key_path(). Returns false
// with `error` set.
bool load_key(const std::string& path, bool create, LinkKey& key, std::string& error);

// Where a host sender's signing counters start: microseconds since 1970 x 1024, so that any
// later process with the same key continues above this one (room for 1024 packets per us).
std::uint64_t host_counter_start();

// A random non-zero 32-bit value from the OS (std::random_device): a simulated drone's boot
// session (the S3 draws it with esp_random()), a ground program's sender id.
std::uint32_t random_link_id();

}  // namespace swiftlet::ports
