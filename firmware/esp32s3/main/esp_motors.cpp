#include "esp_motors.h"

#include "driver/ledc.h"
#include "driver/rmt_encoder.h"

namespace swiftlet::firmware {

namespace mp = motor_protocol;

namespace {
constexpr ledc_mode_t kLedcMode = LEDC_LOW_SPEED_MODE;  // the S3's LEDC has only this mode
// the only LEDC user: on the S3 the camera's XCLK comes from LCD_CAM
constexpr ledc_timer_t kLedcTimer = LEDC_TIMER_0;
constexpr std::uint32_t kRmtResolutionHz = 40'000'000;  // 80 MHz APB / 2: 25 ns ticks

float pulse_us(MotorOutput o, float command) {
  return o == MotorOutput::kOneShot125 ? mp::oneshot125_pulse_us(command)
                                       : mp::esc_pwm_pulse_us(command);
}
}  // namespace

esp_err_t EspMotors::open(const BoardConfig& board) {
  output_ = board.motor_output;
  if (output_ == MotorOutput::kDshot300 || output_ == MotorOutput::kDshot600) {
    timing_ = mp::dshot_timing(
        output_ == MotorOutput::kDshot600 ? mp::DshotSpeed::kDshot600 : mp::DshotSpeed::kDshot300,
        kRmtResolutionHz);
    rmt_copy_encoder_config_t copy{};
    esp_err_t e = rmt_new_copy_encoder(&copy, &encoder_);
    if (e != ESP_OK) return e;
    for (int i = 0; i < 4; ++i) {
      rmt_tx_channel_config_t c{};
      c.gpio_num = static_cast<gpio_num_t>(board.motors[i]);
      c.clk_src = RMT_CLK_SRC_DEFAULT;
      c.resolution_hz = kRmtResolutionHz;
      c.mem_block_symbols = 48;  // the S3's smallest block; a frame is 16 symbols
      c.trans_queue_depth = 2;
      if ((e = rmt_new_tx_channel(&c, &rmt_[i])) != ESP_OK) return e;
      if ((e = rmt_enable(rmt_[i])) != ESP_OK) return e;
    }
    write(MotorOutputs::stopped());
    return ESP_OK;
  }
  // LEDC: brushed at ~20 kHz with 11 bits (80 MHz / 20 kHz = 4000 steps), ESC PWM at 400 Hz
  // and OneShot125 at 2 kHz with 14 bits (the S3's widest).
  if (output_ == MotorOutput::kBrushed) {
    frequency_hz_ = static_cast<float>(board.brushed_pwm_hz);
    resolution_bits_ = 11;
  } else {
    frequency_hz_ = output_ == MotorOutput::kOneShot125 ? 2000.0f : 400.0f;
    resolution_bits_ = 14;
  }
  ledc_timer_config_t t{};
  t.speed_mode = kLedcMode;
  t.duty_resolution = static_cast<ledc_timer_bit_t>(resolution_bits_);
  t.timer_num = kLedcTimer;
  t.freq_hz = static_cast<std::uint32_t>(frequency_hz_);
  t.clk_cfg = LEDC_AUTO_CLK;
  esp_err_t e = ledc_timer_config(&t);
  if (e != ESP_OK) return e;
  for (int i = 0; i < 4; ++i) {
    ledc_channel_config_t c{};
    c.gpio_num = board.motors[i];
    c.speed_mode = kLedcMode;
    c.channel = static_cast<ledc_channel_t>(LEDC_CHANNEL_0 + i);
    c.timer_sel = kLedcTimer;
    c.duty = output_ == MotorOutput::kBrushed
                 ? 0
                 : mp::pulse_duty(pulse_us(output_, 0.0f), frequency_hz_, resolution_bits_);
    c.hpoint = 0;
    if ((e = ledc_channel_config(&c)) != ESP_OK) return e;
  }
  return ESP_OK;
}

void EspMotors::write(const MotorOutputs& outputs) {
  if (output_ == MotorOutput::kDshot300 || output_ == MotorOutput::kDshot600)
    write_dshot(outputs);
  else
    write_ledc(outputs);
}

void EspMotors::write_ledc(const MotorOutputs& outputs) {
  for (int i = 0; i < 4; ++i) {
    const float c = outputs.command[i];
    const std::uint32_t duty =
        output_ == MotorOutput::kBrushed
            ? mp::brushed_duty(c, resolution_bits_)
            : mp::pulse_duty(pulse_us(output_, c), frequency_hz_, resolution_bits_);
    const auto channel = static_cast<ledc_channel_t>(LEDC_CHANNEL_0 + i);
    ledc_set_duty(kLedcMode, channel, duty);
    ledc_update_duty(kLedcMode, channel);
  }
}

void EspMotors::write_dshot(const MotorOutputs& outputs) {
  rmt_transmit_config_t tx{};
  tx.loop_count = 0;
  tx.flags.eot_level = 0;
  tx.flags.queue_nonblocking = true;  // a frame still queued is dropped, never waited for
  for (int i = 0; i < 4; ++i) {
    const float c = outputs.command[i];
    const std::uint16_t frame =
        mp::dshot_frame(c > 0.0f ? mp::dshot_throttle(c, true) : mp::kDshotStop, false);
    mp::PulseTicks pulses[16];
    mp::dshot_pulses(frame, timing_, pulses);
    for (int b = 0; b < 16; ++b) {
      rmt_symbol_word_t& s = symbols_[i][b];
      s.level0 = 1;
      s.duration0 = pulses[b].high;
      s.level1 = 0;
      s.duration1 = pulses[b].low;
    }
    rmt_transmit(rmt_[i], encoder_, symbols_[i].data(), sizeof symbols_[i], &tx);
  }
}

}  // namespace swiftlet::firmware
