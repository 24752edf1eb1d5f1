// What the drone keeps across power cycles, in the NVS partition: the link key (from pairing),
// the boot count (the link's signing counters start at boot count << 40, so they never repeat
// with the same key), and the parameter table (saved a few seconds after a change, disarmed).
#pragma once

#include <cstdint>

#include "swiftlet/hal/comms_hal.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet::firmware {

class NvsStore final : public hal::Storage {
 public:
  bool open();  // initialises the NVS partition (erasing it if its layout is from another version)
  bool load_key(link::PairingKey& key);
  bool save_key(const link::PairingKey& key) override;
  std::uint32_t next_boot_count();  // increments and saves
  // Values by name, so a firmware with parameters added or removed keeps the rest.
  int load_parameters(ParameterTable& table);                  // how many were restored
  bool save_parameters(const ParameterTable& table) override;  // the values for the next start

 private:
  std::uint32_t handle_ = 0;
  bool open_ = false;
};

}  // namespace swiftlet::firmware
