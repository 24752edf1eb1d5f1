// What the motor outputs become on the wire, for each output the firmware offers. Pure
// functions: the ESP-IDF port only hands the numbers to LEDC or RMT.
//
// - Brushed PWM (coreless micro quads, through a MOSFET per motor): duty = command, at
//   ~20 kHz (above hearing) with LEDC.
// - ESC PWM: 1000-2000 us pulses at 50-490 Hz; OneShot125: 125-250 us pulses (one eighth).
// - DShot (digital, no calibration): 16-bit frames, 11-bit value, telemetry request bit,
//   4-bit CRC; bit timings per speed. Values 1-47 are commands, 48-2047 throttle, 0 stop.
#pragma once

#include <cstdint>

namespace swiftlet::motor_protocol {

// --- PWM -------------------------------------------------------------------------------------
// The duty for a command in [0, 1] at `resolution_bits` (LEDC: 1-14 bits at 20 kHz on the S3's
// 80 MHz APB clock: 80 MHz / 20 kHz = 4000 steps, so 11 bits is the most that fits).
std::uint32_t brushed_duty(float command, unsigned resolution_bits);

// Pulse width in microseconds for an ESC: command 0 is the minimum (motor stopped).
float esc_pwm_pulse_us(float command);     // 1000 + 1000 c
float oneshot125_pulse_us(float command);  // 125 + 125 c
// The LEDC duty for a pulse of `pulse_us` at `frequency_hz` and `resolution_bits`.
std::uint32_t pulse_duty(float pulse_us, float frequency_hz, unsigned resolution_bits);

// --- DShot -----------------------------------------------------------------------------------
enum class DshotSpeed : std::uint16_t { kDshot150 = 150, kDshot300 = 300, kDshot600 = 600 };

inline constexpr std::uint16_t kDshotStop = 0;
inline constexpr std::uint16_t kDshotMinThrottle = 48;
inline constexpr std::uint16_t kDshotMaxThrottle = 2047;
// Special commands (the firmware does not send them yet: direction is set in the ESC's own
// configurator), sent with the telemetry bit set and repeated (6x for settings); values from
// BLHeli_S's "Dshotprog spec" command list, which BLHeli_32 and Bluejay share.
inline constexpr std::uint16_t kDshotSaveSettings = 12;

// Command in [0, 1] to the 11-bit value: 0 (stop) when not armed, else 48..2047.
std::uint16_t dshot_throttle(float command, bool armed);
// The 16-bit frame: value << 5 | telemetry << 4 | crc, crc = xor of the three nibbles of
// (value << 1 | telemetry). Values above 2047 are clamped.
std::uint16_t dshot_frame(std::uint16_t value, bool telemetry);
bool dshot_crc_ok(std::uint16_t frame);

// One bit on the wire: high for `high` ticks, then low for `low` ticks.
struct PulseTicks {
  std::uint16_t high = 0, low = 0;
};
struct DshotTiming {
  PulseTicks zero, one;
  std::uint32_t bit_ticks = 0;
};
// Bit period 1/(speed kbit/s); a 1 is high for 3/4 of it, a 0 for 3/8 (DShot's definition:
// DShot600 1.67 us bits, 1.25 us / 0.625 us high). In ticks of a `tick_hz` clock (RMT).
DshotTiming dshot_timing(DshotSpeed speed, std::uint32_t tick_hz);
// A frame as 16 pulses, most significant bit first.
void dshot_pulses(std::uint16_t frame, const DshotTiming& t, PulseTicks out[16]);

}  // namespace swiftlet::motor_protocol
