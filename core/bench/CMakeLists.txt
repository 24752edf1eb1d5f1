find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE swiftlet_core swiftlet_core_testing benchmark::benchmark_main)
swiftlet_warnings(core_bench)

# Fixed workloads for instruction counting under callgrind (scripts/count-instructions.sh).
add_executable(core_step_probe step_probe.cpp)
target_link_libraries(core_step_probe PRIVATE swiftlet_core swiftlet_core_testing)
swiftlet_warnings(core_step_probe)

# The same probe linked static and not position-independent, so that the addresses callgrind
# reports are objdump's, libm included: scripts/check-step-divides.sh counts the divides and
# square roots the control step executes. Sanitizer runtimes cannot be linked statically.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_executable(core_step_probe_static step_probe.cpp)
  target_link_libraries(core_step_probe_static PRIVATE swiftlet_core swiftlet_core_testing)
  target_compile_options(core_step_probe_static PRIVATE -fno-pie)
  target_link_options(core_step_probe_static PRIVATE -static -no-pie)
  swiftlet_warnings(core_step_probe_static)
endif()

# The drone's datagram admission (header, replay window, HMAC) for callgrind: what a flood of
# forged datagrams costs per datagram (scripts/count-link-instructions.sh).
add_executable(link_probe link_probe.cpp)
target_link_libraries(link_probe PRIVATE swiftlet_core swiftlet_ports_mbedtls)
swiftlet_warnings(link_probe)

# In `make test`: the control step, the estimators, the PID and the mixer execute no float
# divide or square root (callgrind; docs/core.md).
if(TARGET core_step_probe_static AND SWIFTLET_BUILD_TESTS)
  add_test(NAME core.step_has_no_divides
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-step-divides.sh
                   $<TARGET_FILE:core_step_probe_static>)
  set_tests_properties(core.step_has_no_divides PROPERTIES LABELS instructions TIMEOUT 300)
endif()
