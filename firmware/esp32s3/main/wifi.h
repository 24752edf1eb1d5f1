// Wi-Fi with esp_netif / esp_wifi on core 0: an access point (WPA2, the per-device name and
// password from pairing.h) by default, or a station on an existing network. Power saving off:
// it adds up to a beacon interval (~100 ms) to every command's latency.
#pragma once

#include "swiftlet/link/authenticator.h"

namespace swiftlet::firmware {

// Starts Wi-Fi and logs the name and password (AP) or the network it joins (station).
bool start_wifi(const link::MessageAuthenticator& mac);

}  // namespace swiftlet::firmware
