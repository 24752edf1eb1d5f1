# The BROAD CSV reader under libFuzzer (cmake/SwiftletFuzz.cmake).
swiftlet_fuzz_target(fuzz_broad_csv
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_broad_csv.cpp ${CMAKE_SOURCE_DIR}/tools/ahrs_eval/broad_trial.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/core/fuzz ${CMAKE_SOURCE_DIR}/tools/ahrs_eval
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/broad_csv
  MAX_LEN 4096)
