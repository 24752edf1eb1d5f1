find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE swiftlet_core swiftlet_core_testing benchmark::benchmark_main)
swiftlet_warnings(core_bench)

# Fixed workloads for instruction counting under callgrind (scripts/count-instructions.sh).
add_executable(core_step_probe step_probe.cpp)
target_link_libraries(core_step_probe PRIVATE swiftlet_core swiftlet_core_testing)
swiftlet_warnings(core_step_probe)

# The drone's datagram admission (header, replay window, HMAC) for callgrind: what a flood of
# forged datagrams costs per datagram (scripts/count-link-instructions.sh).
add_executable(link_probe link_probe.cpp)
target_link_libraries(link_probe PRIVATE swiftlet_core swiftlet_ports_mbedtls)
swiftlet_warnings(link_probe)
