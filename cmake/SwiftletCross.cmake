# Host-side driver of the embedded cross builds: each target is its own CMake build with its
# own toolchain, built with the host build, and checked by CTest.
include(ExternalProject)

find_program(SWIFTLET_ARM_GXX arm-none-eabi-g++)
find_program(SWIFTLET_XTENSA_GXX xtensa-lx106-elf-g++)
find_program(SWIFTLET_QEMU_ARM qemu-system-arm)

function(swiftlet_cross_target name toolchain)
  ExternalProject_Add(cross_${name}
    SOURCE_DIR ${CMAKE_SOURCE_DIR}/cmake/cross
    BINARY_DIR ${CMAKE_BINARY_DIR}/cross/${name}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/cmake/toolchains/${toolchain}
               -DSWIFTLET_WERROR=${SWIFTLET_WERROR}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD ON)
endfunction()

if(SWIFTLET_XTENSA_GXX)
  swiftlet_cross_target(xtensa xtensa-lx106.cmake)
else()
  message(WARNING "xtensa-lx106-elf-g++ not found: Xtensa cross build skipped (scripts/install-deps.sh installs it)")
endif()

if(SWIFTLET_ARM_GXX)
  swiftlet_cross_target(arm arm-none-eabi-m4f.cmake)
else()
  message(WARNING "arm-none-eabi-g++ not found: Cortex-M4F cross build and QEMU self-test skipped")
endif()

if(SWIFTLET_BUILD_TESTS)
  set(_cross ${CMAKE_SOURCE_DIR}/cmake/cross)
  if(SWIFTLET_XTENSA_GXX)
    add_test(NAME cross.xtensa.core_size
             COMMAND sh ${_cross}/check-size.sh ${CMAKE_BINARY_DIR}/cross/xtensa/core-size.txt)
  endif()
  if(SWIFTLET_ARM_GXX)
    add_test(NAME cross.arm.core_size
             COMMAND sh ${_cross}/check-size.sh ${CMAKE_BINARY_DIR}/cross/arm/core-size.txt)
    if(SWIFTLET_QEMU_ARM)
      add_test(NAME cross.arm.qemu_selftest
               COMMAND sh ${_cross}/run-qemu-selftest.sh ${SWIFTLET_QEMU_ARM}
                       ${CMAKE_BINARY_DIR}/cross/arm/core_selftest.elf
                       $<TARGET_FILE:core_selftest_host>)
    else()
      message(WARNING "qemu-system-arm not found: the Cortex-M4F self-test will not run")
    endif()
  endif()
  foreach(_t cross.xtensa.core_size cross.arm.core_size cross.arm.qemu_selftest)
    if(TEST ${_t})
      set_tests_properties(${_t} PROPERTIES LABELS cross)
    endif()
  endforeach()
endif()
