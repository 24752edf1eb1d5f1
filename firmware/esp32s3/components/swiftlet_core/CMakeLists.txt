# The portable flight core (core/) and the mbedTLS HMAC port (ports/mbedtls/) as an ESP-IDF
# component, compiled from the repository's own sources.
set(root ${CMAKE_CURRENT_LIST_DIR}/../../../..)
file(GLOB_RECURSE core_sources ${root}/core/src/*.cpp)
idf_component_register(
  SRCS ${core_sources} ${root}/ports/mbedtls/hmac_authenticator.cpp ${root}/ports/mbedtls/hmac_sha256.cpp
  INCLUDE_DIRS ${root}/core/include ${root}/ports/mbedtls
  PRIV_REQUIRES mbedtls
  # The control path in IRAM (SWIFTLET_CONTROL_IN_IRAM, docs/firmware.md "Built for speed").
  LDFRAGMENTS linker.lf)
target_compile_features(${COMPONENT_LIB} PUBLIC cxx_std_20)
# As on the host: no exceptions or RTTI, and no fused multiply-add contraction, so the S3 computes
# the same floats as the tests and the simulator (core/CMakeLists.txt).
target_compile_options(${COMPONENT_LIB} PRIVATE -fno-exceptions -fno-rtti -ffp-contract=off)
# Built for speed whatever the project's optimisation level (ESP-IDF's default is -Og,
# CONFIG_COMPILER_OPTIMIZATION_DEBUG): IDF adds its level with add_compile_options before the
# component's library exists (tools/cmake/component.cmake, 5.4 to 6.0), so this -O2 comes
# later on the command line, and GCC takes the last -O.
target_compile_options(${COMPONENT_LIB} PRIVATE -O2)
