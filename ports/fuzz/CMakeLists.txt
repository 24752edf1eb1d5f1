# The host port's key file loader under libFuzzer (cmake/SwiftletFuzz.cmake).
swiftlet_fuzz_target(fuzz_key_file
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_key_file.cpp
          ${CMAKE_SOURCE_DIR}/ports/posix/key_file.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/pairing.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/core/fuzz ${CMAKE_SOURCE_DIR}/ports/posix
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/key_file
  MAX_LEN 256)
