// hal::Motors on the S3: LEDC PWM (brushed, ESC PWM, OneShot125) or RMT (DShot300/600). The
// numbers on the wire come from the core (swiftlet/drivers/motor_protocol.h); this file only
// hands them to the peripheral. A command of 0 is "stopped" (MotorOutputs): 0 % duty, the
// minimum pulse, or DShot value 0; the outputs start there, before the first write.
#pragma once

#include <array>

#include "board.h"
#include "driver/rmt_tx.h"
#include "swiftlet/hal/hal.h"

namespace swiftlet::firmware {

class EspMotors final : public hal::Motors {
 public:
  esp_err_t open(const BoardConfig& board);
  void write(const MotorOutputs& outputs) override;

 private:
  void write_ledc(const MotorOutputs& outputs);
  void write_dshot(const MotorOutputs& outputs);

  MotorOutput output_ = MotorOutput::kBrushed;
  unsigned resolution_bits_ = 11;
  float frequency_hz_ = 20000.0f;
  std::array<rmt_channel_handle_t, 4> rmt_{};
  rmt_encoder_handle_t encoder_ = nullptr;
  motor_protocol::DshotTiming timing_{};
  std::array<std::array<rmt_symbol_word_t, 16>, 4> symbols_{};  // kept until sent
};

}  // namespace swiftlet::firmware
