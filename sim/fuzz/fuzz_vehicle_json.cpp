// libFuzzer target for the vehicle file loader (sim/vehicles/*.json): the input becomes the
// file and load_vehicle must return a vehicle or throw std::runtime_error with a reason --
// any other exception, crash or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_input_file.h"
#include "swiftlet/sim/vehicle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swiftlet::fuzz::input_as_file(data, size);
  if (path.empty()) return 0;
  try {
    (void)swiftlet::sim::load_vehicle(path);
  } catch (const std::runtime_error&) {
    // refused with a reason: what bad input should get
  }
  return 0;
}
