# Fuzz targets, built with clang's libFuzzer (the host build may use GCC), and a short, bounded
# fuzz run in CTest.
find_program(SWIFTLET_CLANGXX clang++)
if(NOT SWIFTLET_CLANGXX)
  message(WARNING "clang++ not found: link decoder fuzzing skipped (scripts/install-deps.sh installs it)")
  return()
endif()

set(_srcs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_link_decoders.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/protocol.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/authenticator.cpp)
set(_out ${CMAKE_BINARY_DIR}/bin/fuzz_link_decoders)
add_custom_command(OUTPUT ${_out}
  COMMAND ${SWIFTLET_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=all -I${CMAKE_SOURCE_DIR}/core/include ${_srcs} -o ${_out}
  DEPENDS ${_srcs}
  COMMENT "libFuzzer target for the link decoders"
  VERBATIM)
add_custom_target(fuzz_targets ALL DEPENDS ${_out})

if(SWIFTLET_BUILD_TESTS)
  # 10 s of coverage-guided fuzzing from a fixed seed; any crash, leak or UB fails the test.
  add_test(NAME fuzz.link_decoders
           COMMAND ${_out} -seed=1 -max_total_time=10 -max_len=1300 -print_final_stats=1)
endif()
