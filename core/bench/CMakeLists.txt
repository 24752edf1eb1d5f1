find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE swiftlet_core swiftlet_core_testing benchmark::benchmark_main)
swiftlet_warnings(core_bench)

# Fixed workloads for instruction counting under callgrind (scripts/count-instructions.sh).
add_executable(core_step_probe step_probe.cpp)
target_link_libraries(core_step_probe PRIVATE swiftlet_core swiftlet_core_testing)
swiftlet_warnings(core_step_probe)
