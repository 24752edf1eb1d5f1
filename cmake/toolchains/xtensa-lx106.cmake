# Xtensa LX106 (ESP8266 core: no FPU, call0 ABI) from Debian's gcc-xtensa-lx106 + picolibc.
# It ships no C++ library headers, so the header-only parts of the ARM toolchain's libstdc++
# stand in. Compile-only: its libgcc lacks the soft-float helpers, so float code cannot link.
# It proves the core is freestanding C++ for an Xtensa compiler.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR xtensa)
set(CMAKE_C_COMPILER xtensa-lx106-elf-gcc)
set(CMAKE_CXX_COMPILER xtensa-lx106-elf-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(SWIFTLET_CROSS_PREFIX xtensa-lx106-elf-)
set(SWIFTLET_CROSS_CAN_LINK OFF)

set(_cxx /usr/include/newlib/c++/12.2.1)
set(CMAKE_CXX_FLAGS_INIT
    "--specs=/usr/lib/xtensa-lx106-elf/picolibcpp.specs -isystem ${_cxx} -isystem ${_cxx}/arm-none-eabi -fno-exceptions -fno-rtti -fno-threadsafe-statics -mlongcalls -ffunction-sections -fdata-sections")
