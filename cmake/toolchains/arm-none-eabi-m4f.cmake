# Cortex-M4F with a single-precision FPU (the closest 32-bit FPU target QEMU emulates to the
# ESP32-S3's Xtensa LX7), Debian's gcc-arm-none-eabi + picolibc, semihosting for the QEMU
# mps2-an386 board.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(SWIFTLET_CROSS_PREFIX arm-none-eabi-)
set(SWIFTLET_CROSS_CAN_LINK ON)

set(_specs /usr/lib/picolibc/arm-none-eabi/picolibcpp.specs)
set(CMAKE_CXX_FLAGS_INIT
    "--specs=${_specs} -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections")
# mps2-an386 memory map: 4 MiB code at 0, 4 MiB RAM at 0x20000000.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "--oslib=semihost --crt0=semihost -Wl,--gc-sections -Wl,--defsym=__flash=0x0 -Wl,--defsym=__flash_size=0x400000 -Wl,--defsym=__ram=0x20000000 -Wl,--defsym=__ram_size=0x400000")
