# Host tests of the firmware's ESP-IDF-free parts (the board presets). The rest of the firmware
# is the core, tested in core/tests; the ESP-IDF port itself needs ESP-IDF to build.
find_package(GTest REQUIRED)
add_executable(firmware_tests board_presets_test.cpp)
target_include_directories(firmware_tests PRIVATE ${CMAKE_SOURCE_DIR}/firmware/esp32s3/main)
target_compile_definitions(firmware_tests PRIVATE
  SWIFTLET_KCONFIG="${CMAKE_SOURCE_DIR}/firmware/esp32s3/main/Kconfig.projbuild")
target_link_libraries(firmware_tests PRIVATE GTest::gtest_main)
swiftlet_host_warnings(firmware_tests)
swiftlet_unit_tests(firmware_tests firmware)
