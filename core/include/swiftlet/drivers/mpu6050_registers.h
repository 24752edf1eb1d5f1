// MPU-6050 registers and fields used by the driver, from InvenSense "MPU-6000/MPU-6050 Register
// Map and Descriptions", RM-MPU-6000A-00 rev. 4.2 (2013), section numbers in brackets, and the
// product specification PS-MPU-6000A-00 rev. 3.4 for the timings.
#pragma once

#include <cstdint>

namespace swiftlet::mpu6050 {

inline constexpr std::uint8_t kI2cAddress = 0x68;  // AD0 low; 0x69 with AD0 high [PS 9.2]

inline constexpr std::uint8_t kSmplrtDiv = 0x19;        // [4.2] rate = gyro output rate / (1 + div)
inline constexpr std::uint8_t kConfig = 0x1A;           // [4.3] DLPF_CFG in bits 2:0
inline constexpr std::uint8_t kGyroConfig = 0x1B;       // [4.4] FS_SEL in bits 4:3
inline constexpr std::uint8_t kAccelConfig = 0x1C;      // [4.5] AFS_SEL in bits 4:3
inline constexpr std::uint8_t kIntPinCfg = 0x37;        // [4.15]
inline constexpr std::uint8_t kIntEnable = 0x38;        // [4.16] DATA_RDY_EN = bit 0
inline constexpr std::uint8_t kIntStatus = 0x3A;        // [4.17]
inline constexpr std::uint8_t kAccelXoutH = 0x3B;       // [4.17-4.19] 14 bytes: accel x,y,z,
inline constexpr std::uint8_t kBurstLength = 14;        //   temperature, gyro x,y,z; big-endian
inline constexpr std::uint8_t kSignalPathReset = 0x68;  // [4.26]
inline constexpr std::uint8_t kUserCtrl = 0x6A;         // [4.27]
inline constexpr std::uint8_t kPwrMgmt1 = 0x6B;         // [4.28]
inline constexpr std::uint8_t kPwrMgmt2 = 0x6C;         // [4.29]
inline constexpr std::uint8_t kWhoAmI = 0x75;           // [4.32] reads 0x68 whatever AD0 is

inline constexpr std::uint8_t kWhoAmIValue = 0x68;
inline constexpr std::uint8_t kPwrMgmt1Reset = 0x40;       // reset value: asleep [3]
inline constexpr std::uint8_t kDeviceReset = 0x80;         // PWR_MGMT_1 bit 7, clears itself
inline constexpr std::uint8_t kSleep = 0x40;               // PWR_MGMT_1 bit 6
inline constexpr std::uint8_t kClockPllGyroX = 0x01;       // CLKSEL = 1: PLL on the X gyro, the
                                                           // recommended clock [4.28]
inline constexpr std::uint8_t kSignalPathResetAll = 0x07;  // gyro, accel, temperature
inline constexpr std::uint8_t kDataReadyEnable = 0x01;
// INT_PIN_CFG [4.15] = 0: INT active high (INT_LEVEL 0), push-pull (INT_OPEN 0), a 50 us pulse per
// sample (LATCH_INT_EN 0): a rising edge for the S3's GPIO interrupt, nothing to clear.
inline constexpr std::uint8_t kIntPinPulseActiveHigh = 0x00;

// Waits: 100 ms after DEVICE_RESET and after SIGNAL_PATH_RESET (the register map's reset
// procedure, [4.28] note), and the gyro start-up of 30 ms typical, 100 ms max [PS 6.1].
inline constexpr std::uint32_t kResetWaitMs = 100;
inline constexpr std::uint32_t kStartupWaitMs = 100;

// Temperature [4.18]: degrees C = TEMP_OUT / 340 + 36.53.
inline constexpr float kTempLsbPerDegC = 340.0f;
inline constexpr float kTempOffsetDegC = 36.53f;

}  // namespace swiftlet::mpu6050
