// ICM-42688-P registers used by the driver (user bank 0), from TDK InvenSense DS-000347
// "ICM-42688-P Datasheet" rev 1.2: the user bank 0 register map and descriptions (section 14,
// by register name below) and the specifications (section 3, tables 1-2). On SPI a read sets
// bit 7 of the register address (the serial interface section); that is the SPI bus port's
// business, not the driver's.
#pragma once

#include <cstdint>

namespace swiftlet::icm42688 {

inline constexpr std::uint8_t kDeviceConfig = 0x11;  // bit 0 SOFT_RESET_CONFIG
inline constexpr std::uint8_t kTempData1 = 0x1D;     // 14 bytes: temperature,
inline constexpr std::uint8_t kBurstLength = 14;     //   accel x,y,z, gyro x,y,z; big-endian
inline constexpr std::uint8_t kPwrMgmt0 = 0x4E;      // GYRO_MODE 3:2, ACCEL_MODE 1:0
inline constexpr std::uint8_t kGyroConfig0 = 0x4F;   // GYRO_FS_SEL 7:5, GYRO_ODR 3:0
inline constexpr std::uint8_t kAccelConfig0 = 0x50;  // ACCEL_FS_SEL 7:5, ACCEL_ODR 3:0
// INT1_MODE 2, INT1_DRIVE_CIRCUIT 1, INT1_POLARITY 0
inline constexpr std::uint8_t kIntConfig = 0x14;
inline constexpr std::uint8_t kIntConfig1 = 0x64;  // INT_ASYNC_RESET 4 (reset value 1)
inline constexpr std::uint8_t kIntSource0 = 0x65;  // UI_DRDY_INT1_EN 3
inline constexpr std::uint8_t kWhoAmI = 0x75;      //
inline constexpr std::uint8_t kRegBankSel = 0x76;

inline constexpr std::uint8_t kWhoAmIValue = 0x47;
inline constexpr std::uint8_t kSoftReset = 0x01;
inline constexpr std::uint8_t kGyroAccelLowNoise = 0x0F;  // both sensors in low-noise mode
inline constexpr std::uint8_t kOdr1kHz = 0x06;            // ODR code for 1 kHz
// GYRO_ODR / ACCEL_ODR codes (GYRO_CONFIG0, ACCEL_CONFIG0): 32, 16, 8, 4, 2, 1 kHz as 1..6,
// then 200, 100 Hz as 7, 8, and 500 Hz as 15. 400 Hz is not among them.
struct OdrCode {
  float hz;
  std::uint8_t code;
};
inline constexpr OdrCode kOdrCodes[] = {{32000.0f, 1}, {16000.0f, 2}, {8000.0f, 3},
                                        {4000.0f, 4},  {2000.0f, 5},  {1000.0f, 6},
                                        {500.0f, 15},  {200.0f, 7},   {100.0f, 8}};
// Data-ready on INT1: INT_CONFIG active high (INT1_POLARITY 1), push-pull (INT1_DRIVE_CIRCUIT 1),
// pulsed (INT1_MODE 0); INT_CONFIG1 with INT_ASYNC_RESET cleared, which the INT pins need
// (its description: change it from its reset value 1 to 0 for proper INT1 and INT2
// operation), pulse 100 us and de-assertion on (the settings for ODR below 4 kHz);
// INT_SOURCE0 UI_DRDY_INT1_EN.
inline constexpr std::uint8_t kInt1PulsedPushPullActiveHigh = 0x03;
inline constexpr std::uint8_t kIntConfig1ForPins = 0x00;
inline constexpr std::uint8_t kUiDataReadyInt1 = 0x08;
inline constexpr std::int16_t kNoData = -32768;  // data registers' value before a sample

// Waits: 1 ms after a soft reset (DEVICE_CONFIG); no register write for 200 us after PWR_MGMT0,
// and the gyro needs 30 ms to start (PWR_MGMT0; start-up time, table 1).
inline constexpr std::uint32_t kResetWaitMs = 1;
inline constexpr std::uint32_t kModeWaitMs = 1;
inline constexpr std::uint32_t kStartupWaitMs = 45;

// Temperature (TEMP_DATA): degrees C = TEMP_DATA / 132.48 + 25.
inline constexpr float kTempLsbPerDegC = 132.48f;
inline constexpr float kTempOffsetDegC = 25.0f;

}  // namespace swiftlet::icm42688
