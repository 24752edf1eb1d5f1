// libFuzzer target for the link key file loader: the input becomes the file's contents (mode
// 0600, as `swiftlet pair` writes it) and load_key must either return the key or say what is
// wrong, never read past the file or accept a key that is not 64 hex digits.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.h"
#include "key_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swiftlet::fuzz::input_as_file(data, size);
  if (path.empty()) return 0;
  swiftlet::ports::LinkKey key{};
  std::string error;
  const bool ok = swiftlet::ports::load_key(path, false, key, error);
  if (ok == !error.empty()) __builtin_trap();  // exactly one of a key and a reason
  return 0;
}
