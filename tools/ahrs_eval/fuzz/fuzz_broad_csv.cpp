// libFuzzer target for the BROAD CSV reader (`swiftlet ahrs-eval`): the input becomes the file;
// load_broad_csv must return a trial or an error that says where, never both or neither.
#include <cstddef>
#include <cstdint>
#include <string>

#include "broad_trial.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swiftlet::fuzz::input_as_file(data, size);
  if (path.empty()) return 0;
  const swiftlet::ahrs::LoadResult r = swiftlet::ahrs::load_broad_csv(path);
  if (r.ok == !r.error.empty()) __builtin_trap();
  if (r.ok && (r.trial.samples.size() < 2 || !(r.trial.sample_rate_hz > 0.0))) __builtin_trap();
  return 0;
}
