# Implementations shared by the host and the ESP32-S3 port that need a library the core must not
# depend on. mbedTLS: Debian libmbedtls-dev here, the ESP-IDF mbedtls component on the S3.
find_path(MBEDTLS_INCLUDE_DIR mbedtls/md.h REQUIRED)
find_library(MBEDCRYPTO_LIBRARY mbedcrypto REQUIRED)

add_library(swiftlet_ports_mbedtls STATIC mbedtls/hmac_authenticator.cpp mbedtls/hmac_sha256.cpp mbedtls/sha256.cpp)
target_include_directories(swiftlet_ports_mbedtls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mbedtls
                                                 PRIVATE ${MBEDTLS_INCLUDE_DIR})
target_link_libraries(swiftlet_ports_mbedtls PUBLIC swiftlet_core PRIVATE ${MBEDCRYPTO_LIBRARY})
swiftlet_host_warnings(swiftlet_ports_mbedtls)



# POSIX sockets, the key file, the monotonic clock and thread placement: the host's port.
add_library(swiftlet_ports_posix STATIC posix/udp_socket.cpp posix/key_file.cpp
                                        posix/monotonic_clock.cpp posix/host_thread.cpp)
target_include_directories(swiftlet_ports_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/posix)
target_link_libraries(swiftlet_ports_posix PUBLIC swiftlet_core)
swiftlet_host_warnings(swiftlet_ports_posix)
target_compile_options(swiftlet_ports_posix PRIVATE -Wno-old-style-cast)  # socket API macros

if(SWIFTLET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(ports_tests tests/hmac_test.cpp tests/posix_test.cpp)
  target_link_libraries(ports_tests PRIVATE swiftlet_ports_mbedtls swiftlet_ports_posix GTest::gtest_main)
  swiftlet_host_warnings(ports_tests)
  swiftlet_unit_tests(ports_tests ports)
endif()

# libjpeg-turbo (Debian libjpeg62-turbo-dev): encoding for the simulated camera, decoding and
# coefficient rendering for the ground station, the oracle for the video tests.
find_package(JPEG REQUIRED)
add_library(swiftlet_ports_libjpeg STATIC libjpeg/jpeg_codec.cpp)
target_include_directories(swiftlet_ports_libjpeg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/libjpeg)
target_link_libraries(swiftlet_ports_libjpeg PUBLIC swiftlet_core PRIVATE JPEG::JPEG)
swiftlet_host_warnings(swiftlet_ports_libjpeg)
target_compile_options(swiftlet_ports_libjpeg PRIVATE -Wno-old-style-cast -Wno-clobbered)
