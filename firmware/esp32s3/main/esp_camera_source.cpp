#include "esp_camera_source.h"

#include "esp_camera.h"
#include "esp_log.h"
#include "esp_timer.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"
#include "sdkconfig.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kTag = "camera";
// JPEG quality per sensor (esp32-camera scale: lower is better, 0-63). VGA at these settings is
// 10-25 KB a frame: 10-25 chunks of 1000 bytes (docs/video.md).
int quality_for(std::uint16_t pid) {
  switch (pid) {
    case OV5640_PID:
      return 12;
    case OV3660_PID:
      return 12;
    default:
      return 14;  // OV2640: its JPEG engine is coarser at the same number
  }
}
const char* name_for(std::uint16_t pid) {
  switch (pid) {
    case OV5640_PID:
      return "OV5640";
    case OV3660_PID:
      return "OV3660";
    case OV2640_PID:
      return "OV2640";
    default:
      return "unknown sensor";
  }
}
}  // namespace

bool EspCameraSource::open(const CameraPins& p) {
  camera_config_t c{};
  c.pin_pwdn = p.pwdn;
  c.pin_reset = p.reset;
  c.pin_xclk = p.xclk;
  c.pin_sccb_sda = p.sccb_sda;
  c.pin_sccb_scl = p.sccb_scl;
  c.pin_d0 = p.data[0];
  c.pin_d1 = p.data[1];
  c.pin_d2 = p.data[2];
  c.pin_d3 = p.data[3];
  c.pin_d4 = p.data[4];
  c.pin_d5 = p.data[5];
  c.pin_d6 = p.data[6];
  c.pin_d7 = p.data[7];
  c.pin_vsync = p.vsync;
  c.pin_href = p.href;
  c.pin_pclk = p.pclk;
  c.xclk_freq_hz = 20'000'000;
  // On the S3 the LCD_CAM peripheral makes XCLK and these two are unused (esp32-camera 2.1.x:
  // esp_camera.c leaves CAMERA_ENABLE_OUT_CLOCK empty there, target/esp32s3/ll_cam.c sets the
  // LCD_CAM clock divider). Set to what the motors do not use all the same, should a build for
  // another chip read them.
  c.ledc_timer = LEDC_TIMER_1;
  c.ledc_channel = LEDC_CHANNEL_4;
  c.pixel_format = PIXFORMAT_JPEG;
  c.frame_size = FRAMESIZE_VGA;
  c.jpeg_quality = 12;
  c.fb_count = 2;
  c.fb_location = CAMERA_FB_IN_PSRAM;
  c.grab_mode = CAMERA_GRAB_LATEST;
  const esp_err_t e = esp_camera_init(&c);
  if (e != ESP_OK) {
    ESP_LOGW(kTag, "no camera (%s): flying without video", esp_err_to_name(e));
    return false;
  }
  sensor_t* s = esp_camera_sensor_get();
  if (s != nullptr) {
    sensor_ = name_for(s->id.PID);
    s->set_framesize(s, FRAMESIZE_VGA);
    s->set_quality(s, quality_for(s->id.PID));
  }
  ESP_LOGI(kTag, "%s, VGA JPEG, 2 frame buffers in PSRAM", sensor_);
  // Core 0 with the comms task, below it: frames are worth less than commands.
  xTaskCreatePinnedToCore(capture_task, "camera", 4096, this, 3, nullptr, 0);
  return true;
}

void EspCameraSource::capture_task(void* arg) {
  auto* self = static_cast<EspCameraSource*>(arg);
  for (;;) {
    camera_fb_t* fb = esp_camera_fb_get();  // waits for the next frame
    if (fb == nullptr) continue;
    hal::CameraFrame f;
    f.data = fb->buf;
    f.size = fb->len;
    f.capture_us = static_cast<std::uint32_t>(esp_timer_get_time());
    f.handle = reinterpret_cast<std::uintptr_t>(fb);
    if (!self->ready_.push(f)) {
      esp_camera_fb_return(fb);
      ++self->dropped_;
    }
  }
}

bool EspCameraSource::grab(hal::CameraFrame& out) { return ready_.pop(out); }

float EspCameraSource::expected_fps() const {
  return static_cast<float>(CONFIG_SWIFTLET_CAMERA_FPS);
}

void EspCameraSource::release(const hal::CameraFrame& frame) {
  esp_camera_fb_return(reinterpret_cast<camera_fb_t*>(frame.handle));
}

}  // namespace swiftlet::firmware
