# The simulator's vehicle file loader under libFuzzer (cmake/SwiftletFuzz.cmake).
swiftlet_fuzz_target(fuzz_vehicle_json
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_vehicle_json.cpp ${CMAKE_SOURCE_DIR}/sim/src/vehicle.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/core/fuzz ${CMAKE_SOURCE_DIR}/sim/include
  DEFINES SWIFTLET_VEHICLE_DIR="${CMAKE_SOURCE_DIR}/sim/vehicles"
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/vehicle_json
  MAX_LEN 4096)
